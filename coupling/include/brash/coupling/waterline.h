#pragma once
// Waterline loading (docs/design/PHYSICS.md §4 "Waterline loading"; docs/design/INTERFACE.md /waterline/*): per sector of
// `sectors` equal angles (centres (k + ½)·360°/s from +x) within the band |z − z_w| ≤ band/2 on the
// outer skin of a vertical cylinder, accumulated at every DEM step from the structure contacts:
//   pressure  = Σ normal contact force / (sector arc × band), averaged over the sample interval (Pa);
//   excursion = Σ over contacts of |v_t|·dt, the ice sliding past (m, cumulative);
//   abrasion  = Σ rate(pressure, T_ice) × excursion increment (m, cumulative), rate from a pluggable
//               AbrasionLaw (depth per sliding distance).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "brash/coupling/structure_contacts.h"
#include "brash/coupling/waterline_settings.h"
#include "brash/dem/state_archive.h"

namespace brash::coupling {

class WaterlineMonitor {
 public:
  explicit WaterlineMonitor(WaterlineSettings s);
  // One DEM step's contacts (ContactRecord::slip gives |v_t|), over dt.
  void accumulate(const std::vector<ContactRecord>& contacts, double dt);
  // The interval-mean pressure per sector since the last take (then reset), Pa.
  std::vector<double> take_pressure();
  const std::vector<double>& excursion() const { return excursion_; }
  const std::vector<double>& abrasion() const { return abrasion_; }
  std::vector<double> sector_angles() const;  // degrees
  int sectors() const { return s_.sectors; }
  void archive_state(dem::StateArchive& ar);

 private:
  WaterlineSettings s_;
  std::vector<double> force_time_;  // Σ F_n·dt per sector since the last take
  double duration_ = 0.0;
  std::vector<double> excursion_, abrasion_;
  std::vector<double> step_force_, step_slide_;  // scratch per step
};

}  // namespace brash::coupling
