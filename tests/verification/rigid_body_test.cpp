// The rigid body of spheres (dem/rigid_body.h) against the closed forms of the free rotor (Landau &
// Lifshitz, Mechanics, §§32–37): mass properties, conservation of angular momentum and energy, the
// precession of a symmetric top and the stability of rotation about the principal axes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "brash/dem/rigid_body.h"

using namespace brash::dem;

namespace {

// Spheres of mass m at ±a·x̂, ±b·ŷ, ±c·ẑ (six, not in line) with own inertia j each: principal moments
// I_x = 2m(b² + c²) + 6j, I_y = 2m(a² + c²) + 6j, I_z = 2m(a² + b²) + 6j; rotated by `turn`.
std::vector<MemberState> six_spheres(double a, double b, double c, double m, double j, const Quat& turn,
                                     const Vec3& centre = Vec3::Zero()) {
  std::vector<MemberState> s;
  const Vec3 p[6] = {{a, 0, 0}, {-a, 0, 0}, {0, b, 0}, {0, -b, 0}, {0, 0, c}, {0, 0, -c}};
  for (int k = 0; k < 6; ++k) {
    MemberState ms;
    ms.id = k;
    ms.mass = m;
    ms.inertia = j;
    ms.x = centre + turn * p[k];
    s.push_back(ms);
  }
  return s;
}

// Angular momentum about the centre and kinetic energy summed over the member spheres moving with the
// body (v_i = V + ω × r_i, ω_i = ω): computed from the spheres, independent of the body's own L.
struct Sums {
  Vec3 L = Vec3::Zero();
  double energy = 0.0;
};
Sums sphere_sums(const RigidBody& b, double m, double j) {
  Sums s;
  const Vec3 w = b.omega();
  for (std::size_t k = 0; k < b.members.size(); ++k) {
    const Vec3 r = b.q * b.offsets[k];
    const Vec3 v = b.v + w.cross(r);
    s.L += m * r.cross(v - b.v) + j * w;
    s.energy += 0.5 * m * v.squaredNorm() + 0.5 * j * w.squaredNorm();
  }
  return s;
}

const Quat kTurn = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));

}  // namespace

TEST(RigidBody, MassPropertiesOfSixSpheres) {
  const double m = 2.0, j = 0.01, a = 1.0, b = 0.6, c = 0.3;
  const RigidBody body = make_rigid_body(six_spheres(a, b, c, m, j, kTurn, Vec3(1, -2, 3)));
  EXPECT_DOUBLE_EQ(body.mass, 12.0);
  EXPECT_NEAR((body.x - Vec3(1, -2, 3)).norm(), 0.0, 1e-14);
  // Ascending: I_z = 2m(a² + b²) + 6j is the largest, I_x the smallest.
  EXPECT_NEAR(body.inertia.x(), 2 * m * (b * b + c * c) + 6 * j, 1e-12);
  EXPECT_NEAR(body.inertia.y(), 2 * m * (a * a + c * c) + 6 * j, 1e-12);
  EXPECT_NEAR(body.inertia.z(), 2 * m * (a * a + b * b) + 6 * j, 1e-12);
  // The smallest moment belongs to the axis through the spheres at ±a (the longest arm).
  EXPECT_NEAR(std::abs((body.q * Vec3::UnitX()).dot(kTurn * Vec3::UnitX())), 1.0, 1e-12);
  EXPECT_GT(body.q.toRotationMatrix().determinant(), 0.0);
  for (std::size_t k = 0; k < 6; ++k)
    EXPECT_NEAR((body.member_position(k) - six_spheres(a, b, c, m, j, kTurn, Vec3(1, -2, 3))[k].x).norm(),
                0.0, 1e-13);
}

// A torque-free asymmetric body over 10⁵ steps: the angular momentum summed over the spheres stays
// to 1e-12 relative, the energy oscillates without drift (within 1e-6 relative).
TEST(RigidBody, FreeAsymmetricBodyKeepsAngularMomentumAndEnergy) {
  const double m = 1.0, j = 0.004;
  std::vector<MemberState> s = six_spheres(1.0, 0.6, 0.3, m, j, kTurn);
  const Vec3 w0(0.3, 2.0, 0.5);  // near the intermediate axis: the hardest case, it tumbles
  for (MemberState& ms : s) {
    ms.v = w0.cross(ms.x);
    ms.w = w0;
  }
  RigidBody body = make_rigid_body(s);
  const Sums start = sphere_sums(body, m, j);
  EXPECT_NEAR((start.L - body.L).norm(), 0.0, 1e-13 * body.L.norm());
  const double dt = 1e-3;
  double e_min = start.energy, e_max = start.energy, e_first = 0.0, e_last = 0.0;
  for (int step = 0; step < 100000; ++step) {
    body.kick(0.5 * dt);  // zero torque: the kicks leave L as it is
    body.drift(dt);
    body.kick(0.5 * dt);
    const Sums now = sphere_sums(body, m, j);
    EXPECT_LT((now.L - start.L).norm(), 1e-12 * start.L.norm()) << "step " << step;
    if ((now.L - start.L).norm() >= 1e-12 * start.L.norm()) break;
    e_min = std::min(e_min, now.energy);
    e_max = std::max(e_max, now.energy);
    if (step < 10000) e_first = std::max(e_first, std::abs(now.energy - start.energy));
    if (step >= 90000) e_last = std::max(e_last, std::abs(now.energy - start.energy));
  }
  EXPECT_LT((e_max - e_min) / start.energy, 1e-6);
  // No drift: the error band of the last 10⁴ steps is that of the first (bounded, not growing).
  EXPECT_LT(e_last, 2.0 * e_first + 1e-15 * start.energy);
}

