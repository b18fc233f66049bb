// Bonds that fail with a law instead of at once (docs/failure-laws.md "Plastic bonds",
// "Softening bonds"; bond.h).
// - A plastic bond under slow shortening: F = k_n·u to u_y = σ_c·L₀/E, then σ_c·A flat until the
//   plastic shortening reaches ε_p·L₀, where it breaks; the plastic work σ_c·A·ε_p·L₀ (one
//   increment); unloading from the plateau is elastic with slope k_n and a permanent set.
// - A softening bond under slow extension, for two sphere radii: the force rises as k_n·u to σ_t·A,
//   then falls linearly to zero at u_f = 2G_f/σ_t (1e-6 of σ_t·A); the work of breaking it is G_f·A
//   for both radii (2e-3: one increment of 10³), where a brittle bond's (½σ_t²·A·L₀/E) doubles with
//   the radius; the force is (1 − D)× the elastic one on unloading (secant) and the damage stays.
// - The moment factor β: a bond in pure bending or twist fails at the closed-form angle ∝ 1/β.
// - A plastic bond whose yield stress moves books the work done on it less its elastic energy (1e-9).
#include <gtest/gtest.h>

#include <cmath>

#include "brash/dem/bond.h"

using namespace brash::dem;

namespace {

struct BondRig {
  BondParams p;
  Bond bond;
  double dt = 1e-4;
  explicit BondRig(double plastic_shortening, double fracture_energy = 0.0, double radius = 0.05) {
    p.youngs_modulus = 1e9;
    p.shear_modulus = 4e8;
    p.damping_ratio = 0.0;
    p.compressive_strength = 2e6;
    p.plastic_shortening = plastic_shortening;
    if (fracture_energy > 0.0) {
      p.tensile_strength = 0.6e6;
      p.fracture_energy = fracture_energy;
    }
    bond = make_bond(0, 1, 0, p, radius, radius, Vec3::Zero(), Vec3(2.0 * radius, 0.0, 0.0));
  }
  // b moved to L₀ − u, its velocity over the step (u − u_prev)/dt towards a.
  BondResult to(double u, double u_prev) {
    BondKinematics k;
    k.x_a = Vec3::Zero();
    k.x_b = Vec3(bond.length0 - u, 0.0, 0.0);
    const Vec3 vb(-(u - u_prev) / dt, 0.0, 0.0);
    k.v_a = k.w_a = k.w_b = k.v_a_damp = k.w_a_damp = k.w_b_damp = Vec3::Zero();
    k.v_b = k.v_b_damp = vb;
    k.inv_mass_a = k.inv_mass_b = 1.0;
    k.inv_inertia_a = k.inv_inertia_b = 1.0;
    return update_bond(bond, p, k, dt);
  }
};

}  // namespace

TEST(PlasticBond, ForceShorteningCurveAndBreak) {
  BondRig rig(0.05);
  const double area = rig.bond.area, L0 = rig.bond.length0, k_n = rig.bond.k_n;
  const double f_y = rig.p.compressive_strength * area, u_y = f_y / k_n, u_break = u_y + 0.05 * L0;
  const double du = 1e-3 * u_break;
  double work = 0.0, u_prev = 0.0, broke_at = -1.0;
  for (int k = 1; k <= 2000; ++k) {
    const double u = k * du;
    const BondResult r = rig.to(u, u_prev);
    work += r.crushed;
    if (r.failure != BondFailure::none) {
      EXPECT_EQ(r.failure, BondFailure::compression);
      broke_at = u;
      break;
    }
    const double f = -rig.bond.normal_force;  // compressive force
    if (u < u_y * (1 - 1e-9)) {
      EXPECT_NEAR(f, k_n * u, 1e-9 * f_y) << u;
    } else {
      EXPECT_NEAR(f, f_y, 1e-9 * f_y) << "the plateau at σ_c·A, u = " << u;
    }
    u_prev = u;
  }
  ASSERT_GT(broke_at, 0.0) << "it broke";
  EXPECT_NEAR(broke_at, u_break, 1.5 * du);  // at the first increment past it
  EXPECT_NEAR(work, f_y * 0.05 * L0, 1.5 * f_y * du);
}

