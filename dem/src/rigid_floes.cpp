// DemSystem's rigid floes (see dem_system.h, bodies()): one rigid body per floe of rigid spheres.
// The spheres' own kick and drift run as for any sphere and are then overwritten from the body, so
// the hot loops need no test; the bodies are shared among the threads, each body's sums over its
// spheres in member order, so a run gives the same bits at any thread count.
#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

#include "brash/dem/dem_system.h"
#include "brash/dem/parallel.h"

namespace brash::dem {

std::vector<int> DemSystem::body_groups() const {
  const ParticleStore& P = particles_;
  std::vector<int> g(P.size(), -1);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.rigid[i]) g[i] = P.floe[i];
  return g;
}

namespace {

MemberState member_state(const ParticleStore& P, int i) {
  MemberState m;
  m.id = P.id[i];
  m.mass = P.inv_mass[i] > 0.0 ? 1.0 / P.inv_mass[i] : 0.0;
  m.inertia = P.inv_inertia[i] > 0.0 ? 1.0 / P.inv_inertia[i] : 0.0;
  m.x = P.x[i], m.v = P.v[i], m.w = P.w[i], m.q = P.q[i];
  return m;
}

}  // namespace

void DemSystem::make_bodies() {
  const ParticleStore& P = particles_;
  std::map<int, std::vector<MemberState>> floes;  // floe id → its rigid spheres, in id order
  std::vector<int> have;                          // the floes that have a body (bodies_ is by floe)
  for (const RigidBody& b : bodies_) have.push_back(b.floe);
  std::vector<int> by_id(P.size());
  for (std::size_t k = 0; k < P.size(); ++k) by_id[k] = int(k);
  std::sort(by_id.begin(), by_id.end(), [&](int a, int b) { return P.id[a] < P.id[b]; });
  for (int i : by_id) {
    if (!P.rigid[i]) continue;
    if (P.floe[i] < 0)
      throw std::invalid_argument("a rigid sphere (id " + std::to_string(P.id[i]) + ") without a floe");
    if (std::binary_search(have.begin(), have.end(), P.floe[i])) continue;
    if (P.inv_mass[i] == 0.0) throw std::invalid_argument("a rigid floe's sphere is fixed or has no mass");
    floes[P.floe[i]].push_back(member_state(P, i));
  }
  std::size_t before = bodies_.size();
  for (auto& [floe, members] : floes)
    if (!members.empty()) bodies_.push_back(make_rigid_body(members, floe));
  if (bodies_.size() == before) return;
  std::sort(bodies_.begin(), bodies_.end(),
            [](const RigidBody& a, const RigidBody& b) { return a.floe < b.floe; });
  // The new bodies' spheres move rigidly from now on (velocities projected on the rigid motion).
  for (const RigidBody& b : bodies_) move_members(b, true, b.v, b.L);
}

void DemSystem::remake_bodies() {
  std::vector<RigidBody> kept;
  for (const RigidBody& b : bodies_) {
    std::vector<MemberState> members;
    for (ParticleId id : b.members) {
      const int i = index_of(id);
      if (i >= 0) members.push_back(member_state(particles_, i));
    }
    if (members.size() == b.members.size()) {
      kept.push_back(b);
    } else if (!members.empty()) {
      kept.push_back(make_rigid_body(members, b.floe));  // its force and torque: gathered below
    }
  }
  bodies_.swap(kept);
  gather_bodies();
}

void DemSystem::move_members(const RigidBody& b, bool place, const Vec3& vp, const Vec3& Lp) {
  ParticleStore& P = particles_;
  const Vec3 w = b.omega(), wp = b.omega_of(Lp);
  const Eigen::Matrix3d R = b.q.toRotationMatrix();  // once per body: 9 products per sphere after
  for (std::size_t k = 0; k < b.members.size(); ++k) {
    const int i = index_of_id_[std::size_t(b.members[k])];
    Vec3 r;
    if (place) {
      r = R * b.offsets[k];
      P.x[i] = b.x + r;
      P.q[i] = b.q * b.member_q[k];  // unit to rounding, made afresh each step (no drift)
    } else {
      r = P.x[i] - b.x;  // placed this step: the same offset to rounding
    }
    P.v[i] = b.v + w.cross(r);
    P.w[i] = w;
    if (v_pred_.size() == P.size()) {
      v_pred_[i] = vp + wp.cross(r);
      w_pred_[i] = wp;
    }
  }
}

namespace {

// The force and torque about its centre from body b's spheres, in member order.
void gather_body(RigidBody& b, const ParticleStore& P, const std::vector<int>& index_of_id) {
  Vec3 F = Vec3::Zero(), T = Vec3::Zero();
  for (ParticleId id : b.members) {
    const int i = index_of_id[std::size_t(id)];
    F += P.f[i];
    T += (P.x[i] - b.x).cross(P.f[i]) + P.t[i];
  }
  b.force = F;
  b.torque = T;
}

}  // namespace

void DemSystem::gather_bodies() {
  for (RigidBody& b : bodies_) gather_body(b, particles_, index_of_id_);
}

bool DemSystem::open_bodies(double dt, double limit2) {
  const double h = 0.5 * dt;
  const std::int64_t nb = std::int64_t(bodies_.size());
  int need = 0;
  parallel_region(std::int64_t(particles_.size()) > kParallelMin, [&] {
    int mine = 0;
#pragma omp for schedule(static) nowait
    for (std::int64_t k = 0; k < nb; ++k) {  // each body writes its own spheres only
      RigidBody& b = bodies_[std::size_t(k)];
      b.kick(h);
      b.drift(dt);
      move_members(b, true, b.v + (h / b.mass) * b.force, b.L + h * b.torque);
      for (ParticleId id : b.members) {
        const int i = index_of_id_[std::size_t(id)];
        if ((particles_.x[i] - x_ref_[i]).squaredNorm() > limit2) mine = 1;
      }
    }
    if (mine) {
#pragma omp atomic
      need |= mine;
    }
  });
  return need != 0;
}

void DemSystem::close_bodies(double h) {
  const std::int64_t nb = std::int64_t(bodies_.size());
  parallel_region(std::int64_t(particles_.size()) > kParallelMin, [&] {
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < nb; ++k) {
      RigidBody& b = bodies_[std::size_t(k)];
      gather_body(b, particles_, index_of_id_);
      b.kick(h);
      move_members(b, false, b.v, b.L);
    }
  });
}

void DemSystem::wrap_periodic() {
  ParticleStore& P = particles_;
  const Periodic& box = settings_.periodic;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (!P.rigid[i]) P.x[i] += box.wrap_shift(P.x[i]);
  // A rigid floe by its centre, its spheres with it (some may lie past the face: their pairs meet
  // their neighbours' images). The store's order may have changed since the last rebuild (a removal).
  if (bodies_.empty()) return;
  std::map<ParticleId, std::size_t> at;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.rigid[i]) at[P.id[i]] = i;
  for (RigidBody& b : bodies_) {
    const Vec3 s = box.wrap_shift(b.x);
    if (s.isZero()) continue;
    b.x += s;
    for (ParticleId id : b.members)
      if (auto it = at.find(id); it != at.end()) P.x[it->second] += s;
  }
}

}  // namespace brash::dem