// A symmetric top (I₁ = I₂): in the body frame ω precesses about the symmetry axis at
// Ω = ω₃·(I₃ − I₁)/I₁ (Landau & Lifshitz §33), within 0.1 %.
TEST(RigidBody, SymmetricTopPrecessesAtTheClosedFormRate) {
  const double m = 1.0, j = 0.01;
  std::vector<MemberState> s = six_spheres(1.0, 1.0, 0.4, m, j, Quat::Identity());  // I_x = I_y < I_z
  const Vec3 w0(0.4, 0.0, 3.0);
  for (MemberState& ms : s) {
    ms.v = w0.cross(ms.x);
    ms.w = w0;
  }
  RigidBody body = make_rigid_body(s);
  const double I1 = body.inertia.x(), I3 = body.inertia.z();
  ASSERT_NEAR(body.inertia.x(), body.inertia.y(), 1e-12);
  // The symmetry axis is the body's third (largest moment); ω₃ is its component of ω.
  const double w3 = (body.q.conjugate() * body.omega()).z();
  const double Omega = w3 * (I3 - I1) / I1;
  const double dt = 1e-4, period = 2 * M_PI / std::abs(Omega);
  // The body-frame angle of ω's transverse part: unwrap it over five periods.
  auto transverse_angle = [&] {
    const Vec3 wb = body.q.conjugate() * body.omega();
    return std::atan2(wb.y(), wb.x());
  };
  double last = transverse_angle(), total = 0.0;
  const int steps = int(std::round(5 * period / dt));
  for (int k = 0; k < steps; ++k) {
    body.kick(0.5 * dt);
    body.drift(dt);
    body.kick(0.5 * dt);
    const double a = transverse_angle();
    double d = a - last;
    d -= 2 * M_PI * std::round(d / (2 * M_PI));
    total += d;
    last = a;
  }
  const double measured = total / (steps * dt);
  // Euler's equations for I₁ = I₂: dω₁/dt = −Ω·ω₂, dω₂/dt = Ω·ω₁: the transverse part turns at Ω.
  ASSERT_GT(std::abs(total), 4 * 2 * M_PI) << "five turns";
  EXPECT_NEAR(measured, Omega, 1e-3 * std::abs(Omega));
}

// Rotation about the axes of the largest and smallest moments is stable, about the intermediate one
// unstable (Landau & Lifshitz §37): a 1e-4 perturbation stays below 1e-3 of ω about axes 1 and 3 and
// grows to order one about axis 2 within the time 10/λ, λ = ω·√((I₂ − I₁)(I₃ − I₂)/(I₁I₃)).
TEST(RigidBody, RotationAboutTheIntermediateAxisIsUnstable) {
  const double m = 1.0, j = 0.004;
  const std::vector<MemberState> base = six_spheres(1.0, 0.6, 0.3, m, j, Quat::Identity());
  const RigidBody ref = make_rigid_body(base);
  const Vec3 I = ref.inertia;
  for (int axis = 0; axis < 3; ++axis) {
    RigidBody body = ref;
    const double w = 2.0;
    Vec3 wb = 1e-4 * w * Vec3::Ones();
    wb[axis] = w;
    body.L = body.q * Vec3(I.x() * wb.x(), I.y() * wb.y(), I.z() * wb.z());
    const double lambda = w * std::sqrt((I.y() - I.x()) * (I.z() - I.y()) / (I.x() * I.z()));
    const double dt = 1e-3, t_end = 10.0 / lambda;
    double largest = 0.0;  // the largest transverse part of the body-frame ω, relative to ω
    for (double t = 0.0; t < t_end; t += dt) {
      body.kick(0.5 * dt);
      body.drift(dt);
      body.kick(0.5 * dt);
      Vec3 now = body.q.conjugate() * body.omega();
      now[axis] = 0.0;
      largest = std::max(largest, now.norm() / w);
    }
    if (axis == 1) {
      EXPECT_GT(largest, 0.1) << "the intermediate axis: the perturbation grows";
    } else {
      EXPECT_LT(largest, 1e-3) << "axis " << axis << ": stable";
    }
  }
}
