#pragma once
// The structure side of a coupled run: the assembled shell, its contact surface and contacts, the
// structure model the scene asks for (rigid, modal, shell) and the staggered stepper.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "brash/coupling/waterline.h"

#include "brash/app/setup/structure_builder.h"
#include "brash/coupling/coupled_stepper.h"
#include "brash/coupling/structure_contacts.h"
#include "brash/coupling/structure_model.h"
#include "brash/coupling/structure_surface.h"

namespace brash::app {

struct CoupledStructure {
  StructureKind kind = StructureKind::rigid;
  BuiltStructure built;  // the assembled ShellModel and the moment reference
  std::unique_ptr<coupling::StructureSurface> surface;
  std::unique_ptr<coupling::StructureContacts> contacts;
  std::unique_ptr<coupling::StructureModel> model;
  std::unique_ptr<coupling::CoupledStepper> stepper;
  int substeps_requested = 1;
  int substeps = 1;
  double coupling_limit = 0.0;        // s, √(m_node/k_c)
  bool modal_coupling_limit = false;  // the limit from the modal nodal mass (docs/physics-choices.md §32)
  std::vector<std::string> monitor_names;
  std::vector<int> monitor_nodes;
  std::optional<ModalResult> modes;  // the modal and shell models' modes and damping, solved once
  std::vector<double> frequencies;   // Hz (modal and shell models)
  fem::Rayleigh rayleigh;            // the damping used for the support reactions
  std::unique_ptr<coupling::WaterlineMonitor> waterline;
  double outer_radius = 0.0;  // m, largest node radius + t/2  // /waterline/* (docs/design/PHYSICS.md §4)
};

}  // namespace brash::app