TEST(PlasticBond, UnloadsElasticallyWithAPermanentSet) {
  BondRig rig(0.05);
  const double k_n = rig.bond.k_n, f_y = rig.p.compressive_strength * rig.bond.area;
  const double u_y = f_y / k_n, u_max = u_y + 0.02 * rig.bond.length0;
  const int n = 1000;
  double u_prev = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double u = u_max * k / n;
    ASSERT_EQ(rig.to(u, u_prev).failure, BondFailure::none);
    u_prev = u;
  }
  const double set = -rig.bond.plastic;
  EXPECT_NEAR(set, u_max - u_y, 1e-12);
  for (int k = n - 1; k >= 0; --k) {  // back to the start: the bond ends in tension by k_n·set
    const double u = u_max * k / n;
    const BondResult r = rig.to(u, u_prev);
    ASSERT_EQ(r.failure, BondFailure::none);
    EXPECT_EQ(r.crushed, 0.0);
    EXPECT_NEAR(rig.bond.normal_force, k_n * (set - u), 1e-9 * f_y) << u;
    u_prev = u;
  }
  EXPECT_EQ(-rig.bond.plastic, set);
}

TEST(PlasticBond, WithoutPlasticShorteningItBreaksAtItsStrength) {
  BondRig rig(0.0);
  const double f_y = rig.p.compressive_strength * rig.bond.area, u_y = f_y / rig.bond.k_n;
  double u_prev = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    const double u = k * 1e-3 * u_y;
    const BondResult r = rig.to(u, u_prev);
    if (r.failure != BondFailure::none) {
      EXPECT_NEAR(u, u_y, 1e-3 * u_y);
      EXPECT_EQ(r.crushed, 0.0);
      EXPECT_NEAR(r.released, 0.5 * f_y * u_y, 2e-3 * f_y * u_y);
      return;
    }
    u_prev = u;
  }
  FAIL() << "it did not break";
}

namespace {

// Pulls the softening bond of radius R to extension u_to in n increments from u_from; sums the work
// of the force on the extension (trapezoid) and the bond's softening and release; returns whether it
// broke.
struct Pull {
  double work = 0.0, softened = 0.0, released = 0.0, peak = 0.0;
  bool broke = false;
};
Pull pull(BondRig& rig, double u_from, double u_to, int n,
          double (*expected)(const BondRig&, double) = nullptr) {
  Pull out;
  double u_prev = u_from, f_prev = rig.bond.normal_force * (1.0 - rig.bond.damage);
  for (int k = 1; k <= n && !out.broke; ++k) {
    const double u = u_from + (u_to - u_from) * k / n;
    const BondResult r = rig.to(-u, -u_prev);  // BondRig::to shortens by its argument
    out.softened += r.softened;
    out.released += r.released;
    out.broke = r.failure != BondFailure::none;
    const double f = out.broke ? 0.0 : rig.bond.normal_force * (1.0 - rig.bond.damage);
    out.work += 0.5 * (f + f_prev) * (u - u_prev);
    out.peak = std::max(out.peak, f);
    if (expected && !out.broke) {
      EXPECT_NEAR(f, expected(rig, u), 1e-6 * rig.p.tensile_strength * rig.bond.area) << u;
    }
    u_prev = u;
    f_prev = f;
  }
  return out;
}

// The closed form of the monotonic pull: k_n·u to u_t = σ_t·L₀/E, then σ_t·A·(u_f − u)/(u_f − u_t).
double softening_force(const BondRig& rig, double u) {
  const double a = rig.bond.area, s = rig.p.tensile_strength, l0 = rig.bond.length0;
  const double u_t = s * l0 / rig.p.youngs_modulus, u_f = 2.0 * rig.p.fracture_energy / s;
  return u <= u_t ? rig.bond.k_n * u : std::max(0.0, s * a * (u_f - u) / (u_f - u_t));
}

}  // namespace

