#pragma once
// From a scene's [structure] table to the assembled shell model (docs/design/PHYSICS.md §2; docs/design/INTERFACE.md).
#include <memory>

#include "brash/app/scene/scene.h"
#include "brash/fem/modal_solver.h"
#include "brash/fem/shell_model.h"
#include "brash/fem/transient.h"

namespace brash::app {

struct BuiltStructure {
  std::unique_ptr<fem::ShellModel> model;
  double base_z = 0.0;  // reference for moments
};

// Mesh (generated or read), sections per group, clamps, springs and point masses shared by the
// group's nodes, optional hydrodynamic added mass; assembled. Throws InputError naming the key.
BuiltStructure assemble_structure(const Scene& scene);

// Modes and damping for `brash modal` and `check`: the lowest `structure.modes` modes, and the
// damping ratio of each (Rayleigh matched at two frequencies for the shell model, `damping_ratio`
// for every mode of the modal model).
struct ModalResult {
  fem::Modes modes;
  Eigen::VectorXd frequency;      // Hz
  Eigen::VectorXd damping_ratio;  // per mode
  fem::Rayleigh rayleigh;         // the shell model's coefficients
  double f_a = 0.0, f_b = 0.0;    // the matching frequencies
};
ModalResult structure_modes(const Scene& scene, const fem::ShellModel& model);

}  // namespace brash::app
