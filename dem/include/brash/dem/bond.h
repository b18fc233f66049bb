#pragma once
// Breakable parallel bonds (docs/design/PHYSICS.md §1.2): a beam of radius R_b = λ_b·min(R_a, R_b) joining two
// sphere centres, carrying normal and shear force, bending and twisting moment, updated incrementally
// from the relative motion in the bond's frame; broken for good when the outer-fibre stress reaches
// the tensile strength or the shear strength (Potyondy & Cundall 2004, "A bonded-particle model for
// rock", Int. J. Rock Mech. Min. Sci. 41:1329–1364, §2.2; Mohr–Coulomb shear strength as in the
// linear parallel bond of PFC 5).
//
// Signs: n is the unit vector from a to b; extension ΔL = L − L₀ > 0 and the normal force
// F_n = k_bn·ΔL > 0 in tension. The stored shear force, bending and twisting moment are those acting
// on a; b receives the opposite force and moments.
#include <cstdint>
#include <limits>

#include "brash/dem/types.h"

namespace brash::dem {

struct BondParams {
  double youngs_modulus = 0.0;                                        // Pa
  double shear_modulus = 0.0;                                         // Pa
  double radius_ratio = 1.0;                                          // λ_b
  double damping_ratio = 0.1;                                         // ζ_b, of every mode
  double tensile_strength = std::numeric_limits<double>::infinity();  // σ_t, Pa
  double cohesion = std::numeric_limits<double>::infinity();          // c, Pa
  double friction_angle = 0.0;                                        // φ, rad
  // σ_c, Pa (ours, docs/physics-choices.md §29): crushing when −F_n/A + |M_b|·R_b/I ≥ σ_c
  double compressive_strength = std::numeric_limits<double>::infinity();
  // ε_p (ours, docs/failure-laws.md "Plastic bonds"): 0 = a bond breaks at σ_c. Above 0 it
  // yields there instead: its compressive axial force is held at (σ_c − |M_b|·R_b/I)·A while it
  // shortens plastically, and it breaks once the plastic shortening reaches ε_p·L₀ (or when bending
  // alone reaches σ_c). With rate dependence the yield stress is σ_c·rate_factor(ε̇): viscoplastic.
  double plastic_shortening = 0.0;
  // G_f, J/m² (docs/failure-laws.md "Softening bonds"): 0 = a bond breaks at σ_t. Above 0 it
  // softens instead: once its outer-fibre stress reaches σ_t its forces and moments are scaled by
  // 1 − D, D driven by the energy-equivalent strain e = √(2U/(E·A·L₀)) (U: the elastic energy of its
  // undamaged forces, less a compressive axial force's) so that E·e·(1 − D) falls linearly from its value at the onset e₀ to 0 at
  // e_f = 2G_f/(E·e₀·L₀), where it breaks. The work of breaking it is G_f·A whatever L₀ and whatever
  // the mix of stretch, bending, shear and twist (the crack band: Bažant & Oh 1983).
  double fracture_energy = 0.0;
  // β, the moment-contribution factor of PFC's linear parallel bond (Itasca PFC 7 manual, "Linear
  // Parallel Bond Model"; docs/failure-laws.md "Bending in the failure test"): the bending and twisting
  // moments enter the failure stresses as σ = F_n/A + β·|M_b|·R_b/I and τ = |F_s|/A + β·|M_t|·R_b/J
  // (and the yield test). 1 = Potyondy & Cundall (2004); the moments act on the spheres in full whatever β.
  double moment_factor = 1.0;
  // Strain-rate dependence of the compressive strength σ_c and the cohesion c (ours,
  // docs/physics-choices.md §31): both are multiplied by rate_factor(ε̇) of the bond's low-pass
  // filtered axial strain rate. rate_transition = ε̇_t > 0 switches it on (0: rate-independent).
  double rate_transition = 0.0;  // ε̇_t, 1/s: the ductile-to-brittle transition
  double rate_exponent = 0.22;   // m: ductile branch σ ∝ ε̇^m (Timco & Frederking 1990)
  double brittle_ratio = 0.5;    // strength above ε̇_t over the strength at ε̇_t
  double rate_time = 0.01;       // τ, s: time constant of the strain-rate filter
};

// The strength factor at filtered axial strain rate `rate` (1/s, either sign): 1 without rate
// dependence; (max(|ε̇|, 10⁻³·ε̇_t)/ε̇_t)^m below ε̇_t (ductile: strength rises with rate, held
// at its value three decades below the transition); brittle_ratio at and above ε̇_t.
double rate_factor(const BondParams& p, double rate);

enum class BondFailure : std::uint8_t { none = 0, tension = 1, shear = 2, compression = 3 };

struct Bond {
  ParticleId a = 0, b = 0;                        // persistent ids
  int params = 0;                                 // index into the parameter table
  double length0 = 0.0;                           // L₀, m
  double radius = 0.0;                            // R_b, m
  double area = 0.0, inertia = 0.0, polar = 0.0;  // A, I, J
  double k_n = 0.0, k_s = 0.0, k_b = 0.0, k_t = 0.0;
  Vec3 normal = Vec3::UnitX();      // n at the last update
  double normal_force = 0.0;        // elastic, > 0 in tension
  Vec3 shear_force = Vec3::Zero();  // elastic, on a, in the tangent plane
  Vec3 bend_moment = Vec3::Zero();  // on a, in the tangent plane
  double twist_moment = 0.0;        // on a, along n
  double strain_rate = 0.0;         // low-pass filtered axial strain rate, 1/s (> 0 extending)
  double plastic = 0.0;  // plastic change of length ΔL_p ≤ 0, m: F_n = k_n·(L − L₀ − ΔL_p)
  double kappa = 0.0;    // softening: largest energy-equivalent strain e since the onset, else 0
  double onset = 0.0;    // softening: e₀, the energy-equivalent strain at the onset (0: not begun)
  double damage = 0.0;   // D of a softening bond: its forces are (1 − D)× the elastic ones
  bool broken = false;
};

// A bond between spheres of radii r_a, r_b whose centres are `distance` apart.
Bond make_bond(ParticleId a, ParticleId b, int params, const BondParams& p, double r_a, double r_b,
               const Vec3& x_a, const Vec3& x_b);

// The state the update needs. `v_*`, `w_*`: velocities over the step (the half-step velocities of
// velocity Verlet: x(t+dt) = x(t) + dt·v), for the increments; `v_*_damp`, `w_*_damp`: velocities at the
// force time, for the dashpots. Inverse masses and inertias (0 = fixed).
struct BondKinematics {
  Vec3 x_a, x_b;
  Vec3 v_a, w_a, v_b, w_b;
  Vec3 v_a_damp, w_a_damp, v_b_damp, w_b_damp;
  double inv_mass_a = 0.0, inv_mass_b = 0.0, inv_inertia_a = 0.0, inv_inertia_b = 0.0;
};

// What a bond applies to its two spheres (b receives −force_a).
struct BondForces {
  Vec3 force_a = Vec3::Zero(), torque_a = Vec3::Zero(), torque_b = Vec3::Zero();
};

struct BondResult {
  BondForces forces;
  // J, dashpots, plastic and softening work over this step (and the released energy of a break)
  double dissipated = 0.0;
  double crushed = 0.0;   // J, of dissipated: plastic work of a yielding bond over this step
  double softened = 0.0;  // J, of dissipated: work of a softening bond's damage over this step
  double released = 0.0;  // J, of dissipated: the elastic energy released by a break
  BondFailure failure = BondFailure::none;
};

// Constants of a parameter set that the per-step update would otherwise recompute (tan φ, and the
// smallest rate factor, min(brittle_ratio, 10^(−3m)), which lets most bonds skip the rate factor).
struct BondConstants {
  double tan_friction = 0.0;
  double min_rate_factor = 1.0;
  // The cohesion and compressive strength at the smallest rate factor (the failure pre-check).
  double cohesion_lo = 0.0, compressive_lo = 0.0;
};
BondConstants bond_constants(const BondParams& p);

// The bond's dashpot coefficients c = 2ζ_b·√(k/(1/m_a + 1/m_b)) for the normal and shear modes and
// 2ζ_b·√(k/(1/I_a + 1/I_b)) for bending and twist: constant while the bond and its spheres are.
struct BondDampers {
  double c_n = 0.0, c_s = 0.0, c_b = 0.0, c_t = 0.0;
};
BondDampers bond_dampers(const Bond& bond, const BondParams& p, double inv_mass_a, double inv_mass_b,
                         double inv_inertia_a, double inv_inertia_b);

// Advances the bond by `dt` (0 at start-up: no increment), checks failure, and returns the force and
// torques it applies (zero once broken, including the step at which it breaks; its elastic energy is
// then reported as dissipated). `c` = bond_constants(p), `d` = bond_dampers(bond, p, masses of k).
BondResult update_bond(Bond& bond, const BondParams& p, const BondConstants& c, const BondDampers& d,
                       const BondKinematics& k, double dt);
inline BondResult update_bond(Bond& bond, const BondParams& p, const BondKinematics& k, double dt) {
  return update_bond(bond, p, bond_constants(p),
                     bond_dampers(bond, p, k.inv_mass_a, k.inv_mass_b, k.inv_inertia_a, k.inv_inertia_b), k,
                     dt);
}

// The damage of a softening bond at energy-equivalent strain e ≥ e₀ (its onset): D = 1 − σ(e)/(E·e),
// σ(e) falling linearly from E·e₀ at e₀ to 0 at e_f = max(e₀, 2G_f/(E·e₀·L₀)) (bond.h,
// fracture_energy); 1 at and beyond e_f.
double softening_damage(const BondParams& p, double length0, double onset, double e);

// Energy of a bond's elastic forces, ½F²/k summed over its four modes, J (damage not applied).
double elastic_force_energy(const Bond& bond);
// Elastic energy stored in an intact bond ((1 − D)× that of its elastic forces), J.
double bond_energy(const Bond& bond);

// Outer-fibre stresses of the current state: σ_max = F_n/A + |M_b|·R_b/I, τ_max = |F_s|/A + |M_t|·R_b/J.
double bond_sigma(const Bond& bond);
// Outer-fibre compressive stress: σ_c,max = −F_n/A + |M_b|·R_b/I (> 0 in compression).
double bond_sigma_compressive(const Bond& bond);
double bond_tau(const Bond& bond);

}  // namespace brash::dem
