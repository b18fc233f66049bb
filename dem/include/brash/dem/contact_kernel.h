#pragma once
// One spring–damper–slider contact, as a pure function of small structs (docs/design/PHYSICS.md §1.1):
//
//         i                 j           n: unit normal from i to j, δ: overlap,
//       (   )  ·  c  ·    (   )         c: contact point, ℓ_i = R_i − δ/2 from i's centre,
//        x_i ——ℓ_i——>|<——ℓ_j—— x_j       ℓ_j = R_j − δ/2 (0 for a wall, whose point is c)
//
// Normal:     F_n = max(0, f_el(δ) + c_n δ̇),  c_n = 2γ·φ·√(S_n m*)   (φ = √(5/6) for Hertz)
// Tangential: ξ rotated into the tangent plane, ξ += u_t dt, F_t = −k_t ξ − c_t v_t, |F_t| ≤ μF_n
//             (u_t: the drift's tangential displacement rate, v_t less the half kick;
//             ContactKinematics)
//             (on slip ξ is rescaled so |k_t ξ| = μF_n)
// Rolling:    Ai, Chen, Rotter & Ooi (2011), Powder Technol. 206:269, model C (elastic–plastic
//             spring–dashpot): k_r = 2.25 k_n μ_r² R*², |M_k| ≤ μ_r R* F_n, damping
//             C_r = 2η_r√(I_r k_r), switched off while the spring torque is at its limit; a
//             lattice cell's face: |M_k| ≤ R F_n and k_r = k_n R²/3 (contact_params.h RollingLever).
// Crushing:   where the pair has a crushing pressure p_c (docs/failure-laws.md "Local
//             crushing"), the elastic force acts on the elastic overlap δ − δ_p and is capped at
//             p_c·A: A = the face of the cell the spheres stand for, (2·min R)² ("face"), or the
//             contact's area πa² = πR*δ ("contact": the loading branch of Thornton's elastic–
//             perfectly plastic sphere, Thornton 1997, J. Appl. Mech. 64:383–386); the local
//             crushing of FEM–DEM ice codes (Hopkins 1992; Paavilainen, Tuhkuri & Polojärvi 2009,
//             Comput. Geotech. 36:1314; review: Tuhkuri & Polojärvi 2018, Phil. Trans. R. Soc. A
//             376:20170335). At the cap the plastic overlap δ_p grows so that f_el(δ − δ_p) = p_c·A,
//             and p_c·A_mid·Δδ_p is dissipated (crushing; A_mid at δ − ½δ̇·dt, the middle of the
//             step's closure); unloading is elastic on δ − δ_p.
// Rate:       with a ductile pressure p_d (structure contacts only; docs/failure-laws.md
//             "Rate-dependent crushing"), the overlap also creeps, δ̇_p = v_t·(F/(p_d·A))^n (power-law
//             creep of the failed zone; n = 3, Glen 1955), so that steady closure at c < v_t carries
//             p_d·(c/v_t)^(1/n). A contact whose force reaches p_d·A fails brittly: its cap falls to
//             p_c·A until its force drops below that cap (its closure slower than the creep at p_c),
//             when it creeps again. The plastic steps are taken at the step's overlap; the work
//             booked is F·Δδ_p, and at a failure the elastic energy the drop releases.
#include <algorithm>
#include <cmath>
#include <limits>

#include "brash/dem/contact_params.h"
#include "brash/dem/types.h"

