// Water on particles against closed forms (docs/design/PHYSICS.md §1.3, issue 5):
// - a free sphere floats with submerged cap volume × ρ_w = mass, within 0.5 %;
// - a bonded lattice sheet floats at draft (ρ_i/ρ_w)·h, within 0.5 %;
// - a released floe heaves at f = (1/2π)·√(ρ_w·g·A_wp/(m + m_a)), within 5 %, and without drag keeps
//   its energy (buoyancy is a potential);
// - a free sphere and a floe at rest in a current u follow their drag law's history
//   (m + m_a)·dv/dt = k·(u − v)², i.e. v(t) = u − u/(1 + u·k·t/(m + m_a)), within 2 %.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "brash/dem/dem_system.h"
#include "brash/dem/ice_field.h"

using namespace brash::dem;

namespace {

constexpr double kRhoI = 910.0, kRhoW = 1025.0, kG = 9.81;

WaterSettings water(double cd = 0.5, double cf = 1.0, double cs = 0.005, double ca = 0.0,
                    Vec3 u = Vec3::Zero()) {
  WaterSettings w;
  w.enabled = true;
  w.density = kRhoW;
  w.level = 0.0;
  w.gravity = kG;
  w.current = u;
  w.drag = cd;
  w.form_drag = cf;
  w.skin_drag = cs;
  w.added_mass = ca;
  return w;
}

std::unique_ptr<DemSystem> make_system(const WaterSettings& w, double dt) {
  Material ice{"ice", kRhoI, 1e9, 0.3, 0.3, 0.2, false, -5};
  DemSettings s;
  s.gravity = Vec3(0, 0, -kG);
  s.dt = dt;
  s.water = w;
  return std::make_unique<DemSystem>(std::vector<Material>{ice}, s);
}

// Depth h of a floating free sphere: π·h²·(3R − h)/3 · ρ_w = ρ_i · 4/3·π·R³ (bisection).
double floating_depth(double R) {
  const double target = kRhoI / kRhoW * 4.0 / 3.0 * M_PI * R * R * R;
  double lo = 0, hi = 2 * R;
  for (int i = 0; i < 200; ++i) {
    const double h = 0.5 * (lo + hi);
    (submerged_volume(false, R, h) < target ? lo : hi) = h;
  }
  return 0.5 * (lo + hi);
}

// A bonded nx × ny floe, `layers` thick (R = thickness/(2·layers)), bottom at z_bottom.
void add_floe(DemSystem& sys, int nx, int ny, int layers, double thickness, double z_bottom,
              double zeta = 0.3) {
  const double R = thickness / (2 * layers);
  const Region2 region{0.0, nx * 2 * R, 0.0, ny * 2 * R};
  const FloeField field = generate_level_sheet(region, 2 * R, {});
  BondParams bp;
  bp.youngs_modulus = 1e7;  // stiff enough for a rigid floe here, and a longer time step
  bp.shear_modulus = 1e7 / 2.6;
  bp.damping_ratio = zeta;
  LatticeBodySpec spec;
  spec.radius = R;
  spec.layers = layers;
  spec.z_bottom = z_bottom;
  spec.density = kRhoI;
  spec.bond_params = sys.add_bond_params(bp);
  const LatticeBody body = build_lattice_body(field, region, spec);
  add_lattice_body(sys, body);
}

double mean_z(const DemSystem& sys) {
  double z = 0;
  for (const Vec3& x : sys.particles().x) z += x.z();
  return z / double(sys.particles().size());
}
double mean_vx(const DemSystem& sys) {
  double v = 0;
  for (const Vec3& x : sys.particles().v) v += x.x();
  return v / double(sys.particles().size());
}

// dt = 0.25 of the critical step of the bonded lattice (docs/design/PHYSICS.md §1.4).
void initialize_with_safe_dt(DemSystem& sys) {
  sys.initialize();
  sys.set_dt(0.25 * sys.estimate_time_step(0.1).dt_crit);
}

}  // namespace

TEST(Water, FreeSphereFloatsWithSubmergedVolumeTimesDensityEqualToMass) {
  const double R = 0.1;
  auto sys = make_system(water(2.0), 2e-4);
  SphereInit s;
  s.radius = R;
  s.mass = kRhoI * 4.0 / 3.0 * M_PI * R * R * R;
  s.inertia = 0.4 * s.mass * R * R;
  s.position = Vec3(0, 0, 0.0);  // half submerged: released far from equilibrium (h = R, not 1.5 R)
  sys->add_sphere(s);
  sys->initialize();
  while (sys->time() < 60.0) sys->step();
  const double h = submerged_depth(sys->water(), sys->particles().x[0].z(), R);
  EXPECT_NEAR(submerged_volume(false, R, h) * kRhoW / s.mass, 1.0, 0.005);
  EXPECT_LT(sys->particles().v[0].norm(), 1e-2);  // quadratic drag: the heave dies out slowly
  EXPECT_NEAR(h / floating_depth(R), 1.0, 0.005);
}

