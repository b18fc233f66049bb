// The vectorized opening kick and drift (dem/src/drift.cpp) against the one-particle form written
// with Eigen (velocity Verlet, docs/design/PHYSICS.md §1.4): same velocities and positions to the bit, the same
// orientation to round-off (|Δq| < 1e-15), unit quaternions kept, q untouched where ω = 0, and the
// displacement flag exactly where a particle left its skin.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "brash/dem/drift.h"
#include "brash/dem/types.h"

namespace brash::dem {
namespace {

struct Particles {
  std::vector<Vec3> x, v, w, f, t, vp, wp, x_ref;
  std::vector<Quat> q;
  std::vector<double> inv_m, inv_i;
  DriftArrays arrays() {
    auto d = [](std::vector<Vec3>& a) { return a.data()->data(); };
    return DriftArrays{d(x),         d(v),         d(w),    q.data()->coeffs().data(),
                       d(vp),        d(wp),        d(f),    d(t),
                       inv_m.data(), inv_i.data(), d(x_ref)};
  }
};

Particles random_particles(int n, double w_scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double s) { return Vec3(s * u(rng), s * u(rng), s * u(rng)); };
  Particles p;
  for (int i = 0; i < n; ++i) {
    p.x.push_back(vec(1.0));
    p.x_ref.push_back(p.x.back() + vec(1e-3));
    p.v.push_back(vec(2.0));
    p.w.push_back(i % 7 == 0 ? Vec3::Zero() : vec(w_scale));
    p.f.push_back(vec(10.0));
    p.t.push_back(i % 7 == 0 ? Vec3::Zero() : vec(0.1));
    p.q.push_back(Quat(Eigen::AngleAxisd(3.0 * u(rng), vec(1.0).normalized())));
    p.inv_m.push_back(1.0 + u(rng));
    p.inv_i.push_back(i % 7 == 0 ? 0.0 : 50.0 + 10.0 * u(rng));
    p.vp.push_back(Vec3::Zero());
    p.wp.push_back(Vec3::Zero());
  }
  return p;
}

// The one-particle form: q ← normalize(exp(ω dt/2) ⊗ q) with cos and sin.
void reference_step(Particles& p, int i, double dt) {
  const double h = 0.5 * dt;
  const Vec3 dv = (h * p.inv_m[i]) * p.f[i], dw = (h * p.inv_i[i]) * p.t[i];
  p.v[i] += dv;
  p.w[i] += dw;
  p.vp[i] = p.v[i] + dv;
  p.wp[i] = p.w[i] + dw;
  p.x[i] += dt * p.v[i];
  const double wn = p.w[i].norm();
  if (wn > 0.0) {
    const double half = 0.5 * wn * dt;
    const Vec3 a = (std::sin(half) / wn) * p.w[i];
    p.q[i] = (Quat(std::cos(half), a.x(), a.y(), a.z()) * p.q[i]).normalized();
  }
}

void expect_same_step(double w_scale, double dt) {
  std::mt19937 rng(7);
  const int n = 1000;
  Particles a = random_particles(n, w_scale, rng);
  Particles b = a;
  const Particles before = a;
  kick_drift(a.arrays(), 0, n, dt, 1.0);
  for (int i = 0; i < n; ++i) reference_step(b, i, dt);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {  // the same operations: the same bits
      EXPECT_EQ(a.v[i][k], b.v[i][k]);
      EXPECT_EQ(a.w[i][k], b.w[i][k]);
      EXPECT_EQ(a.vp[i][k], b.vp[i][k]);
      EXPECT_EQ(a.wp[i][k], b.wp[i][k]);
      EXPECT_EQ(a.x[i][k], b.x[i][k]);
    }
    EXPECT_LT((a.q[i].coeffs() - b.q[i].coeffs()).norm(), 1e-15) << "particle " << i;
    EXPECT_NEAR(a.q[i].norm(), 1.0, 4e-16);
    if (before.w[i].isZero() && before.t[i].isZero()) {
      EXPECT_EQ(a.q[i].coeffs(), before.q[i].coeffs());
    }
  }
}

TEST(Drift, SmallAnglesBySeriesEqualTheExponentialMap) {
  // |ω| dt/2 ≤ 0.0087: every particle below the series limit (half angle 0.01).
  expect_same_step(10.0, 1e-3);
}

TEST(Drift, LargeAnglesByCosineAndSine) {
  // |ω| dt/2 up to 0.87 rad: the range goes through cos and sin.
  expect_same_step(1000.0, 1e-3);
}

TEST(Drift, FlagsExactlyAParticleThatLeftItsSkin) {
  std::mt19937 rng(3);
  const int n = 64;
  Particles p = random_particles(n, 1.0, rng);
  for (auto& f : p.f) f.setZero();
  for (auto& v : p.v) v.setZero();
  p.x_ref = p.x;
  const double dt = 1e-3, limit2 = 1e-6;
  EXPECT_EQ(kick_drift(p.arrays(), 0, n, dt, limit2), 0);
  p.v[37] = Vec3(0.0, 0.999, 0.0);  // moves 0.999e-3 < 1e-3 from x_ref
  EXPECT_EQ(kick_drift(p.arrays(), 0, n, dt, limit2), 0);
  p.v[37] = Vec3(0.0, 0.002, 0.0);  // now 2.999e-3 from x_ref
  EXPECT_EQ(kick_drift(p.arrays(), 0, n, dt, limit2), 1);
  EXPECT_EQ(kick_drift(p.arrays(), 0, 37, dt, limit2), 0);  // the range without it
}

}  // namespace
}  // namespace brash::dem
