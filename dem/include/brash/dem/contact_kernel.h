#pragma once
// One spring–damper–slider contact, as a pure function of small structs (PHYSICS.md §1.1):
//
//         i                 j           n: unit normal from i to j, δ: overlap,
//       (   )  ·  c  ·    (   )         c: contact point, ℓ_i = R_i − δ/2 from i's centre,
//        x_i ——ℓ_i——>|<——ℓ_j—— x_j       ℓ_j = R_j − δ/2 (0 for a wall, whose point is c)
//
// Normal:     F_n = max(0, f_el(δ) + c_n δ̇),  c_n = 2γ·φ·√(S_n m*)   (φ = √(5/6) for Hertz)
// Tangential: ξ rotated into the tangent plane, ξ += v_t dt, F_t = −k_t ξ − c_t v_t, |F_t| ≤ μF_n
//             (on slip ξ is rescaled so |k_t ξ| = μF_n)
// Rolling:    Ai, Chen, Rotter & Ooi (2011), Powder Technol. 206:269, model C (elastic–plastic
//             spring–dashpot): k_r = 2.25 k_n μ_r² R*², |M_k| ≤ μ_r R* F_n, damping
//             C_r = 2η_r√(I_r k_r), switched off while the spring torque is at its limit.
#include <algorithm>
#include <cmath>

#include "brash/dem/contact_params.h"
#include "brash/dem/types.h"

namespace brash::dem {

// History kept per contact across steps and neighbour rebuilds.
struct ContactHistory {
  Vec3 xi = Vec3::Zero();       // accumulated tangential displacement of i relative to j, m
  Vec3 rolling = Vec3::Zero();  // rolling spring moment on i, N·m
};

struct ContactGeometry {
  Vec3 normal;            // unit, from i to j
  double overlap = 0.0;   // δ > 0
  double lever_i = 0.0;   // |c − x_i|
  double lever_j = 0.0;   // |c − x_j| (0 for a wall)
};

struct ContactKinematics {
  Vec3 v_i, w_i, v_j, w_j;  // velocities and angular velocities (zero for a wall)
};

struct ContactBody {
  double m_star = 0.0;          // effective mass
  double r_star = 0.0;          // effective radius
  double rolling_inertia = 0.0; // I_r of Ai et al.; only read with rolling resistance
};

struct ContactResult {
  Vec3 force_i = Vec3::Zero();   // on i; j receives −force_i
  Vec3 torque_i = Vec3::Zero();
  Vec3 torque_j = Vec3::Zero();
  double normal_force = 0.0;     // F_n ≥ 0
  double elastic_energy = 0.0;   // normal + tangential + rolling springs after the update, J
  double dissipated = 0.0;       // energy dissipated over this step (damping, slip), J
};

template <class Law>
[[gnu::always_inline]] inline void contact_force(const Law& law, const PairParams& p, const ContactGeometry& g,
                          const ContactKinematics& k, const ContactBody& b, double dt,
                          ContactHistory& h, ContactResult& out) {
  const Vec3& n = g.normal;
  const NormalElastic el = law.normal(p.e_star, p.g_star, b.r_star, g.overlap);

  // Velocity of i relative to j at the contact point.
  const Vec3 r_i = g.lever_i * n;
  const Vec3 r_j = -g.lever_j * n;
  const Vec3 vc = (k.v_i + k.w_i.cross(r_i)) - (k.v_j + k.w_j.cross(r_j));
  const double vn = vc.dot(n);  // overlap rate δ̇
  const Vec3 vt = vc - vn * n;

  // Normal force, clipped at zero.
  const double damp = 2.0 * p.gamma * Law::damping_factor;
  const double c_n = damp * std::sqrt(el.normal_stiffness * b.m_star);
  const double fn = std::max(0.0, el.force + c_n * vn);

  // Tangential spring–dashpot–slider.
  const double kt = el.tangential_stiffness;
  const double c_t = c_n * p.tangential_damping_scale;  // = damp·√(k_t m*): k_t/S_n is constant
  const double xi2_0 = h.xi.squaredNorm();
  if (xi2_0 > 0.0) {  // rotate ξ into the current tangent plane, keeping its length
    h.xi -= n * n.dot(h.xi);
    const double xi2_1 = h.xi.squaredNorm();
    if (xi2_1 > 0.0) h.xi *= std::sqrt(xi2_0 / xi2_1);
  }
  const double e_t_before = 0.5 * kt * h.xi.squaredNorm();
  h.xi += vt * dt;
  Vec3 ft = -kt * h.xi - c_t * vt;
  const double ft_max = p.friction * fn;
  const double ft2 = ft.squaredNorm();
  if (ft2 > ft_max * ft_max) {  // Coulomb slider
    ft *= ft_max / std::sqrt(ft2);
    const double xi_len = h.xi.norm();
    if (xi_len > 0.0) h.xi *= ft_max / (kt * xi_len);
  }
  const double e_t_after = 0.5 * kt * h.xi.squaredNorm();

  out.force_i = -fn * n + ft;
  out.torque_i = r_i.cross(ft);
  out.torque_j = r_j.cross(-ft);
  out.normal_force = fn;
  out.elastic_energy = el.energy + e_t_after;
  out.dissipated = ((fn - el.force) * vn - ft.dot(vt)) * dt - (e_t_after - e_t_before);

  if (p.rolling_friction > 0.0) {
    const double kr = 2.25 * el.normal_stiffness * p.rolling_friction * p.rolling_friction *
                      b.r_star * b.r_star;
    const Vec3 w_rel = k.w_i - k.w_j;
    const Vec3 w_r = w_rel - n * n.dot(w_rel);
    const double m_len0 = h.rolling.norm();
    h.rolling -= n * n.dot(h.rolling);
    const double m_len1 = h.rolling.norm();
    if (m_len1 > 0.0) h.rolling *= m_len0 / m_len1;
    const double e_r_before = kr > 0.0 ? 0.5 * h.rolling.squaredNorm() / kr : 0.0;
    h.rolling -= kr * dt * w_r;
    const double m_max = p.rolling_friction * b.r_star * fn;
    const double m_len = h.rolling.norm();
    Vec3 m_total;
    if (m_len >= m_max) {
      if (m_len > 0.0) h.rolling *= m_max / m_len;
      m_total = h.rolling;  // fully mobilised: damping off (model C with f = 0)
    } else {
      const double c_r = 2.0 * p.rolling_damping * std::sqrt(b.rolling_inertia * kr);
      m_total = h.rolling - c_r * w_r;
    }
    const double e_r_after = kr > 0.0 ? 0.5 * h.rolling.squaredNorm() / kr : 0.0;
    out.torque_i += m_total;
    out.torque_j -= m_total;
    out.elastic_energy += e_r_after;
    out.dissipated += -m_total.dot(w_r) * dt - (e_r_after - e_r_before);
  }
}

// Hertz overlap and stiffness at the peak of an impact at relative speed v (for the time step).
inline double hertz_impact_overlap(double e_star, double r_star, double m_star, double v) {
  return std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
}

}  // namespace brash::dem
