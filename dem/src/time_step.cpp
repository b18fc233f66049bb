// Time-step estimate of the spring network (docs/design/PHYSICS.md §1.4): ω_max² = λ_max(M⁻¹K) by matrix-free
// power iteration on M^{-1/2} K M^{-1/2} over translational and rotational DOFs, with a 10 % margin,
// never below the largest single-spring bound k·(1/m_i + 1/m_j + ℓ_i²/I_i + ℓ_j²/I_j). A contact's
// springs are its stiffest: at impact, or at its crushing cap where that is stiffer, with its rolling
// spring; a bonded pair takes, mode by mode, the stiffer of its bond and the contact it becomes
// when the bond breaks, so that the step holds once the sheet has failed. A contact
// touching a rigid floe takes, on that side, the body's inverse mass at the contact point along the
// contact normal, 1/m_eff = 1/M + (r×n)·I⁻¹·(r×n) (r from the body's centre), for its stiffness at
// impact, its duration and its bound k_n·(w_i + w_j); its tangential bound and the walls, the
// structure and the like-contact bound take the largest such value over the sphere,
// w_max = 1/M + (|x_i − X| + R_i)²/I₁ (docs/ice-bodies.md, "Rigid floes: the time step").
#include <algorithm>
#include <cmath>

#include "brash/dem/cell_shape.h"
#include "brash/dem/dem_system.h"

namespace brash::dem {
namespace {

struct Spring {
  int i = -1, j = -1;  // j = −1: the other side is immovable (a wall)
  Vec3 n;              // from i to j
  double lever_i = 0.0, lever_j = 0.0;
  double k_n = 0.0, k_t = 0.0;
  double k_r = 0.0;  // rotational spring on θ_j − θ_i (bonds: the larger of bending and twist)
};

struct SpringLaw {
  double k_n = 0.0, k_t = 0.0, k_r = 0.0, contact_time = 0.0, zeta = 0.0;
};

// The contact's stiffest springs (spring_envelope: at impact, or at its crushing cap over the crushing
// face `face`), and the rolling spring at that normal stiffness with lever `cell_lever` (a lattice
// cell's, or 0: the pair's μ_r·R*).
template <class Law>
SpringLaw spring_law_at_impact(const Law& law, const PairParams& pp, double m_star, double r_star, double v,
                               double face = 0.0, double cell_lever = 0.0) {
  SpringLaw s;
  const NormalElastic el = spring_envelope(law, pp, m_star, r_star, v, face);
  s.k_n = el.normal_stiffness;
  s.k_t = el.tangential_stiffness;
  s.contact_time = law.contact_time(pp.e_star, r_star, m_star, v, s.k_n);
  s.zeta = pp.gamma * Law::damping_factor;
  if (has_rolling(pp, cell_lever)) s.k_r = rolling_lever(pp, r_star, cell_lever).stiffness(s.k_n);
  return s;
}

// The inverse mass body b shows at `point` along unit `n`.
double effective_inverse_mass(const RigidBody& b, const Vec3& point, const Vec3& n) {
  const Vec3 rn = b.q.conjugate() * (point - b.x).cross(n);  // in the principal frame
  return 1.0 / b.mass + rn.x() * rn.x() / b.inertia.x() + rn.y() * rn.y() / b.inertia.y() +
         rn.z() * rn.z() / b.inertia.z();
}

}  // namespace

TimeStepEstimate DemSystem::estimate_time_step(double impact_speed, int iterations) {
  const ParticleStore& P = particles_;
  const std::size_t n = P.size();
  // Rigid floes: each member's body and its largest inverse mass w_max; others their own 1/m.
  std::vector<int> body_of(bodies_.empty() ? 0 : n, -1);
  std::vector<double> w_max = P.inv_mass;
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const RigidBody& b = bodies_[k];
    for (ParticleId id : b.members) {
      const int i = index_of(id);
      body_of[std::size_t(i)] = int(k);
      const double arm = (P.x[std::size_t(i)] - b.x).norm() + P.radius[std::size_t(i)];
      w_max[std::size_t(i)] = 1.0 / b.mass + arm * arm / b.inertia.x();
    }
  }
  auto member = [&](int i) { return !body_of.empty() && body_of[std::size_t(i)] >= 0; };
  TimeStepEstimate est;
  est.impact_speed = impact_speed;
  est.contact_time = 1.0e300;
  est.rayleigh = 1.0e300;
  double lambda_pair = 0.0;
  std::vector<Spring> springs;
  springs.reserve(list_.n_pairs() + n);
  // A bonded pair's contact spring (its index in springs), which the bond's joins (below): the pair
  // carries its bond, or once the bond breaks, a contact loaded up to its crushing cap.
  std::vector<int> contact_of_pair(list_.n_pairs(), -1);
  auto face_of = [&](const PairParams& pp, int i, int j) {  // the crushing face, where the pair crushes on it
    return pp.crushing() && pp.crush_face ? crushing_face(P, std::size_t(i), j) : 0.0;
  };