TEST(SofteningBond, BreakingTakesItsFractureEnergyWhateverTheRadius) {
  const double g_f = 50.0;  // J/m²: u_f = 2G_f/σ_t = 0.17 mm against u_t = 0.06 mm at R = 0.05 m
  for (const double radius : {0.05, 0.1}) {
    BondRig rig(0.0, g_f, radius);
    const double u_f = 2.0 * g_f / rig.p.tensile_strength;
    const Pull p = pull(rig, 0.0, 1.2 * u_f, 1200, softening_force);
    ASSERT_TRUE(p.broke) << "R = " << radius;
    EXPECT_NEAR(p.peak, rig.p.tensile_strength * rig.bond.area, 2e-3 * p.peak);
    const double g = g_f * rig.bond.area;
    EXPECT_NEAR(p.work, g, 2e-3 * g) << "the work of breaking it is G_f·A, R = " << radius;
    EXPECT_NEAR(p.softened + p.released, p.work, 2e-3 * g) << "and the bond booked it";
  }
  // Without it, the work per area of a bond is its elastic energy at σ_t, ½σ_t²·L₀/E: ∝ R.
  double per_area[2];
  for (int k = 0; k < 2; ++k) {
    BondRig rig(0.0, 0.0, 0.05 * (k + 1));
    rig.p.tensile_strength = 0.6e6;
    const Pull p = pull(rig, 0.0, 2.0 * 0.6e6 * rig.bond.length0 / rig.p.youngs_modulus, 2000);
    ASSERT_TRUE(p.broke);
    per_area[k] = p.released / rig.bond.area;
  }
  EXPECT_NEAR(per_area[1] / per_area[0], 2.0, 0.01);
}

TEST(SofteningBond, UnloadsOnTheSecantAndKeepsItsDamage) {
  BondRig rig(0.0, 50.0);
  const double u_f = 2.0 * 50.0 / rig.p.tensile_strength;
  ASSERT_FALSE(pull(rig, 0.0, 0.5 * u_f, 500).broke);
  const double damage = rig.bond.damage;
  ASSERT_GT(damage, 0.1);
  ASSERT_LT(damage, 0.9);
  const Pull back = pull(rig, 0.5 * u_f, 0.25 * u_f, 250);
  EXPECT_FALSE(back.broke);
  EXPECT_EQ(back.softened, 0.0) << "no damage on unloading";
  EXPECT_EQ(rig.bond.damage, damage);
  EXPECT_NEAR(rig.bond.normal_force * (1.0 - damage), (1.0 - damage) * rig.bond.k_n * 0.25 * u_f,
              1e-9 * rig.p.tensile_strength * rig.bond.area);
}

namespace {

// A bond bent (or twisted) by equal and opposite spins ±ω/2 of its spheres about `axis`: no shear
// force and no turn of its frame, the moment rises as k·ωt. Returns the angle at which it broke
// (−1 if it did not by `theta_max`) and the failure mode.
struct Bent {
  double theta = -1.0;
  BondFailure mode = BondFailure::none;
};
// Sphere a at the origin, b at (length, 0, 0) moving away at `stretch_rate`, the two spun at ∓ω/2
// about `axis`.
BondKinematics spun(double length, double stretch_rate, const Vec3& axis, double omega) {
  BondKinematics k;
  k.x_a = Vec3::Zero();
  k.x_b = Vec3(length, 0.0, 0.0);
  k.v_a = k.v_a_damp = Vec3::Zero();
  k.v_b = k.v_b_damp = Vec3(stretch_rate, 0.0, 0.0);
  k.w_a = k.w_a_damp = -0.5 * omega * axis;
  k.w_b = k.w_b_damp = 0.5 * omega * axis;
  k.inv_mass_a = k.inv_mass_b = k.inv_inertia_a = k.inv_inertia_b = 1.0;
  return k;
}

Bent bend(BondParams p, const Vec3& axis, double theta_max, int steps) {
  const double radius = 0.05, dt = 1e-4, omega = theta_max / (steps * dt);
  Bond bond = make_bond(0, 1, 0, p, radius, radius, Vec3::Zero(), Vec3(2.0 * radius, 0.0, 0.0));
  const BondKinematics k = spun(bond.length0, 0.0, axis, omega);
  for (int s = 1; s <= steps; ++s) {
    const BondResult r = update_bond(bond, p, k, dt);
    if (r.failure != BondFailure::none) return Bent{s * omega * dt, r.failure};
  }
  return Bent{};
}

}  // namespace

