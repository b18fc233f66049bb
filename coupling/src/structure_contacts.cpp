// Particle–structure contacts (see structure_contacts.h).
#include "brash/coupling/structure_contacts.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "brash/coupling/load_transfer.h"
#include "brash/coupling/sphere_triangle.h"
#include "brash/dem/cell_shape.h"
#include "brash/dem/parallel.h"

namespace brash::coupling {
namespace {

// A triangle within reach of a particle: its closest point (with feature) and distance.
struct Touch {
  int tri;
  ClosestPoint cp;
  double dist;
};

}  // namespace

// A thread's scratch for the narrow phase, kept for the process (add_forces does not nest): no
// allocation per particle or per step once warm.
struct StructureContacts::Scratch {
  std::vector<int> cand, faces, verts_seen;
  std::vector<std::pair<int, int>> edges_seen, edges_ok;
  std::vector<Touch> touches;
  std::vector<const Touch*> accepted;
  std::vector<History> new_hist;
  std::vector<char> used;
};

StructureContacts::StructureContacts(const StructureSurface& surface, const dem::PairTable& pairs,
                                     const dem::ContactSettings& contact, int material,
                                     const Vec3& moment_origin)
    : surface_(surface),
      pairs_(pairs),
      law_(dem::make_contact_law(contact)),
      material_(material),
      origin_(moment_origin) {
  int n_nodes = 0;
  for (int t = 0; t < surface.n_triangles(); ++t)
    for (int a : surface.triangle(t)) n_nodes = std::max(n_nodes, a + 1);
  nodal_impulse_ = Eigen::VectorXd::Zero(6 * n_nodes);
}

void StructureContacts::take_nodal_impulse(Eigen::VectorXd& out) {
  out.swap(nodal_impulse_);
  nodal_impulse_.setZero(out.size());
}

StructureContacts::IceLoad StructureContacts::take_ice_load() {
  IceLoad out = ice_;
  ice_ = IceLoad{};
  return out;
}

double StructureContacts::omega2_bound(const dem::ParticleStore& P, const std::vector<double>& inv_mass,
                                       double v) const {
  double best = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (inv_mass[i] == 0.0) continue;
    const double r = P.radius[i];
    // The stiffest springs (dem::spring_envelope: at impact or at the crushing cap over the cell's face)
    // and a lattice cell's rolling spring (docs/physics-choices.md "Rolling resistance of lattice cells").
    const dem::PairParams& pp = pairs_(P.material[i], material_);
    const double face = pp.crushing() && pp.crush_face ? dem::crushing_face(P, i) : 0.0;
    const dem::NormalElastic el = dem::spring_envelope(law_, pp, 1.0 / inv_mass[i], r, v, face);
    const double lever = dem::cell_rolling_lever(pp, P, i);
    const double k_r =
        dem::has_rolling(pp, lever) ? dem::rolling_lever(pp, r, lever).stiffness(el.normal_stiffness) : 0.0;
    // A rigid floe's sphere: inv_mass is its body's largest, rotation included; a free sphere turns too.
    const double tangential = P.rigid[i] ? inv_mass[i] : inv_mass[i] + r * r * P.inv_inertia[i];
    best = std::max(best, std::max(el.normal_stiffness * inv_mass[i], el.tangential_stiffness * tangential) +
                              (P.rigid[i] ? 0.0 : k_r * P.inv_inertia[i]));
  }
  return best;
}

