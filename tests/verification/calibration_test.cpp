// Calibration scenes (issue 5; docs/design/PHYSICS.md §1.2 "Calibration"; docs/calibration.md): the virtual
// uniaxial compression prism and three-point bending beam of apps/scenes/ measure the macroscopic
// Young's modulus and strengths of the bonded simple-cubic lattice, which have closed forms:
//
//  compression along a lattice axis: only the axial bonds (area A_b = π·λ²·R², on a cell of 4R²)
//    carry load, so E = π·λ²·E_b/4 and σ_c = π·λ²·σ_c,b/4 (the axial bonds crush together);
//  bending of n layers (λ = 1): the lattice beam's EI, axial bonds at z_i = (i − (n−1)/2)·2R plus
//    each bond's own E_b·I_b, over the gross b·h³/12 gives E = (π/4)·E_b·(1 − 1/(4n²)); the bottom
//    bond next to the loaded column, at x = S/2 − R, reaches σ = E_b·κ·(z_o + R_b) = E_b·κ·h/2 = σ_t
//    at σ_f = (π/4)·σ_t·(1 − 1/(4n²)) / (1 − 2R/S).
// Tolerances: 1 % for compression (exact but for the sampling of the peak at 1 ms), 2 % for bending
// (Euler–Bernoulli: the shear deflection of an S/h = 16 beam is below 1 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "brash_test_support.h"

using namespace brash;

namespace {

struct Curve {
  double modulus = 0.0, peak = 0.0;
  std::vector<double> events;  // mode of each break
};

Curve run_calibration(const std::string& scene, const std::string& name, const std::string& sets) {
  const std::filesystem::path dir = test::fresh_dir(name);
  const test::CommandResult r =
      test::run_brash("run " + (test::scenes_dir() / scene).string() + " -o " + dir.string() + " " + sets);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("calibration test complete"), std::string::npos) << "the specimen did not fail:\n"
                                                                           << r.output;
  const auto stress = test::read_dataset(dir / "history.h5", "/calibration/stress");
  const auto strain = test::read_dataset(dir / "history.h5", "/calibration/strain");
  EXPECT_EQ(stress.units, "Pa");
  Curve c;
  std::size_t k_peak = 0;
  for (std::size_t k = 0; k < stress.values.size(); ++k)
    if (stress.values[k] > stress.values[k_peak]) k_peak = k;
  c.peak = stress.values[k_peak];
  // Slope of the rising branch between 10 % and 50 % of the peak (least squares).
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k <= k_peak; ++k) {
    const double s = stress.values[k], e = strain.values[k];
    if (s < 0.1 * c.peak || s > 0.5 * c.peak) continue;
    n += 1, sx += e, sy += s, sxx += e * e, sxy += e * s;
  }
  EXPECT_GE(n, 10) << "too few samples on the elastic branch";
  c.modulus = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const auto ev = test::read_dataset(dir / "history.h5", "/bonds/events");
  for (std::size_t k = 0; k + 4 < ev.values.size(); k += 5) c.events.push_back(ev.values[k + 4]);
  return c;
}

constexpr double kEb = 1.27e9, kSigmaT = 0.65e6, kSigmaC = 2.5e6;  // the scenes' bond parameters

}  // namespace

TEST(Calibration, CompressionPrismModulusAndStrength) {
  for (double lambda : {1.0, 0.8}) {
    const Curve c = run_calibration("calibration_compression.toml",
                                    "calib_compression_" + std::to_string(int(lambda * 10)),
                                    "--set ice.0.bonds.radius_ratio=" + std::to_string(lambda));
    const double factor = M_PI * lambda * lambda / 4.0;
    EXPECT_NEAR(c.modulus / (factor * kEb), 1.0, 0.01) << "λ = " << lambda;
    EXPECT_NEAR(c.peak / (factor * kSigmaC), 1.0, 0.01) << "λ = " << lambda;
    ASSERT_FALSE(c.events.empty());
    EXPECT_EQ(c.events.front(), 3.0) << "compression prism: the axial bonds crush first (mode 3)";
  }
}

