// Parallel bonds (see bond.h; docs/design/PHYSICS.md §1.2; Potyondy & Cundall 2004).
#include "brash/dem/bond.h"

#include <algorithm>
#include <cmath>

#include "bond_frame.h"

namespace brash::dem {
namespace {

double damper(double zeta, double k, double inv_sum) {
  if (zeta <= 0.0 || inv_sum <= 0.0) return 0.0;
  return 2.0 * zeta * std::sqrt(k / inv_sum);
}

// A bond whose compressive outer-fibre stress reached its strength `yield_stress` (bond.h,
// plastic_shortening): without plasticity it breaks; with it the axial force is returned to the
// yield surface, F_n = −(σ_y − σ_bending)·A, and the plastic shortening takes up the difference. Its
// work is ½(F_old + F_n)·ΔΔL_p, F_old the force of the step before: what the step's work on the bond,
// ½(F_old + F_n)·ΔL, leaves after the change of the elastic energy, so the balance closes also while
// the yield stress moves (rate dependence, bending). It breaks when bending alone reaches σ_y or
// ΔL_p reaches −ε_p·L₀.
BondFailure yield_in_compression(Bond& bond, const BondParams& p, double yield_stress, double bending,
                                 double length, double force_old, double& work) {
  const double axial = yield_stress - bending;  // the compressive axial stress the bond can carry
  if (!(p.plastic_shortening > 0.0) || !(axial > 0.0)) return BondFailure::compression;
  const double force = -axial * bond.area;
  const double plastic = length - bond.length0 - force / bond.k_n;
  work += 0.5 * (force_old + force) * (plastic - bond.plastic);  // both ≤ 0 while it shortens: work > 0
  bond.plastic = plastic;
  bond.normal_force = force;
  return -plastic >= p.plastic_shortening * bond.length0 ? BondFailure::compression : BondFailure::none;
}

// A bond whose outer-fibre tensile stress `sigma` (of its elastic forces) reached σ_t, or a softening
// bond already past its onset: without a fracture energy it breaks (returns false). A softening bond
// drives its damage by e of the energy of its forces less a compressive axial force's; it
// takes its onset e₀ where the stress first reaches σ_t (e scaled back by σ_t/σ to the crossing, exact
// for a proportional path), raises κ to e where that is past its largest so far, and its damage with
// it; the work (D_new − D_old)·U is `work`. Returns false once D reaches 1 (it breaks).
bool soften(Bond& bond, const BondParams& p, double sigma, double& work) {
  if (!(p.fracture_energy > 0.0)) return false;
  const double u = elastic_force_energy(bond);
  // e counts the axial energy only in tension: a crack does not grow by being closed.
  const double closing = bond.normal_force < 0.0 && bond.k_n > 0.0
                             ? 0.5 * bond.normal_force * bond.normal_force / bond.k_n
                             : 0.0;
  const double e =
      std::sqrt(2.0 * std::max(0.0, u - closing) / (p.youngs_modulus * bond.area * bond.length0));
  if (!(bond.onset > 0.0)) bond.onset = sigma > p.tensile_strength ? e * p.tensile_strength / sigma : e;
  if (e > bond.kappa) {
    const double d_old = bond.damage;
    bond.kappa = e;
    bond.damage = std::max(d_old, softening_damage(p, bond.length0, bond.onset, e));
    work += (bond.damage - d_old) * u;
  }
  return bond.damage < 1.0;
}

}  // namespace

Bond make_bond(ParticleId a, ParticleId b, int params, const BondParams& p, double r_a, double r_b,
               const Vec3& x_a, const Vec3& x_b) {
  Bond bond;
  bond.a = a;
  bond.b = b;
  bond.params = params;
  const Vec3 d = x_b - x_a;
  bond.length0 = d.norm();
  bond.normal = d / bond.length0;
  bond.radius = p.radius_ratio * std::min(r_a, r_b);
  bond.area = M_PI * bond.radius * bond.radius;
  bond.inertia = 0.25 * M_PI * std::pow(bond.radius, 4);
  bond.polar = 2.0 * bond.inertia;
  bond.k_n = p.youngs_modulus * bond.area / bond.length0;
  bond.k_s = p.shear_modulus * bond.area / bond.length0;
  bond.k_b = p.youngs_modulus * bond.inertia / bond.length0;
  bond.k_t = p.shear_modulus * bond.polar / bond.length0;
  return bond;
}

double softening_damage(const BondParams& p, double length0, double onset, double e) {
  // e_f = 2G_f/(E·e₀·L₀): the triangle under E·e(1 − D) against e is G_f/L₀ (per volume), so the work
  // of breaking is G_f·A. At least e₀: a bond whose elastic energy at the onset already exceeds G_f·A
  // cannot soften and breaks there.
  const double e_f = std::max(onset, 2.0 * p.fracture_energy / (p.youngs_modulus * onset * length0));
  if (e <= onset) return 0.0;
  if (e >= e_f) return 1.0;
  return 1.0 - onset * (e_f - e) / (e * (e_f - onset));
}

double elastic_force_energy(const Bond& b) {
  double e = 0.0;
  if (b.k_n > 0.0) e += 0.5 * b.normal_force * b.normal_force / b.k_n;
  if (b.k_s > 0.0) e += 0.5 * b.shear_force.squaredNorm() / b.k_s;
  if (b.k_b > 0.0) e += 0.5 * b.bend_moment.squaredNorm() / b.k_b;
  if (b.k_t > 0.0) e += 0.5 * b.twist_moment * b.twist_moment / b.k_t;
  return e;
}

double bond_energy(const Bond& b) { return b.broken ? 0.0 : (1.0 - b.damage) * elastic_force_energy(b); }

namespace {
// The terms of the outer-fibre stresses (bond.h): normal F_n/A, bending |M_b|·R_b/I, and
// τ = |F_s|/A + |M_t|·R_b/J.
inline double normal_stress(const Bond& b) { return b.normal_force / b.area; }
inline double bending_stress(const Bond& b) { return b.bend_moment.norm() * b.radius / b.inertia; }
inline double failure_shear_stress(const Bond& b, double beta) {
  return b.shear_force.norm() / b.area + beta * std::abs(b.twist_moment) * b.radius / b.polar;
}
inline double shear_stress(const Bond& b) { return failure_shear_stress(b, 1.0); }
}  // namespace

double bond_sigma(const Bond& b) { return normal_stress(b) + bending_stress(b); }
double bond_sigma_compressive(const Bond& b) { return -normal_stress(b) + bending_stress(b); }
double bond_tau(const Bond& b) { return shear_stress(b); }

double rate_factor(const BondParams& p, double rate) {
  if (!(p.rate_transition > 0.0)) return 1.0;
  const double r = std::abs(rate);
  if (r >= p.rate_transition) return p.brittle_ratio;
  return std::pow(std::max(r, 1e-3 * p.rate_transition) / p.rate_transition, p.rate_exponent);
}

BondConstants bond_constants(const BondParams& p) {
  BondConstants c;
  c.tan_friction = std::tan(p.friction_angle);
  if (p.rate_transition > 0.0) c.min_rate_factor = std::min(p.brittle_ratio, std::pow(1e-3, p.rate_exponent));
  c.cohesion_lo = c.min_rate_factor * p.cohesion;
  c.compressive_lo = c.min_rate_factor * p.compressive_strength;
  return c;
}

BondDampers bond_dampers(const Bond& bond, const BondParams& p, double inv_mass_a, double inv_mass_b,
                         double inv_inertia_a, double inv_inertia_b) {
  const double inv_m = inv_mass_a + inv_mass_b, inv_i = inv_inertia_a + inv_inertia_b;
  return BondDampers{damper(p.damping_ratio, bond.k_n, inv_m), damper(p.damping_ratio, bond.k_s, inv_m),
                     damper(p.damping_ratio, bond.k_b, inv_i), damper(p.damping_ratio, bond.k_t, inv_i)};
}

BondResult update_bond(Bond& bond, const BondParams& p, const BondConstants& c, const BondDampers& dampers,
                       const BondKinematics& k, double dt) {
  BondResult r;
  if (bond.broken) return r;
  using kernel::v3;
  using kernel::vec;
  const Vec3 d = k.x_b - k.x_a;
  const double length = d.norm();
  const Vec3 n = d / length;
  const Vec3 lever_a = 0.5 * d;  // bond centre − x_a; the centre − x_b is −lever_a

  // 1. Carry the stored tangential force and bending moment with the bond's frame: the turn of n,
  //    then the mean spin of the two spheres about n (Potyondy & Cundall 2004, eq. 8 and after).
  if (dt > 0.0) {
    const double phi = 0.5 * (k.w_a + k.w_b).dot(n) * dt;
    const bool series = bond_frame::spin_series_holds(phi);
    const double c_spin = series ? bond_frame::cos_series(phi) : std::cos(phi);
    const double s_spin = series ? bond_frame::sin_series(phi) : std::sin(phi);
    const Vec3 axis = bond.normal.cross(n);
    const double c_turn = bond.normal.dot(n);
    const bool flip = bond_frame::half_turn(c_turn);
    auto carry = [&](const Vec3& v) {
      return vec(bond_frame::carry(v3(v), v3(axis), v3(n), c_turn, c_spin, s_spin, flip, phi != 0.0));
    };
    bond.shear_force = carry(bond.shear_force);
    bond.bend_moment = carry(bond.bend_moment);
    bond.shear_force -= bond.shear_force.dot(n) * n;  // round-off
    bond.bend_moment -= bond.bend_moment.dot(n) * n;
  }
  bond.normal = n;

  // 2. Increments from the relative motion over the step (at the bond centre).
  auto relative = [&](const Vec3& va, const Vec3& wa, const Vec3& vb, const Vec3& wb, Vec3& v_rel,
                      Vec3& w_rel) {
    kernel::V3 vr, wr;
    bond_frame::relative(v3(va), v3(wa), v3(vb), v3(wb), v3(lever_a), vr, wr);
    v_rel = vec(vr);
    w_rel = vec(wr);
  };
  Vec3 v_rel, w_rel;
  relative(k.v_a, k.w_a, k.v_b, k.w_b, v_rel, w_rel);
  if (dt > 0.0) {
    const Vec3 v_t = v_rel - v_rel.dot(n) * n;
    const double w_n = w_rel.dot(n);
    const Vec3 w_t = w_rel - w_n * n;
    bond.shear_force += (bond.k_s * dt) * v_t;
    bond.bend_moment += (bond.k_b * dt) * w_t;
    bond.twist_moment += bond.k_t * dt * w_n;
  }
  const double force_old = bond.normal_force;
  bond.normal_force = bond.k_n * (length - bond.length0 - bond.plastic);
  if (dt > 0.0 && p.rate_transition > 0.0) {
    // First-order low-pass filter of ε̇ = v_rel·n / L₀ (the signed rate: oscillations average out).
    const double a = std::min(1.0, dt / p.rate_time);
    bond.strain_rate += a * (v_rel.dot(n) / bond.length0 - bond.strain_rate);
  }

  // 3. Failure, on the elastic forces (Potyondy & Cundall 2004, eq. 13–14; shear strength
  //    τ_c = max(0, c − σ·tan φ) with σ = F_n/A, tension positive).
  //    With rate dependence, c and σ_c are scaled by rate_factor (the tensile strength is not). The
  //    factor is evaluated only where the stresses reach the strengths at its smallest value.
  //    The normal and bending terms are formed once for σ and σ_c (same values as bond_sigma and
  //    bond_sigma_compressive).
  const double sigma_n = normal_stress(bond), bending = p.moment_factor * bending_stress(bond);
  if ((bond.onset > 0.0 || sigma_n + bending >= p.tensile_strength) &&
      !soften(bond, p, sigma_n + bending, r.softened)) {
    r.failure = BondFailure::tension;
  } else if (bond.damage > 0.0) {
    // softening: no other test until it has broken (shear and crushing act on intact bonds)
  } else {
    const double tau = failure_shear_stress(bond, p.moment_factor), sigma_c = -sigma_n + bending;
    if (tau >= std::max(0.0, c.cohesion_lo - sigma_n * c.tan_friction) || sigma_c >= c.compressive_lo) {
      const double f_rate = rate_factor(p, bond.strain_rate);
      if (tau >= std::max(0.0, f_rate * p.cohesion - sigma_n * c.tan_friction)) {
        r.failure = BondFailure::shear;
      } else if (sigma_c >= f_rate * p.compressive_strength) {
        r.failure = yield_in_compression(bond, p, f_rate * p.compressive_strength, bending, length, force_old,
                                         r.crushed);
      }
    }
  }
  if (r.failure != BondFailure::none) {
    r.released = bond_energy(bond);
    r.dissipated = r.crushed + r.softened + r.released;
    bond.broken = true;
    return r;
  }

  // 4. Dashpots on the velocities at the force time, ζ_b of critical for each mode.
  Vec3 v_d, w_d;
  relative(k.v_a_damp, k.w_a_damp, k.v_b_damp, k.w_b_damp, v_d, w_d);
  const double c_n = dampers.c_n, c_s = dampers.c_s, c_b = dampers.c_b, c_t = dampers.c_t;
  const double vn = v_d.dot(n);
  const Vec3 vt = v_d - vn * n;
  const double wn = w_d.dot(n);
  const Vec3 wt = w_d - wn * n;
  const Vec3 f_damp = (c_n * vn) * n + c_s * vt;
  const Vec3 m_damp = c_b * wt + (c_t * wn) * n;
  r.dissipated = dt * (c_n * vn * vn + c_s * vt.squaredNorm() + c_b * wt.squaredNorm() + c_t * wn * wn);
  r.dissipated += r.crushed + r.softened;

  BondForces& f = r.forces;
  const double intact = 1.0 - bond.damage;  // 1 unless softening (forces: (1 − D)× the elastic ones)
  f.force_a = intact * (bond.normal_force * n + bond.shear_force) + f_damp;
  const Vec3 moment_a = intact * (bond.bend_moment + bond.twist_moment * n) + m_damp;
  const Vec3 lever_torque = lever_a.cross(f.force_a);
  f.torque_a = lever_torque + moment_a;
  f.torque_b = lever_torque - moment_a;
  return r;
}

}  // namespace brash::dem
