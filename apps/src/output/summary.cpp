#include "brash/app/output/summary.h"

#include <omp.h>

#include <cmath>
#include <fstream>

#include "brash/app/cli/commands.h"
#include "brash/app/errors.h"

namespace brash::app {

Json load_statistics_json(const RunLoadStatistics& r) {
  Json j = {{"from", r.from}, {"history_interval", r.history_interval}, {"peak_threshold", r.peak_threshold}};
  if (std::isfinite(r.to)) j["to"] = r.to;
  const char* names[3] = {"x", "y", "z"};
  for (std::size_t d = 0; d < 3; ++d) {
    const LoadStatistics& st = r.direction[d];
    j[names[d]] = {{"mean", st.mean},
                   {"significant", st.significant},
                   {"maximum", st.maximum},
                   {"time_mean", st.time_mean},
                   {"peaks", st.n_peaks},
                   {"peaks_per_minute", st.window > 0.0 ? 60.0 * st.n_peaks / st.window : 0.0},
                   {"loaded_fraction", st.loaded_fraction},
                   {"threshold", st.threshold},
                   {"window", st.window}};
  }
  if (r.coefficient_scale > 0.0) {
    const LoadStatistics& x = r.direction[0];
    j["force_coefficient_x"] = {{"mean", x.mean / r.coefficient_scale},
                                {"significant", x.significant / r.coefficient_scale},
                                {"maximum", x.maximum / r.coefficient_scale},
                                {"time_mean", x.time_mean / r.coefficient_scale},
                                {"scale", r.coefficient_scale},
                                {"basis", r.coefficient_basis}};
  }
  return j;
}

Json run_summary(const Scene& scene, const Simulation& sim, const RunTimes& times,
                 const std::optional<RunLoadStatistics>& loads,
                 const std::optional<CalibrationResult>& calibration) {
  const dem::DemSystem& sys = *sim.system;
  const std::int64_t steps = sys.step_count();
  const double n = double(sys.particles().size());
  Json j = {{"version", kVersion},
            {"scene", scene.file.filename().string()},
            {"n_particles", sys.particles().size()},
            {"n_walls", scene.walls.size()},
            {"n_bonds", sys.bonds().size()},
            {"n_bonds_broken", sys.n_bonds_broken()},
            {"n_extruded", sim.extruded},
            {"dt", sim.dt},
            {"dt_crit", sim.estimate.dt_crit},
            {"contact_time", sim.estimate.contact_time},
            {"n_steps", steps},
            {"simulated_time", sys.time()},
            {"n_neighbor_rebuilds", sys.n_rebuilds()},
            {"wall_time", times.wall}};
  if (times.first_step > 0) {
    j["restarted_at_step"] = times.first_step;
    j["wall_time_total"] = times.wall_total;  // NaN (unknown) is written as null
  }
  j["threads"] = omp_get_max_threads();
  j["particle_steps_per_second"] = times.wall > 0.0 ? n * double(steps - times.first_step) / times.wall : 0.0;
  if (sim.structure) {
    // Where the stepping time went (wall clock, this process: a restarted run counts from the restart).
    const coupling::CoupledStepper::Timing t = sim.structure->stepper->timing();
    j["step_time"] = {{"total", t.step},
                      {"dem", t.dem()},
                      {"contacts", t.contacts},
                      {"structure", t.structure},
                      {"structure_and_coupling_fraction", t.coupling_fraction()}};
  }
  if (loads) j["ice_load_statistics"] = load_statistics_json(*loads);
  if (calibration) {
    const CalibrationResult& c = *calibration;
    const bool bending = c.test == "bending";
    j["calibration"] = {{"test", c.test},
                        {"span", c.span},
                        {"width", c.width},
                        {"depth", c.depth},
                        {"height", c.height},
                        {"gauge", c.gauge},
                        {"youngs_modulus", c.youngs_modulus},
                        {bending                       ? "flexural_strength"
                         : c.test == "notched_bending" ? "nominal_strength"
                                                       : "compressive_strength",
                         c.strength},
                        {"peak_force", c.peak_force},
                        {"strain_at_peak", c.strain_at_peak},
                        {"failed", c.failed},
                        {"bonds_broken", c.bonds_broken}};
    if (c.test == "notched_bending") {
      j["calibration"]["notch_depth"] = c.notch_depth;
      j["calibration"]["ligament"] = c.ligament;
      j["calibration"]["fracture_toughness"] = c.fracture_toughness;
      j["calibration"]["work_of_fracture"] = c.work_of_fracture;
      j["calibration"]["fracture_energy"] = c.fracture_energy;
    }
  }
  return j;
}

void write_json(const std::filesystem::path& file, const Json& j) {
  std::ofstream out(file);
  if (!out) throw OutputError(file.string() + ": cannot create the file");
  out << j.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
  out.close();
  if (out.fail()) throw OutputError(file.string() + ": writing failed (disk full?)");
}

}  // namespace brash::app