TEST(Calibration, ThreePointBendingModulusAndFlexuralStrength) {
  const int n = 2;
  const double R = 0.05, S = 3.2;  // the scene's radius (0.2 m / 4) and span
  const Curve c = run_calibration("calibration_bending.toml", "calib_bending", "");
  const double lattice = (M_PI / 4.0) * (1.0 - 1.0 / (4.0 * n * n));
  EXPECT_NEAR(c.modulus / (lattice * kEb), 1.0, 0.02);
  EXPECT_NEAR(c.peak / (lattice * kSigmaT / (1.0 - 2.0 * R / S)), 1.0, 0.02);
  ASSERT_FALSE(c.events.empty());
  EXPECT_EQ(c.events.front(), 1.0) << "the beam fails in tension at its bottom fibre first";
}

// Strain-rate-dependent strength (docs/physics-choices.md §31). In the prism every axial bond strains
// at the specimen's rate ε̇ = v/L, L = 0.7 m the centre distance of the platen layers (8 layers of
// 2R = 0.1 m), so the compressive strength is π·σ_c,b/4 · f(ε̇): (ε̇/ε̇_t)^0.22 below the transition
// (ductile; Timco & Frederking 1990's exponent), brittle_ratio above it. The ramp (10 ms) and the
// rate filter (2 ms) settle long before the peak (about 40–140 ms). Tolerance 2 %: the 1 ms sampling
// of the peak and the filter's lag, largest at the fastest rate.
TEST(Calibration, RateDependentCompressiveStrength) {
  const double L = 0.7, factor = M_PI / 4.0;
  const std::string common =
      " --set calibration.ramp_time=0.01 --set ice.0.bonds.strain_rate_time=0.002 --set ice.0.bonds.strain_rate_transition=";
  for (double v : {0.005, 0.02}) {
    const Curve c =
        run_calibration("calibration_compression.toml", "calib_rate_" + std::to_string(int(v * 1000)),
                        "--set calibration.rate=" + std::to_string(v) + common + "1.0");
    const double f = std::pow(v / L, 0.22);
    EXPECT_NEAR(c.peak / (factor * kSigmaC * f), 1.0, 0.02) << "ductile branch, platen at " << v << " m/s";
    ASSERT_FALSE(c.events.empty());
    EXPECT_EQ(c.events.front(), 3.0);
  }
  // Above the transition (ε̇ = 0.0143 s⁻¹ > 10⁻³ s⁻¹): the brittle strength, independent of rate.
  const Curve b =
      run_calibration("calibration_compression.toml", "calib_rate_brittle",
                      "--set calibration.rate=0.01 --set ice.0.bonds.brittle_ratio=0.6" + common + "0.001");
  EXPECT_NEAR(b.peak / (factor * kSigmaC * 0.6), 1.0, 0.02) << "brittle branch";
}