// The moment factor β (bond.h, moment_factor; PFC's linear parallel bond): in pure bending the
// outer-fibre stress is β·k_b·θ·R_b/I = β·E·θ·R_b/L₀, so a bond breaks in tension at
// θ_t = σ_t·L₀/(β·E·R_b); in pure twist τ = β·k_t·θ·R_b/J = β·G·θ·R_b/L₀ reaches the cohesion at
// θ_s = c·L₀/(β·G·R_b). Within one increment of 10³; β = 0 never breaks by moments.
TEST(MomentFactor, MomentsEnterTheFailureStressesScaledByBeta) {
  BondParams p;
  p.youngs_modulus = 1e9;
  p.shear_modulus = 4e8;
  p.damping_ratio = 0.0;
  p.tensile_strength = 0.6e6;
  p.cohesion = 1.0e6;
  const double L0 = 0.1, r_b = 0.05;
  const double theta_t = p.tensile_strength * L0 / (p.youngs_modulus * r_b);
  const double theta_s = p.cohesion * L0 / (p.shear_modulus * r_b);
  for (const double beta : {1.0, 0.5, 0.25}) {
    p.moment_factor = beta;
    const Bent b = bend(p, Vec3::UnitZ(), 2.0 * theta_t / beta, 2000);
    EXPECT_EQ(b.mode, BondFailure::tension) << "β = " << beta;
    EXPECT_NEAR(b.theta, theta_t / beta, 1.5e-3 * theta_t / beta) << "bending, β = " << beta;
    const Bent t = bend(p, Vec3::UnitX(), 2.0 * theta_s / beta, 2000);
    EXPECT_EQ(t.mode, BondFailure::shear) << "β = " << beta;
    EXPECT_NEAR(t.theta, theta_s / beta, 1.5e-3 * theta_s / beta) << "twist, β = " << beta;
  }
  p.moment_factor = 0.0;
  EXPECT_LT(bend(p, Vec3::UnitZ(), 20.0 * theta_t, 2000).theta, 0.0);
  EXPECT_LT(bend(p, Vec3::UnitX(), 20.0 * theta_s, 2000).theta, 0.0);
}

// A plastic bond whose yield stress moves (rate dependence: the shortening speed alternates between
// two values every 50 steps, so the filtered strain rate and σ_c·rate_factor rise and fall): the
// plastic work it books equals the work done on it, Σ ½(F_old + F)·Δu, less its elastic energy at
// the end, to round-off (1e-9), where booking F·ΔΔL_p missed the energy released as the yield stress
// fell.
TEST(PlasticBond, WorkBalancesWhileTheYieldStressMoves) {
  BondRig rig(0.05);
  rig.p.rate_transition = 1.0;  // 1/s; the bond's rate is about 0.1–0.5 /s here
  rig.p.rate_time = 0.01;
  const double du_fast = 5e-6, du_slow = 1e-6;
  double u = 0.0, u_prev = 0.0, f_prev = 0.0, work_in = 0.0, booked = 0.0;
  int yielded = 0;
  for (int k = 0; k < 1500; ++k) {  // to 4.5 mm: short of the break at ε_p·L₀ = 5 mm
    u += (k / 50) % 2 == 0 ? du_fast : du_slow;
    const BondResult r = rig.to(u, u_prev);
    ASSERT_EQ(r.failure, BondFailure::none) << k;
    const double f = -rig.bond.normal_force;
    work_in += 0.5 * (f_prev + f) * (u - u_prev);
    booked += r.crushed;
    yielded += r.crushed > 0.0 ? 1 : 0;
    u_prev = u;
    f_prev = f;
  }
  ASSERT_GT(yielded, 1000) << "it yielded over most of the loading";
  const double elastic = 0.5 * f_prev * f_prev / rig.bond.k_n;
  EXPECT_NEAR(booked, work_in - elastic, 1e-9 * work_in);
}