namespace brash::dem {

// History kept per contact across steps and neighbour rebuilds.
// The plastic overlap of a contact not yet formed: at its first step δ_p starts from 0 and a yield
// then is not counted as crushing work. (A pair released by a bond at an overlap starts instead
// from δ_p = δ, free of stress: DemSystem::released_overlap.)
constexpr double kFreshContact = -1.0;

struct ContactHistory {
  Vec3 xi = Vec3::Zero();          // accumulated tangential displacement of i relative to j, m
  Vec3 rolling = Vec3::Zero();     // rolling spring moment on i, N·m
  double plastic = kFreshContact;  // δ_p, m, with a crushing pressure (kFreshContact: new)
  bool brittle = false;            // with a ductile pressure: failed brittly, at the cap p_c·A
};

struct ContactGeometry {
  Vec3 normal;           // unit, from i to j
  double overlap = 0.0;  // δ > 0
  double lever_i = 0.0;  // |c − x_i|
  double lever_j = 0.0;  // |c − x_j| (0 for a wall)
};

struct ContactKinematics {
  Vec3 v_i, w_i, v_j, w_j;  // velocities and angular velocities (zero for a wall)
  // The half kick of the previous step's forces that v and ω include (the predicted velocities at
  // the force time less the half-step ones, drift.h): the tangential and rolling springs advance by
  // (v − kick)·dt, the displacement of the drift, as the bonds do; dampers take v. Zero: by v·dt.
  Vec3 kick_v_i = Vec3::Zero(), kick_w_i = Vec3::Zero(), kick_v_j = Vec3::Zero(), kick_w_j = Vec3::Zero();
};

struct ContactBody {
  double m_star = 0.0;           // effective mass
  double r_star = 0.0;           // effective radius
  double rolling_inertia = 0.0;  // I_r of Ai et al.; only read with rolling resistance
  double face_area = 0.0;        // (2·min R)², m²: the crushing area "face"; only read with crushing
  // The largest plastic overlap δ_p,max, m: past it a crushing contact stays elastic on δ − δ_p,max
  // (a cell crushed to its centre against the structure; docs/failure-laws.md "Crushed-through
  // cells"); only read with crushing.
  double plastic_max = std::numeric_limits<double>::infinity();
  // ℓ_r, m: the rolling moment's limit is ℓ_r·F_n and its spring k_n·ℓ_r²/3 (the cell's face);
  // 0: μ_r·R* of the pair (cell_rolling_lever() in contact_params.h gives a lattice cell's).
  double rolling_lever = 0.0;
};

struct ContactResult {
  Vec3 force_i = Vec3::Zero();  // on i; j receives −force_i
  Vec3 torque_i = Vec3::Zero();
  Vec3 torque_j = Vec3::Zero();
  double normal_force = 0.0;    // F_n ≥ 0
  double elastic_energy = 0.0;  // normal + tangential + rolling springs after the update, J
  double dissipated = 0.0;      // energy dissipated over this step (damping, slip, crushing), J
  double crushed = 0.0;         // of which by crushing, J
};

// Plain 3-vectors for contact_core: a loop over many contacts vectorizes across contacts with
// these, while Eigen's 3-vectors use partial SIMD packets of their own that block it. The order of
// operations is Eigen's (dot and squared norm summed x, y, z), so both give the same bits.
namespace kernel {
struct V3 {
  double x, y, z;
};
inline V3 v3(const Vec3& a) { return V3{a.x(), a.y(), a.z()}; }
inline Vec3 vec(const V3& a) { return Vec3(a.x, a.y, a.z); }
inline V3 operator+(const V3& a, const V3& b) { return V3{a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return V3{a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator-(const V3& a) { return V3{-a.x, -a.y, -a.z}; }
inline V3 operator*(double s, const V3& a) { return V3{s * a.x, s * a.y, s * a.z}; }
inline double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(const V3& a, const V3& b) {
  return V3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
}  // namespace kernel

// One contact's inputs and results for contact_core.
struct CoreContact {
  kernel::V3 normal;                                                 // unit, from i to j
  double overlap, lever_i, lever_j;                                  // as ContactGeometry
  double m_star, r_star;                                             // as ContactBody
  kernel::V3 v_i, w_i, v_j, w_j;                                     // as ContactKinematics
  double e_star, g_star, gamma, friction, tangential_damping_scale;  // as PairParams
  double crush_pressure;  // p_c, Pa (read only by the crushing kernel)
  double crush_area;      // A, m², of the cap p_c·A; 0: the contact's area πR*δ
  double plastic_max;     // δ_p,max, m (ContactBody; ∞ = no limit)
  // The rate law (the header's "Rate"; read only with a finite δ_p,max): p_d, Pa (∞: none), the
  // creep speed v_t at p_d, m/s, and the creep exponent n.
  double ductile_pressure = std::numeric_limits<double>::infinity();
  double creep_speed = 0.0;
  double creep_exponent = 3.0;
  // The half kick of i relative to j at the contact point (contact_point_kick).
  kernel::V3 kick{0.0, 0.0, 0.0};
};
struct CoreResult {
  kernel::V3 force_i, torque_i, torque_j;
  double normal_force, normal_stiffness, elastic_energy, dissipated;
  double crushed;  // crushing work of the step (in dissipated), J
};

// The normal elastic state with local crushing (the header's "Crushing"): `plastic` is δ_p, updated
// (kFreshContact counts as 0 and its yield as no work); `work` the crushing work of the step, at
// the cap of the middle of the step's closure `closure` = δ̇·dt. Branch-free like contact_core.
// With p_c = ∞ the cap is ∞ and the elastic state is law.normal(δ).
template <class Law, bool kLimit = false>
[[gnu::always_inline]] inline NormalElastic crushing_normal(const Law& law, const CoreContact& c,
                                                            double closure, double& plastic, double& work) {
  const bool fresh = plastic < 0.0;
  const double dp = fresh ? 0.0 : plastic;
  const double de_raw = c.overlap - dp;
  const double de = de_raw > 0.0 ? de_raw : 0.0;
  const NormalElastic el = law.normal(c.e_star, c.g_star, c.r_star, de);
  const bool face = c.crush_area > 0.0;
  const double cap = c.crush_pressure * (face ? c.crush_area : M_PI * c.r_star * c.overlap);
  const bool yield = el.force > cap;
  const double de_cap = law.elastic_overlap(c.e_star, c.r_star, yield ? cap : 0.0);
  const NormalElastic at_cap = law.normal(c.e_star, c.g_star, c.r_star, de_cap);
  const double dp_yield = yield ? c.overlap - de_cap : dp;
  // kLimit (a finite δ_p,max): at δ_p,max the overlap stops being plastic, and the contact is
  // elastic on δ − δ_p,max, above the cap. Without it (pairs, the batched kernel) nothing is formed.
  const bool limited = kLimit && dp_yield > c.plastic_max;
  const double dp_new = limited ? c.plastic_max : dp_yield;
  NormalElastic beyond = el;
  if constexpr (kLimit)
    beyond = law.normal(c.e_star, c.g_star, c.r_star, limited ? c.overlap - c.plastic_max : 0.0);
  const double area_mid = face ? c.crush_area : M_PI * c.r_star * (c.overlap - 0.5 * closure);
  const double w = (c.crush_pressure * area_mid) * (dp_new - dp);
  work = (yield & !fresh) ? w : 0.0;
  plastic = dp_new;
  return limited ? beyond : (yield ? at_cap : el);
}

// The normal elastic state with the rate law (the header's "Rate"): `plastic` is δ_p and `brittle`
// the contact's failure state, both updated; `work` the crushing work of the step (none at a
// contact's first step, as in crushing_normal): F·Δδ_p at the step's force, as crushing_normal books
// the cap, and at a brittle failure the elastic energy the drop releases. Past δ_p,max the contact is
// elastic on δ − δ_p,max.
template <class Law>
inline NormalElastic rate_crushing_normal(const Law& law, const CoreContact& c, double& plastic,
                                          bool& brittle, double dt, double& work) {
  const bool fresh = plastic < 0.0;
  const double dp_old = fresh ? 0.0 : plastic;
  double dp = dp_old;
  const double area = c.crush_area > 0.0 ? c.crush_area : M_PI * c.r_star * c.overlap;
  const double f_ductile = c.ductile_pressure * area, f_brittle = c.crush_pressure * area;
  auto elastic = [&](double p) {
    return law.normal(c.e_star, c.g_star, c.r_star, std::max(c.overlap - p, 0.0));
  };
  NormalElastic el = elastic(dp);
  const double loaded = el.energy;
  if (el.force > 0.0 && dp < c.plastic_max) {  // creep of the failed zone
    const double creep = dt * c.creep_speed * std::pow(el.force / f_ductile, c.creep_exponent);
    dp = std::min(dp + creep, c.overlap);
    el = elastic(dp);
  }
  const bool fails = !brittle && el.force > f_ductile;
  if (fails)
    brittle = true;  // brittle failure: the cap falls to p_c·A
  else if (brittle && !(el.force > f_brittle))
    brittle = false;  // below its cap: the failed zone creeps again
  if (brittle && el.force > f_brittle) {
    dp = c.overlap - law.elastic_overlap(c.e_star, c.r_star, f_brittle);
    el = elastic(dp);
  }
  if (dp > c.plastic_max) {  // crushed through (crushing_normal's kLimit)
    dp = std::max(c.plastic_max, dp_old);
    el = elastic(dp);
  }
  work = fresh ? 0.0 : fails ? loaded - el.energy : el.force * (dp - dp_old);
  plastic = dp;
  return el;
}

// Normal and tangential spring–damper–slider, without rolling resistance. Written without branches
// (every quotient and root is formed, then selected), so that a loop over many contacts vectorizes
// (contact_batch.h); the selected values are exactly those of the branching form.
// kCrush: with local crushing (crushing_normal; `plastic` is δ_p), else `plastic` is not read.
// kLimit: a finite δ_p,max, and the rate law where c has a ductile pressure (`brittle` its state).
template <class Law, bool kCrush = false, bool kLimit = false>
[[gnu::always_inline]] inline CoreResult contact_core(const Law& law, const CoreContact& c, double dt,
                                                      kernel::V3& xi, double& plastic,
                                                      bool* brittle = nullptr) {
  using namespace kernel;
  const V3& n = c.normal;

  // Velocity of i relative to j at the contact point.
  const V3 r_i = c.lever_i * n;
  const V3 r_j = -c.lever_j * n;
  const V3 vc = (c.v_i + cross(c.w_i, r_i)) - (c.v_j + cross(c.w_j, r_j));
  const double vn = dot(vc, n);  // overlap rate δ̇
  const V3 vt = vc - vn * n;
  // The tangential displacement rate of the drift (ContactKinematics): the spring's increment.
  const V3 vc_drift = vc - c.kick;
  const V3 vt_drift = vc_drift - dot(vc_drift, n) * n;

  double crushed = 0.0;
  NormalElastic el;
  if constexpr (kLimit) {
    el = brittle && c.ductile_pressure < std::numeric_limits<double>::infinity()
             ? rate_crushing_normal(law, c, plastic, *brittle, dt, crushed)
             : crushing_normal<Law, kLimit>(law, c, vn * dt, plastic, crushed);
  } else {
    el = kCrush ? crushing_normal<Law, kLimit>(law, c, vn * dt, plastic, crushed)
                : law.normal(c.e_star, c.g_star, c.r_star, c.overlap);
  }

  // Normal force, clipped at zero.
  const double damp = 2.0 * c.gamma * Law::damping_factor;
  const double c_n = damp * std::sqrt(el.normal_stiffness * c.m_star);
  const double fn_raw = el.force + c_n * vn;
  const double fn = fn_raw > 0.0 ? fn_raw : 0.0;

  // Tangential spring–dashpot–slider.
  const double kt = el.tangential_stiffness;
  const double c_t = c_n * c.tangential_damping_scale;  // = damp·√(k_t m*): k_t/S_n is constant
  // A crushed contact opened elastically (δ ≤ δ_p) carries nothing: its tangential spring is
  // released, or ξ would grow without bound while k_t = 0 and be charged as slip at the reload.
  const bool open = kCrush && !(c.overlap > plastic);
  if constexpr (kCrush) xi = open ? V3{0.0, 0.0, 0.0} : xi;
  // ξ rotated into the current tangent plane, keeping its length.
  const double xi2_0 = dot(xi, xi);
  V3 x = xi - dot(n, xi) * n;
  const double xi2_1 = dot(x, x);
  const bool rotate = (xi2_0 > 0.0) & (xi2_1 > 0.0);  // &, not &&: no branch
  const double keep_length = std::sqrt(xi2_0 / (rotate ? xi2_1 : 1.0));
  x = (rotate ? keep_length : 1.0) * x;
  const double e_t_before = 0.5 * kt * dot(x, x);
  x = x + dt * vt_drift;
  V3 ft = (-kt) * x - c_t * vt;
  const double ft_max = c.friction * fn;
  const double ft2 = dot(ft, ft);
  const bool slip = ft2 > ft_max * ft_max;  // Coulomb slider: |F_t| = μF_n and |k_t ξ| = μF_n
  const double ft_scale = ft_max / std::sqrt(slip ? ft2 : 1.0);
  ft = (slip ? ft_scale : 1.0) * ft;
  const double xi_len = std::sqrt(dot(x, x));
  const bool rescale = slip & (xi_len > 0.0);
  const double xi_scale = ft_max / (kt * (rescale ? xi_len : 1.0));
  x = (rescale ? xi_scale : 1.0) * x;
  const double e_t_after = 0.5 * kt * dot(x, x);
  xi = open ? V3{0.0, 0.0, 0.0} : x;

  CoreResult out;
  out.force_i = (-fn) * n + ft;
  out.torque_i = cross(r_i, ft);
  out.torque_j = cross(r_j, -ft);
  out.normal_force = fn;
  out.normal_stiffness = el.normal_stiffness;
  out.elastic_energy = el.energy + e_t_after;
  out.dissipated = ((fn - el.force) * vn - dot(ft, vt)) * dt - (e_t_after - e_t_before);
  if constexpr (kCrush) out.dissipated += crushed;
  out.crushed = crushed;
  return out;
}
template <class Law>
[[gnu::always_inline]] inline CoreResult contact_core(const Law& law, const CoreContact& c, double dt,
                                                      kernel::V3& xi) {
  double no_plastic = 0.0;
  return contact_core<Law, false>(law, c, dt, xi, no_plastic);
}

// Rolling resistance, added to `out` after contact_core (model C of Ai et al. 2011).
// `kick_w_i`, `kick_w_j`: as ContactKinematics (the spring advances by the drift's rotation).
inline void add_rolling_resistance(const PairParams& p, const Vec3& n, const Vec3& w_i, const Vec3& w_j,
                                   const ContactBody& b, double normal_stiffness, double dt, Vec3& rolling,
                                   ContactResult& out, const Vec3& kick_w_i = Vec3::Zero(),
                                   const Vec3& kick_w_j = Vec3::Zero()) {
  const double fn = out.normal_force;
  const RollingLever lever = rolling_lever(p, b.r_star, b.rolling_lever);
  const double kr = lever.stiffness(normal_stiffness);
  const Vec3 w_rel = w_i - w_j;
  const Vec3 w_r = w_rel - n * n.dot(w_rel);
  const Vec3 w_drift = w_rel - (kick_w_i - kick_w_j);
  const Vec3 w_r_drift = w_drift - n * n.dot(w_drift);
  const double m_len0 = rolling.norm();
  rolling -= n * n.dot(rolling);
  const double m_len1 = rolling.norm();
  if (m_len1 > 0.0) rolling *= m_len0 / m_len1;
  const double e_r_before = kr > 0.0 ? 0.5 * rolling.squaredNorm() / kr : 0.0;
  rolling -= kr * dt * w_r_drift;
  const double m_max = lever.limit(fn);
  const double m_len = rolling.norm();
  Vec3 m_total;
  if (m_len >= m_max) {
    if (m_len > 0.0) rolling *= m_max / m_len;
    m_total = rolling;  // fully mobilised: damping off (model C with f = 0)
  } else {
    const double c_r = 2.0 * p.rolling_damping * std::sqrt(b.rolling_inertia * kr);
    m_total = rolling - c_r * w_r;
  }
  const double e_r_after = kr > 0.0 ? 0.5 * rolling.squaredNorm() / kr : 0.0;
  out.torque_i += m_total;
  out.torque_j -= m_total;
  out.elastic_energy += e_r_after;
  out.dissipated += -m_total.dot(w_r) * dt - (e_r_after - e_r_before);
}

// The half kick of i relative to j at the contact point (ContactKinematics), with the levers ℓ_i, ℓ_j
// along the unit normal n from i to j.
inline Vec3 contact_point_kick(const Vec3& n, double lever_i, double lever_j, const Vec3& kick_v_i,
                               const Vec3& kick_w_i, const Vec3& kick_v_j, const Vec3& kick_w_j) {
  return (kick_v_i + kick_w_i.cross(lever_i * n)) - (kick_v_j + kick_w_j.cross(-lever_j * n));
}

// One contact: contact_core, then rolling resistance where the pair has it.
template <class Law>
[[gnu::always_inline]] inline void contact_force(const Law& law, const PairParams& p,
                                                 const ContactGeometry& g, const ContactKinematics& k,
                                                 const ContactBody& b, double dt, ContactHistory& h,
                                                 ContactResult& out) {
  using kernel::v3;
  CoreContact c{v3(g.normal),
                g.overlap,
                g.lever_i,
                g.lever_j,
                b.m_star,
                b.r_star,
                v3(k.v_i),
                v3(k.w_i),
                v3(k.v_j),
                v3(k.w_j),
                p.e_star,
                p.g_star,
                p.gamma,
                p.friction,
                p.tangential_damping_scale,
                p.crush_pressure,
                p.crush_face ? b.face_area : 0.0,
                b.plastic_max,
                p.ductile_pressure,
                p.creep_speed,
                p.creep_exponent};
  c.kick =
      v3(contact_point_kick(g.normal, g.lever_i, g.lever_j, k.kick_v_i, k.kick_w_i, k.kick_v_j, k.kick_w_j));
  kernel::V3 xi = v3(h.xi);
  const CoreResult r = !p.crushing() ? contact_core(law, c, dt, xi)
                       : std::isfinite(b.plastic_max)
                           ? contact_core<Law, true, true>(law, c, dt, xi, h.plastic, &h.brittle)
                           : contact_core<Law, true>(law, c, dt, xi, h.plastic);
  h.xi = kernel::vec(xi);
  out.force_i = kernel::vec(r.force_i);
  out.torque_i = kernel::vec(r.torque_i);
  out.torque_j = kernel::vec(r.torque_j);
  out.normal_force = r.normal_force;
  out.elastic_energy = r.elastic_energy;
  out.dissipated = r.dissipated;
  out.crushed = r.crushed;
  if (has_rolling(p, b.rolling_lever))
    add_rolling_resistance(p, g.normal, k.w_i, k.w_j, b, r.normal_stiffness, dt, h.rolling, out, k.kick_w_i,
                           k.kick_w_j);
}

}  // namespace brash::dem