// The notched beam (apps/scenes/calibration_notched.toml; docs/calibration.md "Fracture toughness"):
// W = 0.4 m deep, b = 0.1 m, a pre-crack a = W/2, S = 1.65 m (1.7 m with R = 0.05 m), softening bonds with G_f = 25 J/m²,
// β = 1; 8 layers of R = 0.025 m and 4 layers of R = 0.05 m. The closed form of the lattice (cells of
// 4R², λ = 1): its fracture energy is G = (π/4)·G_f whatever R, since a straight crack through the
// ligament breaks one bond of area πR² per cell, each taking G_f·πR² (the bond's law,
// bond_failure_test.cpp, whatever its mix of stretch and bending; the first law, on the outer-fibre
// strain, gave a third of it here). Checked:
//  - every break lies in the ligament (the mid-span plane above the notch);
//  - the fracture energy booked over the ligament is G within 2 % (the run stops with the last bonds
//    below 1 % of the peak load) for both radii;
//  - the loader is the only work input: the work of fracture (its work over the ligament, RILEM
//    50-FMC) is at least G (to 1 %), the excess the bonds' dashpots, and the energy balance closes
//    to 1 % of that work;
//  - summary.json's K_Q is Srawley's (1976) calibration at the peak load.
// K_Q itself depends on the beam's depth and on R (docs/calibration.md: the peak is set by the
// discrete crack tip as much as by G) and is not asserted against a closed form.
TEST(Calibration, NotchedBeamFractureEnergyIsTheLatticesWhateverTheRadius) {
  const double b = 0.1, W = 0.4, a = 0.2, g_f = 25.0;
  const double g_lattice = M_PI / 4.0 * g_f, ligament = b * (W - a);
  for (const int layers : {8, 4}) {
    const double R = W / (2.0 * layers);
    const std::filesystem::path dir = test::fresh_dir("calib_notched_" + std::to_string(layers));
    const test::CommandResult r =
        test::run_brash("run " + (test::scenes_dir() / "calibration_notched.toml").string() + " -o " +
                        dir.string() + " --threads 2 --set ice.0.layers=" + std::to_string(layers));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_NE(r.output.find("calibration test complete"), std::string::npos) << "not broken through:\n"
                                                                             << r.output;
    const std::filesystem::path h5 = dir / "history.h5";
    const auto ev = test::read_dataset(h5, "/bonds/events");
    ASSERT_GE(ev.values.size(), 5u) << layers << " layers: no break";
    for (std::size_t k = 0; k + 4 < ev.values.size(); k += 5) {
      EXPECT_NEAR(ev.values[k + 1], 0.9, 0.25 * R)
          << layers << " layers: break " << k / 5 << " off the ligament";
      EXPECT_GT(ev.values[k + 3], a - 0.5 * W - R) << layers << " layers: break " << k / 5 << " in the notch";
    }
    const double fracture = test::read_dataset(h5, "/energy/fracture").values.back();
    const double work = test::read_dataset(h5, "/energy/external_work").values.back();
    const double residual = test::read_dataset(h5, "/energy/residual").values.back();
    EXPECT_NEAR(fracture / (g_lattice * ligament), 1.0, 0.02) << layers << " layers";
    EXPECT_GE(work, 0.99 * g_lattice * ligament) << layers << " layers";
    EXPECT_LT(std::abs(residual), 0.01 * work) << layers << " layers";
    EXPECT_NEAR(test::summary_number(dir, "fracture_energy"), fracture / ligament, 1e-9 * g_lattice);
    EXPECT_NEAR(test::summary_number(dir, "work_of_fracture"), work / ligament, 1e-9 * g_lattice);
    const auto force = test::read_dataset(h5, "/calibration/force");
    const double f_max = *std::max_element(force.values.begin(), force.values.end()), al = a / W;
    const double f_al = 3.0 * std::sqrt(al) * (1.99 - al * (1.0 - al) * (2.15 - 3.93 * al + 2.7 * al * al)) /
                        (2.0 * (1.0 + 2.0 * al) * std::pow(1.0 - al, 1.5));
    const double S = test::summary_number(dir, "span");  // the support columns nearest 2W either side
    EXPECT_NEAR(S / W, 4.0, 2.0 * R / W) << layers << " layers";
    const double k_q = f_max * S / (b * std::pow(W, 1.5)) * f_al;
    EXPECT_NEAR(test::summary_number(dir, "fracture_toughness"), k_q, 1e-6 * k_q) << layers << " layers";
  }
}

// A notched beam that cannot be set up is refused before the run, naming the key and what was
// expected (exit 2): a notch of no layer or of the whole depth, an odd number of columns (no
// mid-span plane between two), a span far from Srawley's four depths.
TEST(Calibration, NotchedBeamRefusesAnImpossibleSpecimen) {
  const std::string scene = (test::scenes_dir() / "calibration_notched.toml").string();
  const struct {
    std::string sets, expected;
  } cases[] = {
      {"--set calibration.notch_depth=0.01", "calibration.notch_depth"},
      {"--set calibration.notch_depth=0.4", "expected 1 to 7 layers"},
      {"--set ice.0.region.x=[0.0,1.85]", "even number of columns"},
      {"--set calibration.span=1.0", "expected 3.5–4.5 depths"},
  };
  for (const auto& c : cases) {
    const std::filesystem::path dir = test::fresh_dir("calib_notched_bad");
    const test::CommandResult r = test::run_brash("run " + scene + " -o " + dir.string() + " " + c.sets);
    EXPECT_EQ(r.exit_code, 2) << c.sets << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.sets << "\n" << r.output;
  }
}
