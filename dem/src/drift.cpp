// Opening half kick and drift across particles (see drift.h). Compiled for AVX-512, AVX2 and the
// baseline instruction set (chosen at load time); with contraction off every version gives the
// same bits.
#include "brash/dem/drift.h"

#include <cmath>

#include "simd_clones.h"

namespace brash::dem {
namespace {

constexpr double kSeriesLimit = 1e-4;  // (half angle)² below which the series is used

// (|ω| dt/2)² from |ω|²: one formula for the range's test and each particle's choice, so they agree.
inline double half_angle2(double w2, double dt) { return 0.25 * w2 * dt * dt; }

struct Q4 {
  double x, y, z, w;
};

// normalize(dq ⊗ b) with dq = (c, s·ω); `unit`: scale by 1 instead of 1/norm.
[[gnu::always_inline]] inline Q4 turned(double c, double s, double wx, double wy, double wz, const Q4& b,
                                        bool unit) {
  const double ax = s * wx, ay = s * wy, az = s * wz;
  const double rw = c * b.w - ax * b.x - ay * b.y - az * b.z;
  const double rx = c * b.x + ax * b.w + ay * b.z - az * b.y;
  const double ry = c * b.y + ay * b.w + az * b.x - ax * b.z;
  const double rz = c * b.z + az * b.w + ax * b.y - ay * b.x;
  const double inv_norm = unit ? 1.0 : 1.0 / std::sqrt(rx * rx + ry * ry + rz * rz + rw * rw);
  return Q4{rx * inv_norm, ry * inv_norm, rz * inv_norm, rw * inv_norm};
}

// One particle's kick, drift and turn; returns |x − x_ref|². kTrig: cos and sin above the series
// limit (one particle at a time); without it the series always (every particle of the range
// below the limit), so the loop vectorizes. An inline function: a lambda capturing locals, or the
// component loop written in the `omp simd` loop itself, kept GCC 12 from vectorizing it.
template <bool kTrig>
[[gnu::always_inline]] inline double drift_one(const DriftArrays& a, std::int64_t i, double dt) {
  const double h = 0.5 * dt;
  const double sm = h * a.inv_mass[i], si = h * a.inv_inertia[i];
  double w_new[3], d2 = 0.0, nw2 = 0.0;
  for (int k = 0; k < 3; ++k) {  // unrolled: constant trip count
    const std::int64_t j = 3 * i + k;
    const double dv = sm * a.f[j], dw = si * a.t[j];
    const double vk = a.v[j] + dv, wk = a.w[j] + dw;
    a.v[j] = vk;
    a.w[j] = wk;
    a.v_pred[j] = vk + dv;
    a.w_pred[j] = wk + dw;
    const double xk = a.x[j] + dt * vk;
    a.x[j] = xk;
    const double d = xk - a.x_ref[j];
    w_new[k] = wk;
    nw2 = nw2 + wk * wk;
    d2 = d2 + d * d;
  }
  // q ← normalize(exp(ω dt/2) ⊗ q). Half angle a = |ω|dt/2; below 0.01 the series of cos a and
  // sin(a)/a to a⁴ (next terms below 2e-15).
  const double h2 = half_angle2(nw2, dt);
  double c = 1.0 - h2 * (0.5 - h2 * (1.0 / 24.0));
  double s_over = 1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0));
  if (kTrig && !(h2 < kSeriesLimit)) {
    const double half = std::sqrt(h2);
    c = std::cos(half);
    s_over = std::sin(half) / half;
  }
  const Q4 b{a.q[4 * i], a.q[4 * i + 1], a.q[4 * i + 2], a.q[4 * i + 3]};
  // ω = 0 leaves q as it is (scaled by 1: the product is q itself).
  const Q4 r = turned(c, 0.5 * dt * s_over, w_new[0], w_new[1], w_new[2], b, nw2 == 0.0);
  a.q[4 * i] = r.x, a.q[4 * i + 1] = r.y, a.q[4 * i + 2] = r.z, a.q[4 * i + 3] = r.w;
  return d2;
}

}  // namespace

BRASH_SIMD_CLONES int kick_drift(const DriftArrays& a, std::int64_t begin, std::int64_t end, double dt,
                                 double limit2) {
  // The largest half angle of the range first (the angular kick only): a particle turning by more
  // than the series covers sends the range through the one-by-one form.
  double h2_max = 0.0;
  const double h = 0.5 * dt;
#pragma omp simd reduction(max : h2_max)
  for (std::int64_t i = begin; i < end; ++i) {
    const double si = h * a.inv_inertia[i];
    const double wx = a.w[3 * i] + si * a.t[3 * i], wy = a.w[3 * i + 1] + si * a.t[3 * i + 1],
                 wz = a.w[3 * i + 2] + si * a.t[3 * i + 2];
    const double h2 = half_angle2(wx * wx + wy * wy + wz * wz, dt);
    h2_max = h2 > h2_max ? h2 : h2_max;
  }
  double d2_max = 0.0;
  if (h2_max < kSeriesLimit) {
#pragma omp simd reduction(max : d2_max)
    for (std::int64_t i = begin; i < end; ++i) {
      const double d2 = drift_one<false>(a, i, dt);
      d2_max = d2 > d2_max ? d2 : d2_max;
    }
  } else {
    for (std::int64_t i = begin; i < end; ++i) {
      const double d2 = drift_one<true>(a, i, dt);
      d2_max = d2 > d2_max ? d2 : d2_max;
    }
  }
  return d2_max > limit2 ? 1 : 0;
}

}  // namespace brash::dem