  auto bound = [&](const Spring& s) {
    const double ii = P.inv_mass[s.i], ti = P.inv_inertia[s.i];
    const double ij = s.j >= 0 ? P.inv_mass[s.j] : 0.0, tj = s.j >= 0 ? P.inv_inertia[s.j] : 0.0;
    return std::max(s.k_n * (ii + ij),
                    s.k_t * (ii + ij + s.lever_i * s.lever_i * ti + s.lever_j * s.lever_j * tj)) +
           s.k_r * (ti + tj);
  };

  std::visit(
      [&](const auto& law) {
        // Pairs of the neighbour list.
        for (std::size_t p = 0; p < list_.n_pairs(); ++p) {
          const int i = list_.first[p], j = list_.second[p];
          const Vec3 x_j = list_.shift.empty() ? P.x[j] : Vec3(P.x[j] + list_.shift[p]);  // periodic image
          const double inv_sum = P.inv_mass[i] + P.inv_mass[j];
          if (inv_sum == 0.0) continue;
          const bool bonded = !net_.pair_bonded.empty() && net_.pair_bonded[p];
          const double r_star = P.radius[i] * P.radius[j] / (P.radius[i] + P.radius[j]);
          const PairParams& pp = pairs_(P.material[i], P.material[j]);
          if (member(i) || member(j)) {
            if (bonded) continue;  // a contact between bodies: their effective masses
            const Vec3 nij = (x_j - P.x[i]).normalized();
            const double wi = member(i)
                                  ? effective_inverse_mass(bodies_[std::size_t(body_of[std::size_t(i)])],
                                                           P.x[i] + P.radius[i] * nij, nij)
                                  : P.inv_mass[i];
            const double wj = member(j)
                                  ? effective_inverse_mass(bodies_[std::size_t(body_of[std::size_t(j)])],
                                                           P.x[j] - P.radius[j] * nij, nij)
                                  : P.inv_mass[j];
            const SpringLaw sl =
                spring_law_at_impact(law, pp, 1.0 / (wi + wj), r_star, impact_speed, face_of(pp, i, j));
            const double ti = member(i) ? w_max[std::size_t(i)]
                                        : P.inv_mass[i] + P.radius[i] * P.radius[i] * P.inv_inertia[i];
            const double tj = member(j) ? w_max[std::size_t(j)]
                                        : P.inv_mass[j] + P.radius[j] * P.radius[j] * P.inv_inertia[j];
            // 1.21: the power iteration's 10 % margin on ω, as these contacts are not iterated.
            lambda_pair = std::max(lambda_pair, 1.21 * std::max(sl.k_n * (wi + wj), sl.k_t * (ti + tj)));
            est.contact_time = std::min(est.contact_time, sl.contact_time);
            est.zeta = std::max(est.zeta, sl.zeta);
            ++est.n_body_springs;
            continue;
          }
          const SpringLaw sl = spring_law_at_impact(law, pp, 1.0 / inv_sum, r_star, impact_speed,
                                                    face_of(pp, i, j), cell_rolling_lever(pp, P, i, j));
          const Spring s{i, j, (x_j - P.x[i]).normalized(), P.radius[i], P.radius[j], sl.k_n, sl.k_t, sl.k_r};
          if (bonded) contact_of_pair[p] = int(springs.size());
          springs.push_back(s);
          lambda_pair = std::max(lambda_pair, bound(s));
          est.contact_time = std::min(est.contact_time, sl.contact_time);
          est.zeta = std::max(est.zeta, sl.zeta);
        }
        // Intact bonds in all their modes (docs/design/PHYSICS.md §1.4).
        for (std::size_t k = 0; k < net_.bonds.size(); ++k) {
          const Bond& b = net_.bonds[k];
          if (b.broken) continue;
          const int i = net_.ia[k], j = net_.ib[k];
          if (P.inv_mass[i] + P.inv_mass[j] == 0.0) continue;
          const Vec3 d = bond_x_b(k) - P.x[i];
          const double half = 0.5 * d.norm();
          const Spring s{i, j, d.normalized(), half, half, b.k_n, b.k_s, std::max(b.k_b, b.k_t)};
          const int c =
              net_.slot.empty() || net_.slot[k] < 0 ? -1 : contact_of_pair[std::size_t(net_.slot[k])];
          if (c >= 0) {  // the envelope of the bond and its pair's contact: the stiffer in every mode
            Spring& e = springs[std::size_t(c)];
            e.k_n = std::max(e.k_n, s.k_n);
            e.k_t = std::max(e.k_t, s.k_t);
            e.k_r = std::max(e.k_r, s.k_r);
            lambda_pair = std::max(lambda_pair, bound(e));
          } else {
            springs.push_back(s);
            lambda_pair = std::max(lambda_pair, bound(s));
          }
          est.zeta = std::max(est.zeta, net_.params[b.params].damping_ratio);
        }
        for (std::size_t i = 0; i < n; ++i) {
          if (P.inv_mass[i] == 0.0) continue;
          const double r = P.radius[i];
          {
            const Material& mat = materials_[P.material[i]];
            const double nu = mat.poisson_ratio;
            est.rayleigh = std::min(est.rayleigh, M_PI * r * std::sqrt(mat.density / mat.shear_modulus()) /
                                                      (0.1631 * nu + 0.8766));
          }
          if (member(int(i))) {  // walls and a like body, at the body's largest inverse mass
            const double w = w_max[i];
            for (const Wall& wall : walls_) {
              if (wall.distance(P.x[i]) >= r + skin_) continue;
              const PairParams& pw = pairs_(P.material[i], wall.material);
              const SpringLaw sl =
                  spring_law_at_impact(law, pw, 1.0 / w, r, impact_speed, face_of(pw, int(i), -1));
              lambda_pair = std::max(lambda_pair, std::max(sl.k_n, sl.k_t) * w);
              est.contact_time = std::min(est.contact_time, sl.contact_time);
              est.zeta = std::max(est.zeta, sl.zeta);
            }
            const PairParams& pl = pairs_(P.material[i], P.material[i]);
            const SpringLaw sl =
                spring_law_at_impact(law, pl, 0.5 / w, 0.5 * r, impact_speed, face_of(pl, int(i), int(i)));
            lambda_pair = std::max(lambda_pair, std::max(sl.k_n, sl.k_t) * 2.0 * w);
            est.contact_time = std::min(est.contact_time, sl.contact_time);
            est.zeta = std::max(est.zeta, sl.zeta);
            continue;
          }
          const double m = 1.0 / P.inv_mass[i];
          // Walls within the skin.
          for (const Wall& w : walls_) {
            if (w.distance(P.x[i]) >= r + skin_) continue;
            const PairParams& pw = pairs_(P.material[i], w.material);
            const SpringLaw sl = spring_law_at_impact(law, pw, m, r, impact_speed, face_of(pw, int(i), -1),
                                                      cell_rolling_lever(pw, P, i));
            const Spring s{int(i), -1, -w.normal, r, 0.0, sl.k_n, sl.k_t, sl.k_r};
            springs.push_back(s);
            lambda_pair = std::max(lambda_pair, bound(s));
            est.contact_time = std::min(est.contact_time, sl.contact_time);
            est.zeta = std::max(est.zeta, sl.zeta);
          }
          // A contact with its like (any particle may meet one), as a bound only.
          const PairParams& pl = pairs_(P.material[i], P.material[i]);
          const SpringLaw sl =
              spring_law_at_impact(law, pl, 0.5 * m, 0.5 * r, impact_speed, face_of(pl, int(i), int(i)),
                                   cell_rolling_lever(pl, P, i, i));
          const double ti = P.inv_inertia[i];
          lambda_pair = std::max(lambda_pair, std::max(sl.k_n * 2.0 * P.inv_mass[i],
                                                       sl.k_t * (2.0 * P.inv_mass[i] + 2.0 * r * r * ti)) +
                                                  sl.k_r * 2.0 * ti);
          est.contact_time = std::min(est.contact_time, sl.contact_time);
          est.zeta = std::max(est.zeta, sl.zeta);
        }
      },
      law_);
  if (external_) lambda_pair = std::max(lambda_pair, external_->omega2_bound(P, w_max, impact_speed));
  est.n_springs = long(springs.size());