TEST(Water, LatticeSheetFloatsAtDensityRatioTimesThickness) {
  const double h = 0.2;
  auto sys = make_system(water(), 5e-5);
  // Released 5 mm too high. Form drag acts on the wet bottom only on downward strokes (the top face
  // is dry), so the heave decays slowly (no wave radiation in the model): the draft is the mean over
  // 10 s, ≈ 12 periods (the partial period adds at most 5 mm/(π·12) ≈ 0.1 mm).
  add_floe(*sys, 6, 6, 2, h, -kRhoI / kRhoW * h + 0.005);
  initialize_with_safe_dt(*sys);
  double sum = 0;
  long count = 0;
  while (sys->time() < 10.0) {
    sys->step();
    sum += mean_z(*sys);
    ++count;
  }
  const double draft = -(sum / double(count) - h / 2);  // the mean centre is mid-thickness
  EXPECT_NEAR(draft / (kRhoI / kRhoW * h), 1.0, 0.005) << "draft " << draft;
}

TEST(Water, ReleasedFloeHeavesAtTheHydrostaticFrequency) {
  const double h = 0.2, side = 0.6;
  for (double ca : {0.0, 0.5}) {
    auto sys = make_system(water(0.5, 0.0, 0.0, ca), 5e-5);
    const double draft = kRhoI / kRhoW * h;
    add_floe(*sys, 6, 6, 2, h, -draft + 0.005);  // 5 mm above equilibrium, no drag
    initialize_with_safe_dt(*sys);
    const double m = kRhoI * side * side * h, area = side * side;
    const double f = std::sqrt(kRhoW * kG * area / (m * (1 + ca))) / (2 * M_PI);
    const double z_eq = -draft + h / 2;
    // Upward zero crossings of z − z_eq over a few periods.
    std::vector<double> up;
    double prev = mean_z(*sys) - z_eq;
    while (sys->time() < 5.5 / f) {
      sys->step();
      const double now = mean_z(*sys) - z_eq;
      if (prev < 0 && now >= 0) up.push_back(sys->time() - sys->dt() * now / (now - prev));
      prev = now;
    }
    ASSERT_GE(up.size(), 4u);
    const double period = (up.back() - up.front()) / double(up.size() - 1);
    EXPECT_NEAR(1.0 / period / f, 1.0, 0.05)
        << "C_a = " << ca << ": f = " << 1 / period << " Hz, expected " << f;
    if (ca == 0.0) {
      const EnergyReport e = sys->energy();
      EXPECT_LT(std::abs(e.residual), 1e-2 * 0.5 * kRhoW * kG * area * 0.005 * 0.005 + 1e-9)
          << "residual " << e.residual << " J";
    }
  }
}

TEST(Water, FreeSphereInACurrentFollowsTheQuadraticDragHistory) {
  const double R = 0.1, u = 0.2, cd = 0.5;
  for (double ca : {0.0, 0.5}) {
    auto sys = make_system(water(cd, 1.0, 0.005, ca, Vec3(u, 0, 0)), 2e-4);
    const double hf = floating_depth(R);
    SphereInit s;
    s.radius = R;
    s.mass = kRhoI * 4.0 / 3.0 * M_PI * R * R * R;
    s.inertia = 0.4 * s.mass * R * R;
    s.position = Vec3(0, 0, R - hf);  // h = z_w − (z − R)
    sys->add_sphere(s);
    sys->initialize();
    const double k = 0.5 * kRhoW * cd * segment_area(R, hf);
    const double M = s.mass + ca * kRhoW * submerged_volume(false, R, hf);
    for (double t : {1.0, 3.0, 10.0, 30.0}) {
      while (sys->time() < t - 1e-9) sys->step();
      const double expected = u - u / (1 + u * k * t / M);
      EXPECT_NEAR(sys->particles().v[0].x() / expected, 1.0, 0.02) << "C_a " << ca << ", t = " << t;
    }
  }
}

TEST(Water, FloeInACurrentFollowsFormAndSkinDrag) {
  const double h = 0.2, u = 0.2, cf = 1.0, cs = 0.005;
  const int nx = 8, ny = 5;
  auto sys = make_system(water(0.5, cf, cs, 0.0, Vec3(u, 0, 0)), 5e-5);
  const double draft = kRhoI / kRhoW * h;
  add_floe(*sys, nx, ny, 2, h, -draft);
  initialize_with_safe_dt(*sys);
  const double cell = h / 2, width = ny * cell, length = nx * cell;
  const double M = kRhoI * width * length * h;
  const double k = 0.5 * kRhoW * (cf * width * draft + cs * width * length);
  for (double t : {2.0, 5.0, 10.0}) {
    while (sys->time() < t - 1e-9) sys->step();
    const double expected = u - u / (1 + u * k * t / M);
    EXPECT_NEAR(mean_vx(*sys) / expected, 1.0, 0.02) << "t = " << t;
  }
}
