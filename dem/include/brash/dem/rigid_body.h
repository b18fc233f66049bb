#pragma once
// Rigid bodies made of spheres (rigid floes): mass, centre and inertia tensor from the member
// spheres, orientation as a unit quaternion (body = principal frame → space), angular momentum
// about the centre in the space frame. Translation by velocity Verlet; the free rotation over a step
// by the symmetric splitting of the free rotor into rotations about the principal axes,
// R₁(dt/2) R₂(dt/2) R₃(dt) R₂(dt/2) R₁(dt/2) (Dullweber, Reich & Leimkuhler 1997, J. Chem. Phys.
// 107, 5840, "Symplectic splitting methods for rigid body molecular dynamics"): each sub-flow is an
// exact rotation, so the scheme is symplectic, time-reversible and second order; it keeps the
// angular momentum exactly (up to rounding) and the energy without drift (docs/physics-choices.md).
// The step with torque: L += T·dt/2, free rotation over dt, L += T·dt/2 (the same kick–drift–kick
// as the spheres' velocity Verlet).
#include <vector>

#include "brash/dem/types.h"

namespace brash::dem {

// One member sphere as the body is built from it.
struct MemberState {
  ParticleId id = 0;
  double mass = 0.0;     // kg
  double inertia = 0.0;  // kg·m², isotropic (sphere or lattice cell)
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();
  Quat q = Quat::Identity();
};

struct RigidBody {
  int floe = -1;                // the floe id its spheres carry
  double mass = 0.0;            // kg
  Vec3 inertia = Vec3::Ones();  // principal moments I₁ ≤ I₂ ≤ I₃, kg·m²
  Vec3 x = Vec3::Zero();        // centre of mass
  Vec3 v = Vec3::Zero();        // its velocity
  Quat q = Quat::Identity();    // principal frame → space
  Vec3 L = Vec3::Zero();        // angular momentum about the centre, space frame
  Vec3 force = Vec3::Zero();    // the current step's force and torque about the centre
  Vec3 torque = Vec3::Zero();
  std::vector<ParticleId> members;  // in the order the sums run
  std::vector<Vec3> offsets;        // member centres in the body frame
  std::vector<Quat> member_q;       // member orientations in the body frame: q_i = q·member_q

  // ω in the space frame: q·I⁻¹·q⁻¹·L.
  Vec3 omega() const { return omega_of(L); }
  Vec3 omega_of(const Vec3& angular_momentum) const;
  // ½·M·|v|² and ½·ω·L.
  double kinetic_translational() const { return 0.5 * mass * v.squaredNorm(); }
  double kinetic_rotational() const { return 0.5 * omega().dot(L); }
  // v += h·F/M, L += h·T.
  void kick(double h) {
    v += (h / mass) * force;
    L += h * torque;
  }
  // x += dt·v and the free rotation over dt.
  void drift(double dt);
  // Member k's centre, in space.
  Vec3 member_position(std::size_t k) const { return x + q * offsets[k]; }
};

// M = Σ m_i, X = Σ m_i·x_i / M, I = Σ [m_i·(|r_i|²·1 − r_i·r_iᵀ) + I_i·1] with r_i = x_i − X (the
// spheres' own inertia included, so the body's kinetic energy equals the sum of its spheres'),
// V = Σ m_i·v_i / M, L = Σ [m_i·r_i × v_i + I_i·ω_i]. Principal axes from Eigen's
// SelfAdjointEigenSolver, made right-handed. Throws std::invalid_argument without members or with
// a member of no mass.
RigidBody make_rigid_body(const std::vector<MemberState>& members, int floe = -1);

// The free rotation of orientation q with space-frame angular momentum L and principal moments
// `inertia` over dt by the splitting above.
Quat free_rotation(const Quat& q, const Vec3& L, const Vec3& inertia, double dt);

}  // namespace brash::dem
