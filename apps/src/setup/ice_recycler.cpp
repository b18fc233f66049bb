#include "brash/app/setup/ice_recycler.h"

#include <algorithm>
#include <cmath>

#include "brash/app/errors.h"

namespace brash::app {

IceRecycler::IceRecycler(const Scene& scene, int body, Obstacles obstacles, int bond_params_index,
                         std::uint64_t seed)
    : scene_(scene),
      body_(body),
      obstacles_(std::move(obstacles)),
      bond_params_(bond_params_index),
      seed_(seed) {
  const IceSpec& b = scene.ice[std::size_t(body)];
  const double drive = body_velocity(scene, b).x();
  if (drive == 0.0) {
    throw InputError(b.where +
                     ": recycle = true needs a drive along x (the body's velocity or water.current has "
                     "no x component); recycling runs along x");
  }
  if (b.pusher)
    throw InputError(b.where +
                     ": recycle and pusher exclude each other (the pusher holds the upstream edge)");
  dir_ = drive > 0.0 ? 1.0 : -1.0;
  const double cell = b.thickness / b.layers;
  strip_ = std::max(b.kind == IceKind::broken ? 1.5 * b.floe_max : 0.0, 10.0 * cell);
}

bool IceRecycler::apply(dem::DemSystem& sys, IdCounter& ids, std::vector<int>& floe_body) {
  const IceSpec& b = scene_.ice[std::size_t(body_)];
  const dem::ParticleStore& P = sys.particles();
  const double x_down = dir_ > 0 ? b.region_x[1] : b.region_x[0];
  const double x_up = dir_ > 0 ? b.region_x[0] : b.region_x[1];
  bool changed = false;
  // 1. Out downstream: particles of this body wholly past the downstream edge.
  std::vector<std::uint8_t> remove(P.size(), 0);
  std::int64_t n_remove = 0;
  double front = dir_ > 0 ? 1e300 : -1e300;  // upstream-most extent of the body's ice
  for (std::size_t i = 0; i < P.size(); ++i) {
    const int f = P.floe[i];
    if (f < 0 || f >= int(floe_body.size()) || floe_body[std::size_t(f)] != body_) continue;
    if (dir_ * (P.x[i].x() - x_down) > P.radius[i]) {
      remove[i] = 1;
      ++n_remove;
      continue;
    }
    front = dir_ > 0 ? std::min(front, P.x[i].x() - P.radius[i]) : std::max(front, P.x[i].x() + P.radius[i]);
  }
  if (n_remove > 0) {
    sys.remove_particles(remove);
    removed_ += n_remove;
    changed = true;
  }
  if (std::abs(front) > 1e299) front = x_up;
  if (first_) {
    front_offset_ = dir_ * (front - x_up);
    first_ = false;
  }
  // The upstream edge of the region the upstream-most ice came from, moving with that ice.
  const double edge = front - dir_ * front_offset_;
  // 2. In upstream: a new strip of the same statistics ahead of that edge, once it has moved into the
  //    window by half a strip past the strip's outer edge (one strip always waits upstream).
  if (dir_ * (edge - (x_up - dir_ * strip_)) > 0.5 * strip_) {
    const double near = edge, far = near - dir_ * strip_;
    dem::Region2 region{std::min(near, far), std::max(near, far), b.region_y[0], b.region_y[1]};
    GeneratedBody g = generate_body(scene_, b, region, seed_ + 7919ull * std::uint64_t(++strips_), obstacles_,
                                    ids.next_id, ids.next_floe, bond_params_);
    ids.next_id += dem::ParticleId(g.lattice.spheres.size());
    ids.next_floe += int(g.field.floes.size());
    floe_body.resize(std::size_t(ids.next_floe), body_);
    double new_front = dir_ > 0 ? 1e300 : -1e300;
    for (const dem::SphereInit& s : g.lattice.spheres)
      new_front = dir_ > 0 ? std::min(new_front, s.position.x() - s.radius)
                           : std::max(new_front, s.position.x() + s.radius);
    if (!g.lattice.spheres.empty()) front_offset_ = dir_ * (new_front - far);
    sys.insert(g.lattice.spheres, g.lattice.bonds);
    inserted_ += std::int64_t(g.lattice.spheres.size());
    changed = true;
  }
  return changed;
}

void IceRecycler::archive_state(dem::StateArchive& ar, const std::string& prefix) {
  ar.value(prefix + "strips", strips_);
  ar.value(prefix + "front_offset", front_offset_);
  ar.value(prefix + "first", first_);
  ar.value(prefix + "removed", removed_);
  ar.value(prefix + "inserted", inserted_);
}

}  // namespace brash::app
