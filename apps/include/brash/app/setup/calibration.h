#pragma once
// Calibration tests of bonded ice (docs/design/PHYSICS.md §1.2 "Calibration"; docs/calibration.md): a virtual
// three-point bending beam and a uniaxial compression prism cut from a `level` sheet, loaded at a
// prescribed rate by kinematic spheres, reporting the macroscopic Young's modulus and the flexural or
// compressive strength.
//
// bending: supports (fixed spheres) under the bottom layer at the columns nearest x_c ± span/2, a
//   loader row above the top layer at the middle column moving down; δ = deflection of the mid
//   column's bottom spheres relative to those over the supports; σ = 3FS/(2bh²), ε = 6δh/S²
//   (outer fibre, Euler–Bernoulli), E = slope of σ(ε).
// notched_bending: the same beam (an even number of columns) with the bonds across mid-span cut in the
//   bottom layers to notch_depth, loaded on the two columns beside mid-span; reports K_Q and the work
//   of fracture, and stops once the load has stayed below 1 % of its peak.
// compression: the bottom layer held, the top layer moving down; σ = F/(b·w), ε = shortening over
//   the centre distance of the two layers.
#include <string>
#include <vector>

#include "brash/app/scene/scene.h"
#include "brash/dem/dem_system.h"
#include "brash/dem/ice_field.h"

namespace brash::app {

struct CalibrationResult {
  std::string test;
  double span = 0.0, width = 0.0, depth = 0.0, height = 0.0, gauge = 0.0;  // m
  double youngs_modulus = 0.0;  // Pa, slope of σ(ε) up to half the peak
  double strength = 0.0;        // Pa, peak σ (flexural or compressive)
  double peak_force = 0.0;      // N
  double strain_at_peak = 0.0;
  bool failed = false;  // the load fell below half its peak after bonds broke
  std::int64_t bonds_broken = 0;
  // notched_bending:
  double notch_depth = 0.0, ligament = 0.0;  // m, a and W − a
  double fracture_toughness = 0.0;           // Pa·√m, K_Q from the peak load (Srawley 1976, S/W = 4)
  double work_of_fracture = 0.0;             // J/m², the loader's work over the ligament (RILEM 50-FMC)
  double fracture_energy = 0.0;              // J/m², /energy/fracture over the ligament
};

class CalibrationProbe {
 public:
  // Turns the generated sample into the test: holds/moves its platen layers (compression) or adds
  // support and loader spheres after it (bending, ids from `next_id`, which advances).
  CalibrationProbe(const CalibrationSpec& spec, double radius, dem::LatticeBody& sample,
                   dem::ParticleId& next_id);

  // Before each step: the loader's speed, ramped smoothly to `rate` over `ramp_time`.
  void drive(dem::DemSystem& system) const;
  // After a step: displacement, force, stress, strain now (and the peak so far).
  struct Sample {
    double displacement = 0.0, force = 0.0, stress = 0.0, strain = 0.0;
  };
  Sample measure(const dem::DemSystem& system);
  // The test is over: the load fell below half its peak after a bond broke.
  bool done() const { return done_; }
  CalibrationResult result(const dem::DemSystem& system) const;
  const std::string& test() const { return spec_.test; }
  // Checkpoints: the curve so far and its peak.
  void archive_state(dem::StateArchive& ar);

 private:
  double mean_z(const dem::DemSystem& s, const std::vector<dem::ParticleId>& ids) const;
  CalibrationSpec spec_;
  double span_ = 0.0, width_ = 0.0, depth_ = 0.0, height_ = 0.0, gauge_ = 0.0;
  std::vector<dem::ParticleId> loader_;         // moving kinematic spheres (force measured on them)
  std::vector<dem::ParticleId> mid_, support_;  // bending: bottom spheres at mid-span / over supports
  std::vector<dem::ParticleId> top_, bottom_;   // compression: the platen layers
  double ref_a_ = 0.0, ref_b_ = 0.0;            // their mean z at the start
  double loader_z0_ = 0.0;                      // the loader's z at the start (bending)
  double notch_ = 0.0;                          // notched_bending: the pre-crack's depth (whole layers)
  double quiet_from_ = -1.0;  // loader travel since which the load has stayed below 1 % of the peak
  double peak_travel_ = 0.0;  // loader travel at the peak
  std::vector<Sample> samples_;
  double peak_ = 0.0;
  std::size_t peak_at_ = 0;
  bool done_ = false;
};

}  // namespace brash::app