namespace {

// A softening bond (R = `radius`, L₀ = 2R) stretched by u and bent by θ in proportion, u = s·u_max and
// θ = s·θ_max for s rising to 1 in `steps` increments (θ: equal and opposite spins of its spheres about z,
// no shear force). Sums the work of the applied force and moment, F·Δu + M·Δθ (trapezoid), and what
// the bond booked (softened + released), until it breaks.
struct Loaded {
  double work = 0.0, booked = 0.0;
  bool broke = false;
};
Loaded stretch_and_bend(const BondParams& p, double radius, double u_max, double theta_max, int steps) {
  const double dt = 1e-4;
  Bond bond = make_bond(0, 1, 0, p, radius, radius, Vec3::Zero(), Vec3(2.0 * radius, 0.0, 0.0));
  const double L0 = bond.length0, du = u_max / steps, dtheta = theta_max / steps;
  Loaded out;
  double f_prev = 0.0, m_prev = 0.0;
  for (int s = 1; s <= steps && !out.broke; ++s) {
    const BondKinematics k = spun(L0 + s * du, du / dt, Vec3::UnitZ(), dtheta / dt);
    const BondResult r = update_bond(bond, p, k, dt);
    out.booked += r.softened + r.released;
    out.broke = r.failure != BondFailure::none;
    const double intact = out.broke ? 0.0 : 1.0 - bond.damage;
    const double f = intact * bond.normal_force, m = intact * bond.bend_moment.norm();
    out.work += 0.5 * (f_prev + f) * du + 0.5 * (m_prev + m) * dtheta;
    f_prev = f;
    m_prev = m;
  }
  return out;
}

}  // namespace

// The work of breaking a softening bond is G_f·A whatever the mix of stretch and bending (bond.h,
// fracture_energy: the damage follows the energy-equivalent strain e = √(2U/(E·A·L₀)), whose
// softening triangle has the area G_f/L₀). In pure bending with β = 1 the onset is at the outer-fibre
// strain σ_t/E, where e₀ = σ_t/(2E), and it breaks at θ_f = 2L₀·e_f/R_b with e_f = 2G_f/(E·e₀·L₀);
// a law on the outer-fibre strain instead took a third of G_f·A in a notched beam. Two radii, pure
// bending and stretch with bending at u/L₀ = θ·R_b/L₀ (equal outer-fibre strains); within 2e-3
// (one increment of 4·10³ over the softening branch's length).
TEST(SofteningBond, BreakingTakesItsFractureEnergyInBendingToo) {
  BondParams p;
  p.youngs_modulus = 1e9;
  p.shear_modulus = 4e8;
  p.damping_ratio = 0.0;
  p.tensile_strength = 0.6e6;
  p.cohesion = 1e9;  // no shear failure
  p.fracture_energy = 50.0;
  for (const double radius : {0.05, 0.1}) {
    const double L0 = 2.0 * radius, area = M_PI * radius * radius;
    const double e0 = p.tensile_strength / (2.0 * p.youngs_modulus);
    const double theta_f = 2.0 * L0 * (2.0 * p.fracture_energy / (p.youngs_modulus * e0 * L0)) / radius;
    const Loaded bent = stretch_and_bend(p, radius, 0.0, 1.2 * theta_f, 4800);
    ASSERT_TRUE(bent.broke) << "R = " << radius;
    EXPECT_NEAR(bent.work, p.fracture_energy * area, 2e-3 * p.fracture_energy * area)
        << "bending, R = " << radius;
    EXPECT_NEAR(bent.booked, bent.work, 2e-3 * bent.work) << "bending, R = " << radius;
    const double theta = 0.5 * theta_f;  // mixed: u/L₀ = θ·R/L₀
    const Loaded mixed = stretch_and_bend(p, radius, theta * radius, theta, 4800);
    ASSERT_TRUE(mixed.broke) << "R = " << radius;
    EXPECT_NEAR(mixed.work, p.fracture_energy * area, 2e-3 * p.fracture_energy * area)
        << "mixed, R = " << radius;
    EXPECT_NEAR(mixed.booked, mixed.work, 2e-3 * mixed.work) << "mixed, R = " << radius;
  }
}