void StructureContacts::add_forces(const dem::ParticleStore& P, const std::vector<Vec3>& v_pred,
                                   const std::vector<Vec3>& w_pred, std::vector<Vec3>& f,
                                   std::vector<Vec3>& t, double dt) {
  const auto t0 = std::chrono::steady_clock::now();
  // 1. Particles whose reach overlaps the surface's box: each thread scans a contiguous share of
  // the particles (about the share of the DEM's blocks it has just drifted), and the shares are
  // joined in thread order, which is particle order. One thread scanning them all read every
  // particle's position into its cache each step, lines that the other thread's next drift then
  // had to take back (docs/performance.md, "Particles in column order").
  const Vec3 lo = surface_.box_lo(), hi = surface_.box_hi();
  const std::int64_t n = std::int64_t(P.size());
  near_parts_.resize(std::size_t(omp_get_max_threads()));
  for (NearPart& part : near_parts_) {  // all of them: a team may be smaller, or the body run directly
    part.near.clear();
    part.id_max = -1;
  }
  dem::parallel_region(n > dem::kParallelMin, [&] {
    NearPart& part = near_parts_[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(static) nowait
    for (std::int64_t i = 0; i < n; ++i) {
      part.id_max = std::max(part.id_max, P.id[i]);
      const double r = P.radius[i];
      if ((P.x[i].array() + r < lo.array()).any() || (P.x[i].array() - r > hi.array()).any()) continue;
      part.near.push_back(int(i));
    }
  });
  near_.clear();
  dem::ParticleId id_max = -1;
  for (const NearPart& part : near_parts_) {
    near_.insert(near_.end(), part.near.begin(), part.near.end());
    id_max = std::max(id_max, part.id_max);
  }
  if (history_.size() < std::size_t(id_max + 1)) history_.resize(std::size_t(id_max + 1));
  if (candidate_lists_.size() < history_.size()) candidate_lists_.resize(history_.size());
  // 2. Narrow phase and contact law (parallel over the near particles, each writing its own slots).
  std::visit([&](const auto& law) { evaluate(law, P, v_pred, w_pred, dt); }, law_);
  // Particles that are no longer near lose their history (near_mark_ is reset after use).
  {
    if (near_mark_.size() < history_.size()) near_mark_.resize(history_.size(), 0);
    for (int i : near_) near_mark_[std::size_t(P.id[std::size_t(i)])] = 1;
    for (dem::ParticleId id : with_history_)
      if (!near_mark_[std::size_t(id)]) history_[std::size_t(id)].clear();
    with_history_.clear();
    for (int i : near_) {
      const dem::ParticleId id = P.id[std::size_t(i)];
      near_mark_[std::size_t(id)] = 0;
      if (!history_[std::size_t(id)].empty()) with_history_.push_back(id);
    }
  }
  // 3. Accumulate in particle order (deterministic).
  Vec3 step_force = Vec3::Zero();
  double elastic = 0.0;
  records_.clear();
  behind_ = -1;
  near_ids_.resize(near_.size());
  near_radius_.resize(near_.size());
  for (std::size_t k = 0; k < near_.size(); ++k) {
    const int i = near_[k];
    near_ids_[k] = P.id[std::size_t(i)];
    near_radius_[k] = P.radius[std::size_t(i)];
    if (behind_part_[k] >= 0 && behind_ < 0) behind_ = P.id[i];
    dissipated_ += diss_[k];
    crushed_ += crush_[k];
    elastic += elastic_part_[k];
    for (std::size_t c = 0; c < per_particle_[k].size(); ++c) {
      const dem::ContactResult& res = results_[k][c];
      f[i] += res.force_i;
      t[i] += res.torque_i;
      const NodalLoads loads = equivalent_nodal_loads(bary_[k][c], lever_[k][c], res.force_i, torque_[k][c]);
      const auto& tri = surface_.triangle(per_particle_[k][c].triangle);
      for (int a = 0; a < 3; ++a) {
        nodal_impulse_.segment<3>(6 * tri[a]) += dt * loads.force[a];
        nodal_impulse_.segment<3>(6 * tri[a] + 3) += dt * loads.moment[a];
      }
      const Vec3 fs = -res.force_i;
      step_force += fs;
      ice_.force_impulse += dt * fs;
      ice_.moment_impulse += dt * ((per_particle_[k][c].point - origin_).cross(fs) - torque_[k][c]);
      total_impulse_ += dt * fs;
      records_.push_back(per_particle_[k][c]);
    }
  }
  for (int c = 0; c < 3; ++c)
    if (std::abs(step_force[c]) > std::abs(ice_.force_max[c])) ice_.force_max[c] = step_force[c];
  ice_.duration += dt;
  elastic_ = elastic;
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class Law>
void StructureContacts::evaluate(const Law& law, const dem::ParticleStore& P, const std::vector<Vec3>& v_pred,
                                 const std::vector<Vec3>& w_pred, double dt) {
  const int m = int(near_.size());
  per_particle_.resize(std::size_t(m));
  results_.resize(std::size_t(m));
  bary_.resize(std::size_t(m));
  lever_.resize(std::size_t(m));
  torque_.resize(std::size_t(m));
  diss_.assign(std::size_t(m), 0.0);
  crush_.assign(std::size_t(m), 0.0);
  elastic_part_.assign(std::size_t(m), 0.0);
  behind_part_.assign(std::size_t(m), -1);
  const bool two_sided = surface_.two_sided();
  dem::parallel_region(m >= 32, [&] {
    static thread_local Scratch scratch;
    std::vector<int>& cand = scratch.cand;
    std::vector<int>& faces = scratch.faces;
    std::vector<int>& verts_seen = scratch.verts_seen;
    std::vector<std::pair<int, int>>& edges_seen = scratch.edges_seen;
    std::vector<std::pair<int, int>>& edges_ok = scratch.edges_ok;
    std::vector<Touch>& touches = scratch.touches;
    std::vector<const Touch*>& accepted = scratch.accepted;
    std::vector<History>& new_hist = scratch.new_hist;
    std::vector<char>& used = scratch.used;
#pragma omp for schedule(dynamic, 8)
    for (int k = 0; k < m; ++k) {
      const int i = near_[k];
      per_particle_[k].clear();
      results_[k].clear();
      bary_[k].clear();
      lever_[k].clear();
      torque_[k].clear();
      std::vector<History>& hist = history_[std::size_t(P.id[i])];
      const Vec3 x = P.x[i];
      const double R = P.radius[i];
      // Candidates from the particle's list, retaken when it has moved a quarter radius or the grid
      // was rebuilt (the bounding spheres include the structure's skin).
      CandidateList& list = candidate_lists_[std::size_t(P.id[i])];
      const double list_skin = 0.25 * R;
      if (list.generation != surface_.grid_generation() || list.radius != R ||
          (x - list.x).squaredNorm() > list_skin * list_skin) {
        surface_.candidates_near(x, R + list_skin, list.listed);
        list.x = x;
        list.radius = R;
        list.generation = surface_.grid_generation();
      }
      surface_.candidates_among(x, R, list.listed, cand);
      touches.clear();
      for (int tr : cand) {
        const auto& n = surface_.triangle(tr);
        ClosestPoint cp =
            closest_point_on_triangle(x, surface_.node(n[0]), surface_.node(n[1]), surface_.node(n[2]));
        // Canonical feature from the barycentric weights, so that round-off cannot make one point a
        // face of one triangle and an edge (or vertex) of its neighbour.
        {
          constexpr double eps = 1e-9;
          int zeros = 0, nonzero = -1;
          for (int a = 0; a < 3; ++a) {
            if (cp.bary[a] < eps)
              ++zeros;
            else
              nonzero = a;
          }
          if (zeros >= 2) {
            cp.feature = Feature::vertex;
            cp.index = nonzero;
          } else if (zeros == 1) {
            for (int a = 0; a < 3; ++a)
              if (cp.bary[a] < eps) cp.index = (a + 1) % 3;  // the edge opposite corner a
            cp.feature = Feature::edge;
          } else {
            cp.feature = Feature::face;
          }
        }
        const double d = (x - cp.point).norm();
        if (d < R + surface_.half_thickness(tr)) touches.push_back({tr, cp, d});
      }
      if (touches.empty() || P.inv_mass[i] == 0.0) {
        hist.clear();
        continue;
      }
      // Features: faces first, then edges, then vertices (keys: triangle, node pair, node).
      faces.clear();
      edges_seen.clear();
      edges_ok.clear();
      verts_seen.clear();
      auto contains = [](const auto& v, const auto& item) {
        return std::find(v.begin(), v.end(), item) != v.end();
      };
      // Adds item unless present; true if it was new (a particle touches a handful of features).
      auto insert = [&](auto& v, const auto& item) {
        if (contains(v, item)) return false;
        v.push_back(item);
        return true;
      };
      accepted.clear();
      auto nc_of = [&](const Touch& tc) -> Vec3 {
        return tc.dist > 1e-12 * R ? Vec3((x - tc.cp.point) / tc.dist)
                                   : Vec3(surface_.outward_normal(tc.tri));
      };
      for (const Touch& tc : touches) {
        if (tc.cp.feature != Feature::face) continue;
        const double side = (x - tc.cp.point).dot(surface_.outward_normal(tc.tri));
        if (!two_sided && side <= 0.0) {
          behind_part_[k] = i;
          continue;
        }
        faces.push_back(tc.tri);
        accepted.push_back(&tc);
      }
      for (const Touch& tc : touches) {
        if (tc.cp.feature != Feature::edge) continue;
        const auto& n = surface_.triangle(tc.tri);
        const int a = n[tc.cp.index], b = n[(tc.cp.index + 1) % 3];
        const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
        if (!insert(edges_seen, key)) continue;
        const std::vector<int>& adj = surface_.edge_faces(a, b);
        bool blocked = false;
        Vec3 nsum = Vec3::Zero();
        for (int fa : adj) {
          blocked = blocked || contains(faces, fa);
          nsum += surface_.outward_normal(fa);
        }
        if (blocked) continue;
        const Vec3 nc = nc_of(tc);
        if (!two_sided && nc.dot(nsum) <= (adj.size() == 1 ? -0.5 : 0.0)) continue;
        // Normal cone of the edge: the particle must not lie over either adjacent face, i.e. x − q
        // has no component along a face's in-plane direction pointing from the edge into the face.
        {
          const Vec3 ea = surface_.node(a), eb = surface_.node(b);
          const Vec3 dir = (eb - ea).normalized();
          bool outside = false;
          for (int fa : adj) {
            const auto& fn = surface_.triangle(fa);
            const int third = fn[0] != a && fn[0] != b ? fn[0] : (fn[1] != a && fn[1] != b ? fn[1] : fn[2]);
            Vec3 in = surface_.outward_normal(fa).cross(dir);
            if (in.dot(surface_.node(third) - ea) < 0.0) in = -in;
            if ((x - tc.cp.point).dot(in) > 1e-9 * tc.dist) outside = true;
          }
          if (outside) continue;
        }
        edges_ok.push_back(key);
        accepted.push_back(&tc);
      }
      for (const Touch& tc : touches) {
        if (tc.cp.feature != Feature::vertex) continue;
        const int v = surface_.triangle(tc.tri)[tc.cp.index];
        if (!insert(verts_seen, v)) continue;
        bool blocked = false;
        Vec3 nsum = Vec3::Zero();
        for (int fa : surface_.node_faces(v)) {
          blocked = blocked || contains(faces, fa);
          nsum += surface_.outward_normal(fa);
          const auto& n = surface_.triangle(fa);
          for (int e = 0; e < 3; ++e) {
            const int a = n[e], b = n[(e + 1) % 3];
            if ((a == v || b == v) && contains(edges_ok, std::pair<int, int>{std::min(a, b), std::max(a, b)}))
              blocked = true;
          }
        }
        if (blocked) continue;
        if (!two_sided && nc_of(tc).dot(nsum) <= -0.5 * nsum.norm()) continue;
        // Normal cone (Voronoi region) of the vertex: (x − v)·(w − v) ≤ 0 for every neighbour w.
        {
          const Vec3 xv = x - surface_.node(v);
          bool outside = false;
          for (int fa : surface_.node_faces(v))
            for (int w : surface_.triangle(fa)) {
              if (w == v) continue;
              const Vec3 vw = surface_.node(w) - surface_.node(v);
              if (xv.dot(vw) > 1e-9 * xv.norm() * vw.norm()) outside = true;
            }
          if (outside) continue;
        }
        accepted.push_back(&tc);
      }
      // Contact law for each accepted feature.
      new_hist.clear();
      used.assign(hist.size(), 0);
      for (const Touch* tc : accepted) {
        const double h = surface_.half_thickness(tc->tri);
        const Vec3 nc = nc_of(*tc);
        const double overlap = R + h - tc->dist;
        const Vec3 q = tc->cp.point;
        const Vec3 p = q + (h - 0.5 * overlap) * nc;
        const Vec3 e = p - q;
        const auto& n = surface_.triangle(tc->tri);
        Vec3 vs = Vec3::Zero(), ws = Vec3::Zero();
        for (int a = 0; a < 3; ++a) {
          vs += tc->cp.bary[a] * surface_.node_velocity(n[a]);
          ws += tc->cp.bary[a] * surface_.node_rotation_rate(n[a]);
        }
        vs += ws.cross(e);
        // History of the nearest previous contact point of this particle (within R).
        dem::ContactHistory ch;
        int best = -1;
        double best_d = R;
        for (std::size_t o = 0; o < hist.size(); ++o) {
          const double d = (hist[o].point - p).norm();
          if (!used[o] && d < best_d) {
            best_d = d;
            best = int(o);
          }
        }
        if (best >= 0) {
          used[std::size_t(best)] = 1;
          ch = hist[std::size_t(best)].state;
        }
        dem::ContactGeometry g;
        g.normal = -nc;
        g.overlap = overlap;
        g.lever_i = R - 0.5 * overlap;
        g.lever_j = 0.0;
        dem::ContactBody body;
        body.m_star = 1.0 / P.inv_mass[i];
        body.r_star = R;
        body.face_area = dem::crushing_face(P, std::size_t(i));
        body.plastic_max = kCrushReach * R;
        if (P.inv_inertia[i] > 0.0)
          body.rolling_inertia = 1.0 / P.inv_inertia[i] + g.lever_i * g.lever_i * body.m_star;
        const dem::PairParams& pp = pairs_(P.material[i], material_);
        body.rolling_lever = dem::cell_rolling_lever(pp, P, std::size_t(i));
        // The structure's side moves as the structure integrates it: no kick on that side.
        const dem::ContactKinematics kin{v_pred[i],    w_pred[i],          vs,
                                         Vec3::Zero(), v_pred[i] - P.v[i], w_pred[i] - P.w[i]};
        dem::ContactResult res;
        contact_force(law, pp, g, kin, body, dt, ch, res);
        new_hist.push_back({p, ch});
        const Vec3 r_i = g.lever_i * g.normal;
        ContactRecord rec;
        rec.particle = P.id[i];
        rec.triangle = tc->tri;
        rec.point = p;
        rec.normal = nc;
        rec.force = res.force_i;
        rec.normal_force = res.normal_force;
        rec.overlap = overlap;
        {
          const Vec3 v_rel = v_pred[i] + w_pred[i].cross(-g.lever_i * nc) - vs;
          rec.slip = v_rel - v_rel.dot(nc) * nc;
        }
        per_particle_[k].push_back(rec);
        results_[k].push_back(res);
        bary_[k].push_back(tc->cp.bary);
        lever_[k].push_back(e);
        torque_[k].push_back(res.torque_i - r_i.cross(res.force_i));  // the contact couple (rolling)
        diss_[k] += res.dissipated;
        crush_[k] += res.crushed;
        elastic_part_[k] += res.elastic_energy;
      }
      hist.swap(new_hist);  // the old entries become the next particle's (cleared) scratch
    }
  });
}

}  // namespace brash::coupling

namespace brash::coupling {

std::vector<StructureContacts::AtLimit> StructureContacts::at_crushing_limit() const {
  std::vector<AtLimit> out;
  if (!(crushed_ > 0.0)) return out;  // no crushing contact has yielded yet
  for (std::size_t k = 0; k < near_ids_.size(); ++k) {
    const dem::ParticleId id = near_ids_[k];
    for (const History& e : history_[std::size_t(id)]) {
      if (e.state.plastic >= kCrushReach * near_radius_[k] * (1.0 - 1e-12)) {
        out.push_back({id, e.point});
        break;
      }
    }
  }
  return out;
}

bool StructureContacts::touching(dem::ParticleId id) const {
  return std::size_t(id) < history_.size() && !history_[std::size_t(id)].empty();
}

double StructureContacts::release(const std::vector<dem::ParticleId>& ids) {
  std::vector<dem::ParticleId> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  auto listed = [&](dem::ParticleId id) { return std::binary_search(sorted.begin(), sorted.end(), id); };
  double elastic = 0.0;
  for (std::size_t k = 0; k < near_ids_.size(); ++k) {
    if (!listed(near_ids_[k])) continue;
    elastic += elastic_part_[k];
    elastic_part_[k] = 0.0;
    history_[std::size_t(near_ids_[k])].clear();
  }
  elastic_ -= elastic;
  with_history_.erase(std::remove_if(with_history_.begin(), with_history_.end(), listed),
                      with_history_.end());
  return elastic;
}

void StructureContacts::archive_state(dem::StateArchive& ar) {
  // Histories of the particles that have them: (id, count) pairs and the entries in that order,
  // kHistoryWidth numbers each (checkpoints before the rate law have 10: no brittle state).
  constexpr std::size_t kHistoryWidth = 11;
  std::vector<std::int64_t> index;
  std::vector<double> entries;
  if (!ar.loading()) {
    for (dem::ParticleId id : with_history_) {
      const std::vector<History>& h = history_[std::size_t(id)];
      index.insert(index.end(), {id, std::int64_t(h.size())});
      for (const History& e : h)
        entries.insert(entries.end(), {e.point.x(), e.point.y(), e.point.z(), e.state.xi.x(), e.state.xi.y(),
                                       e.state.xi.z(), e.state.rolling.x(), e.state.rolling.y(),
                                       e.state.rolling.z(), e.state.plastic, e.state.brittle ? 1.0 : 0.0});
    }
  }
  ar.integers("structure_contacts/history_index", index);
  ar.doubles("structure_contacts/history", entries);
  ar.array("structure_contacts/nodal_impulse", nodal_impulse_);
  ar.value("structure_contacts/load_force_impulse", ice_.force_impulse);
  ar.value("structure_contacts/load_moment_impulse", ice_.moment_impulse);
  ar.value("structure_contacts/load_force_max", ice_.force_max);
  ar.value("structure_contacts/load_duration", ice_.duration);
  ar.value("structure_contacts/total_impulse", total_impulse_);
  ar.value("structure_contacts/elastic", elastic_);
  ar.value("structure_contacts/dissipated", dissipated_);
  ar.value("structure_contacts/crushed", crushed_);
  if (ar.loading()) {
    for (std::vector<History>& h : history_) h.clear();
    with_history_.clear();
    std::size_t count = 0;
    for (std::size_t k = 0; k + 1 < index.size(); k += 2) count += std::size_t(index[k + 1]);
    const std::size_t width = count > 0 && entries.size() == 10 * count ? 10 : kHistoryWidth;
    if (entries.size() != width * count)
      throw std::runtime_error("checkpoint: structure_contacts/history has " +
                               std::to_string(entries.size()) + " numbers for " + std::to_string(count) +
                               " contacts");
    std::size_t e = 0;
    for (std::size_t k = 0; k + 1 < index.size(); k += 2) {
      const auto id = std::size_t(index[k]);
      if (history_.size() <= id) history_.resize(id + 1);
      std::vector<History>& h = history_[id];
      for (std::int64_t c = 0; c < index[k + 1]; ++c, e += width) {
        const double* r = &entries[e];
        h.push_back(History{Vec3(r[0], r[1], r[2]),
                            dem::ContactHistory{Vec3(r[3], r[4], r[5]), Vec3(r[6], r[7], r[8]), r[9],
                                                width > 10 && r[10] != 0.0}});
      }
      with_history_.push_back(dem::ParticleId(id));
    }
    behind_ = -1;
  }
}

}  // namespace brash::coupling
