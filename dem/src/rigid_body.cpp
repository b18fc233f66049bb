#include "brash/dem/rigid_body.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace brash::dem {

Vec3 RigidBody::omega_of(const Vec3& angular_momentum) const {
  const Vec3 body = q.conjugate() * angular_momentum;
  return q * Vec3(body.x() / inertia.x(), body.y() / inertia.y(), body.z() / inertia.z());
}

void RigidBody::drift(double dt) {
  x += dt * v;
  q = free_rotation(q, L, inertia, dt);
}

namespace {

// The exact flow of H_k = π_k²/(2·I_k) over τ: a rotation of the body about its own axis k by
// τ·π_k/I_k (π = q⁻¹·L, the body-frame angular momentum; L stays fixed in space).
Quat rotate_about_axis(const Quat& q, const Vec3& L, const Vec3& inertia, int k, double tau) {
  const Vec3 body = q.conjugate() * L;
  const double angle = tau * body[k] / inertia[k];
  Quat r(Eigen::AngleAxisd(angle, Vec3::Unit(k)));
  Quat out = q * r;
  out.normalize();
  return out;
}

}  // namespace

Quat free_rotation(const Quat& q, const Vec3& L, const Vec3& inertia, double dt) {
  Quat out = rotate_about_axis(q, L, inertia, 0, 0.5 * dt);
  out = rotate_about_axis(out, L, inertia, 1, 0.5 * dt);
  out = rotate_about_axis(out, L, inertia, 2, dt);
  out = rotate_about_axis(out, L, inertia, 1, 0.5 * dt);
  return rotate_about_axis(out, L, inertia, 0, 0.5 * dt);
}

RigidBody make_rigid_body(const std::vector<MemberState>& members, int floe) {
  if (members.empty()) throw std::invalid_argument("rigid body without members");
  RigidBody b;
  b.floe = floe;
  Vec3 mx = Vec3::Zero(), mv = Vec3::Zero();
  for (const MemberState& m : members) {
    if (!(m.mass > 0.0)) throw std::invalid_argument("rigid body member without mass");
    b.mass += m.mass;
    mx += m.mass * m.x;
    mv += m.mass * m.v;
  }
  b.x = mx / b.mass;
  b.v = mv / b.mass;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const MemberState& m : members) {
    const Vec3 r = m.x - b.x;
    I += m.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()) +
         m.inertia * Eigen::Matrix3d::Identity();
    b.L += m.mass * r.cross(m.v - b.v) + m.inertia * m.w;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d R = eig.eigenvectors();  // columns: principal axes in space, ascending moments
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  b.inertia = eig.eigenvalues();
  b.q = Quat(R);
  b.q.normalize();
  const Quat to_body = b.q.conjugate();
  for (const MemberState& m : members) {
    b.members.push_back(m.id);
    b.offsets.push_back(to_body * (m.x - b.x));
    b.member_q.push_back((to_body * m.q).normalized());
  }
  return b;
}

}  // namespace brash::dem