  // Power iteration on A = M^{-1/2} K M^{-1/2}.
  if (power_u_.size() != n) {
    power_u_.assign(n, Vec3::Zero());
    power_theta_.assign(n, Vec3::Zero());
    std::uint64_t s = 0x9E3779B97F4A7C15ull;
    auto next = [&s]() {
      s ^= s << 13;
      s ^= s >> 7;
      s ^= s << 17;
      return double(s >> 11) * (1.0 / 9007199254740992.0) - 0.5;
    };
    for (std::size_t i = 0; i < n; ++i) {
      power_u_[i] = Vec3(next(), next(), next());
      power_theta_[i] = Vec3(next(), next(), next());
    }
  }
  std::vector<double> sm(n), si(n);
  for (std::size_t i = 0; i < n; ++i) {
    sm[i] = std::sqrt(P.inv_mass[i]);
    si[i] = std::sqrt(P.inv_inertia[i]);
  }
  std::vector<Vec3> yu(n), yt(n);
  double lambda = 0.0;
  auto normalize = [&](std::vector<Vec3>& u, std::vector<Vec3>& t) {
    double s2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) s2 += u[i].squaredNorm() + t[i].squaredNorm();
    const double s = std::sqrt(s2);
    if (s > 0.0)
      for (std::size_t i = 0; i < n; ++i) {
        u[i] /= s;
        t[i] /= s;
      }
    return s;
  };
  if (!springs.empty()) {
    normalize(power_u_, power_theta_);
    for (int it = 0; it < iterations; ++it) {
      std::fill(yu.begin(), yu.end(), Vec3::Zero());
      std::fill(yt.begin(), yt.end(), Vec3::Zero());
      for (const Spring& s : springs) {
        const Vec3 ui = sm[s.i] * power_u_[s.i], ti = si[s.i] * power_theta_[s.i];
        const Vec3 ri = s.lever_i * s.n;
        Vec3 d = -(ui + ti.cross(ri));
        Vec3 rj = Vec3::Zero();
        if (s.j >= 0) {
          rj = -s.lever_j * s.n;
          d += sm[s.j] * power_u_[s.j] + (si[s.j] * power_theta_[s.j]).cross(rj);
        }
        const double dn = d.dot(s.n);
        const Vec3 g = s.k_n * dn * s.n + s.k_t * (d - dn * s.n);  // force on j (restoring: −g)
        yu[s.i] -= sm[s.i] * g;
        yt[s.i] -= si[s.i] * ri.cross(g);
        if (s.j >= 0) {
          yu[s.j] += sm[s.j] * g;
          yt[s.j] += si[s.j] * rj.cross(g);
        }
        if (s.k_r > 0.0) {  // moment k_r·(θ_j − θ_i) on i, the opposite on j
          Vec3 dtheta = -ti;
          if (s.j >= 0) dtheta += si[s.j] * power_theta_[s.j];
          const Vec3 gr = s.k_r * dtheta;
          yt[s.i] -= si[s.i] * gr;
          if (s.j >= 0) yt[s.j] += si[s.j] * gr;
        }
      }
      double rq = 0.0;
      for (std::size_t i = 0; i < n; ++i) rq += power_u_[i].dot(yu[i]) + power_theta_[i].dot(yt[i]);
      lambda = std::max(lambda, rq);
      if (normalize(yu, yt) == 0.0) break;
      power_u_.swap(yu);
      power_theta_.swap(yt);
      est.power_iterations = it + 1;
    }
  }
  est.omega_power = std::sqrt(std::max(lambda, 0.0));
  est.omega_pair = std::sqrt(lambda_pair);
  est.omega_max = std::max(1.1 * est.omega_power, est.omega_pair);
  est.dt_crit = critical_step(est.omega_max, est.zeta);
  return est;
}

}  // namespace brash::dem
