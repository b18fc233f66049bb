// DEM system stepping (see dem_system.h).
#include "brash/dem/dem_system.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "brash/dem/drift.h"
#include "brash/dem/parallel.h"

namespace brash::dem {

namespace {
// A driven wall's velocity at the force time: its half-step speed plus half a step of acceleration a,
// within its top speed.
Vec3 force_time_velocity(const Wall& w, double a, double dt) {
  return std::clamp(w.speed + 0.5 * dt * a, -w.speed_max, w.speed_max) * w.direction;
}
}  // namespace
namespace {

// Fixed reduction blocks: sums run over blocks of this many particles (or bonds) in a fixed order,
// so results do not depend on the thread count. The size depends on the count alone: 1024 for large
// systems, halved down to 128 until there are at least 16 blocks to share among the threads. With
// one size of 1024, the 6,237 spheres of the 3-layer study scene made 7 blocks, of which two threads
// got 4 and 3 (docs/performance.md, "Particles in column order").
std::int64_t block_size(std::size_t count) {
  std::int64_t b = 1024;
  while (b > 128 && std::int64_t(count) < 16 * b) b /= 2;
  return b;
}

std::uint64_t pair_key(ParticleId a, ParticleId b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | std::uint64_t(b);
}

// The doubles of an array of 3-vectors or quaternions (Eigen stores them without padding).
static_assert(sizeof(Vec3) == 3 * sizeof(double) && sizeof(Quat) == 4 * sizeof(double));
template <class T>
double* components(std::vector<T>& a) {
  return reinterpret_cast<double*>(a.data());
}

}  // namespace

DemSystem::DemSystem(std::vector<Material> materials, DemSettings settings,
                     std::vector<PairOverride> overrides)
    : materials_(std::move(materials)),
      settings_(settings),
      pairs_(materials_, settings.contact, overrides),
      law_(make_contact_law(settings.contact)),
      rolling_(settings.contact.rolling_friction > 0.0) {
  for (int a = 0; a < pairs_.n_materials(); ++a)
    for (int b = 0; b < pairs_.n_materials(); ++b) crushing_ = crushing_ || pairs_(a, b).crushing();
}

int DemSystem::add_bond_params(const BondParams& p) {
  net_.params.push_back(p);
  net_.constants.push_back(bond_constants(p));
  return int(net_.params.size()) - 1;
}

void DemSystem::set_applied_force(ParticleId id, const Vec3& force) {
  for (auto& [pid, f] : applied_)
    if (pid == id) {
      f = force;
      return;
    }
  applied_.emplace_back(id, force);
}

void DemSystem::set_dt(double dt) {
  time_origin_ = time();
  step_origin_ = step_;
  settings_.dt = dt;
}

void DemSystem::initialize() {
  const std::size_t n = particles_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const int m = particles_.material[i];
    if (m < 0 || m >= int(materials_.size())) throw std::invalid_argument("particle with unknown material");
    if (materials_[m].rigid) {
      throw std::invalid_argument("material '" + materials_[m].name +
                                  "' is rigid; only walls and structures may be rigid");
    }
  }
  for (ParticleId id : particles_.id)
    if (id < 0 || id >= (ParticleId(1) << 32)) throw std::invalid_argument("particle id out of range");
  double r_max = 0.0;
  for (double r : particles_.radius) r_max = std::max(r_max, r);
  skin_ = settings_.skin > 0.0 ? settings_.skin : 0.2 * r_max;
  wall_hist_.assign(walls_.size(), std::vector<ContactHistory>(n));
  wall_touch_.assign(walls_.size(), std::vector<std::uint8_t>(n, 0));
  pair_xi_.clear();
  pair_roll_.clear();
  pair_plastic_.clear();
  pair_touch_.clear();
  list_ = NeighborList{};
  v_pred_.clear();
  w_pred_.clear();
  kick_inv_mass_.clear();
  if (settings_.water.enabled && settings_.water.added_mass > 0.0) kick_inv_mass_ = particles_.inv_mass;
  update_rolling();
  rebuild();
  bodies_.clear();
  make_bodies();
  make_pending_bonds();
  set_far_field_impedances();
  compute_forces(0.0, 0.0);
  for (Wall& w : walls_) {
    if (!w.driven()) continue;
    w.force = driven_wall_force(std::size_t(&w - walls_.data()));
    if (w.far_field()) {  // the far sheet starts in balance with the push it meets
      w.far_force = w.force.dot(w.direction);
    } else {
      w.velocity = force_time_velocity(w, (w.drive_force - w.force.dot(w.direction)) / w.mass, settings_.dt);
    }
  }
  if (external_) external_->add_forces(particles_, v_pred_, w_pred_, particles_.f, particles_.t, 0.0);
  gather_bodies();
  dissipated_ = 0.0;
  crushed_ = 0.0;
  fracture_ = 0.0;
  water_work_ = 0.0;
  external_work_ = 0.0;
  initial_total_ = 0.0;
  initial_total_ = energy().mechanical();
}

void DemSystem::update_rolling() {
  // Rolling resistance is on with μ_r > 0, or with cell rolling where a free lattice cell exists
  // (contact_params.h, cell_rolling_lever); it stays on once on (the pairs keep their rolling springs).
  bool cells = false;
  if (settings_.contact.cell_rolling)
    for (std::size_t i = 0; i < particles_.size() && !cells; ++i) cells = free_cell(particles_, i);
  rolling_ = rolling_ || cells;
}

void DemSystem::make_pending_bonds() {
  if (net_.pending.empty()) return;
  const ParticleStore& P = particles_;
  for (const BondRequest& r : net_.pending) {
    const int ia = index_of(r.a), ib = index_of(r.b);
    if (ia < 0 || ib < 0 || ia == ib)
      throw std::invalid_argument("bond between unknown or identical particles");
    if (P.rigid[ia] && P.rigid[ib] && P.floe[ia] == P.floe[ib]) {
      // Within one rigid floe: no bond, the faces between the two are covered for good.
      const int face = face_of_direction(P.lattice[ia], P.q[ia].conjugate() * (P.x[ib] - P.x[ia]));
      particles_.faces[ia] |= std::uint8_t(1u << face);
      particles_.faces[ib] |= std::uint8_t(1u << opposite_face(P.lattice[ia], face));
      continue;
    }
    if (r.params < 0 || r.params >= int(net_.params.size()))
      throw std::invalid_argument("bond with unknown parameters");
    // Across a periodic face the bond joins b's minimum image (a bond is shorter than half the box,
    // which holds three neighbour cells along each periodic axis).
    const Vec3 x_b = P.x[ib] + settings_.periodic.image_shift(P.x[ib] - P.x[ia]);
    net_.bonds.push_back(
        make_bond(r.a, r.b, r.params, net_.params[r.params], P.radius[ia], P.radius[ib], P.x[ia], x_b));
    const int face = face_of_direction(P.lattice[ia], P.q[ia].conjugate() * (x_b - P.x[ia]));
    net_.face_a.push_back(std::uint8_t(face));
    particles_.faces[ia] |= std::uint8_t(1u << face);
    particles_.faces[ib] |= std::uint8_t(1u << opposite_face(P.lattice[ia], face));
  }
  net_.pending.clear();
  index_list();
}

void DemSystem::index_list() {
  index_bonds();
  index_cross_pairs();
}

void DemSystem::index_cross_pairs() {
  // Pairs whose second particle lies in a later fixed block than the first: pass 1 leaves their
  // second share in the pair's cross slot and pass 2 sums it, grouped by second particle in pair
  // order. The slots are numbered in that order, so pass 2 reads them in sequence. The shares of
  // the pairs within a block are added by pass 1 directly.
  const std::size_t n = particles_.size();
  block_ = block_size(n);
  cross_offsets_.assign(n + 1, 0);
  cross_slot_.assign(list_.n_pairs(), -1);
  int slots = 0;
  for (std::size_t j = 0; j < n; ++j) {
    for (int e = list_.second_offsets[j]; e < list_.second_offsets[j + 1]; ++e) {
      const int p = list_.second_pairs[e];
      if (list_.first[p] / block_ != std::int64_t(j) / block_) cross_slot_[p] = slots++;
    }
    cross_offsets_[j + 1] = slots;
  }
  // Zero while a pair does not touch (pass 1 keeps it so), so pass 2 adds every slot unchecked.
  cross_force_.assign(std::size_t(slots), Vec3::Zero());
  cross_torque_j_.assign(std::size_t(slots), Vec3::Zero());
}

void DemSystem::index_bonds() {
  const std::size_t n = particles_.size(), nb = net_.bonds.size();
  net_.block_size = block_size(nb);
  // Bonds in the order of the lower index of their particles (stable: ties keep their order), so
  // that the pass's blocks follow the particles' blocks. Bonds are made floe by floe while the
  // particles are sorted by space; in creation order a thread's bonds join particles of every
  // block, which the other thread writes (the drift, pass 2) and reads (pass 2's gather of the
  // bond forces). docs/performance.md, "Bonds in particle order".
  {
    std::vector<std::pair<int, int>> key(nb);
    bool sorted = true;
    for (std::size_t k = 0; k < nb; ++k) {
      key[k] = {std::min(index_of(net_.bonds[k].a), index_of(net_.bonds[k].b)), int(k)};
      sorted = sorted && (k == 0 || key[k - 1].first <= key[k].first);
    }
    if (!sorted) {
      std::sort(key.begin(), key.end());
      std::vector<Bond> bonds(nb);
      std::vector<std::uint8_t> faces(nb);
      for (std::size_t k = 0; k < nb; ++k) {
        bonds[k] = net_.bonds[std::size_t(key[k].second)];
        faces[k] = net_.face_a[std::size_t(key[k].second)];
      }
      net_.bonds.swap(bonds);
      net_.face_a.swap(faces);
    }
  }
  net_.ia.resize(nb);
  net_.ib.resize(nb);
  net_.slot.assign(nb, -1);
  net_.shift.assign(settings_.periodic.any() ? nb : 0, Vec3::Zero());
  net_.dampers.resize(nb);
  net_.forces.assign(nb, BondForces{});
  net_.failure.assign(nb, BondFailure::none);
  net_.pair_bonded.assign(list_.n_pairs(), 0);
  net_.offsets.assign(n + 1, 0);
  for (std::size_t k = 0; k < nb; ++k) {
    net_.ia[k] = index_of(net_.bonds[k].a);
    net_.ib[k] = index_of(net_.bonds[k].b);
    const ParticleStore& P = particles_;
    if (net_.ia[k] >= 0 && net_.ib[k] >= 0)
      net_.dampers[k] =
          bond_dampers(net_.bonds[k], net_.params[net_.bonds[k].params], P.inv_mass[net_.ia[k]],
                       P.inv_mass[net_.ib[k]], P.inv_inertia[net_.ia[k]], P.inv_inertia[net_.ib[k]]);
    if (net_.bonds[k].broken) continue;
    if (!net_.shift.empty())  // the particles were wrapped into the box just now (rebuild)
      net_.shift[k] = settings_.periodic.image_shift(P.x[net_.ib[k]] - P.x[net_.ia[k]]);
    ++net_.offsets[net_.ia[k] + 1];
    ++net_.offsets[net_.ib[k] + 1];
    // The pair's slot in the list (row of the smaller index), so contact skips it while bonded.
    const int lo = std::min(net_.ia[k], net_.ib[k]), hi = std::max(net_.ia[k], net_.ib[k]);
    for (int p = list_.row_start[lo]; p < list_.row_start[lo + 1]; ++p)
      if (list_.second[p] == hi) {
        net_.slot[k] = p;
        net_.pair_bonded[p] = 1;
        break;
      }
  }
  for (std::size_t i = 0; i < n; ++i) net_.offsets[i + 1] += net_.offsets[i];
  net_.entries.assign(std::size_t(net_.offsets[n]), 0);
  std::vector<int> fill(net_.offsets.begin(), net_.offsets.end() - 1);
  for (std::size_t k = 0; k < nb; ++k) {  // bond order within each particle: deterministic
    if (net_.bonds[k].broken) continue;
    net_.entries[fill[net_.ia[k]]++] = int(2 * k);
    net_.entries[fill[net_.ib[k]]++] = int(2 * k + 1);
  }
}

DemSystem::PairHistoryCopy DemSystem::take_pair_history() {
  // The histories of touching pairs, keyed by the particles' persistent ids.
  PairHistoryCopy h;
  for (std::size_t p = 0; p < list_.n_pairs(); ++p) {
    if (pair_touch_[p]) {
      h.keys.emplace_back(pair_key(particles_.id[list_.first[p]], particles_.id[list_.second[p]]), int(p));
    }
  }
  std::sort(h.keys.begin(), h.keys.end());
  h.xi = std::move(pair_xi_);
  h.roll = std::move(pair_roll_);
  h.plastic = std::move(pair_plastic_);
  return h;
}

void DemSystem::rebuild_with(PairHistoryCopy history) {
  const std::size_t n = particles_.size();
  const auto& old = history.keys;
  const std::vector<Vec3>& old_xi = history.xi;
  const std::vector<Vec3>& old_roll = history.roll;

  // 1. Periodic axes: what left the box comes back in at the other face.
  if (settings_.periodic.any()) wrap_periodic();
  // 2. Sort the particles spatially (ids travel with them).
  double r_max = 0.0;
  for (double r : particles_.radius) r_max = std::max(r_max, r);
  const CellGrid grid = CellGrid::fit(particles_.x, 2.0 * r_max + skin_);
  const std::vector<int> order = spatial_order(particles_.x, grid);
  particles_.permute(order);
  if (v_pred_.size() == n) {
    apply_permutation(v_pred_, order);
    apply_permutation(w_pred_, order);
  } else {
    v_pred_ = particles_.v;
    w_pred_ = particles_.w;
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    apply_permutation(wall_hist_[w], order);
    apply_permutation(wall_touch_[w], order);
  }
  if (power_u_.size() == n) {
    apply_permutation(power_u_, order);
    apply_permutation(power_theta_, order);
  }
  if (kick_inv_mass_.size() == n) apply_permutation(kick_inv_mass_, order);

  // 3. Verlet list and history transfer.
  const Periodic* periodic = settings_.periodic.any() ? &settings_.periodic : nullptr;
  const bool any_rigid =
      std::find(particles_.rigid.begin(), particles_.rigid.end(), 1) != particles_.rigid.end();
  const std::vector<int> groups = any_rigid ? body_groups() : std::vector<int>{};
  // The sort's grid: positions unchanged. Spheres of one rigid floe make no pairs.
  list_.build(particles_.x, particles_.radius, skin_, &grid, any_rigid ? &groups : nullptr, periodic);
  const std::size_t n_pairs = list_.n_pairs();
  pair_xi_.assign(n_pairs, Vec3::Zero());
  if (rolling_) pair_roll_.assign(n_pairs, Vec3::Zero());
  if (crushing_) pair_plastic_.assign(n_pairs, kFreshContact);
  pair_touch_.assign(n_pairs, 0);
  if (!old.empty()) {
    parallel_region(std::int64_t(n_pairs) > kParallelMin, [&] {
#pragma omp for schedule(static)
      for (std::int64_t p = 0; p < std::int64_t(n_pairs); ++p) {
        const std::uint64_t key = pair_key(particles_.id[list_.first[p]], particles_.id[list_.second[p]]);
        auto it = std::lower_bound(old.begin(), old.end(), std::make_pair(key, -1));
        if (it != old.end() && it->first == key) {
          pair_xi_[p] = old_xi[it->second];
          if (rolling_ && !old_roll.empty()) pair_roll_[p] = old_roll[it->second];
          if (crushing_) pair_plastic_[p] = history.plastic[it->second];
          pair_touch_[p] = 1;
        }
      }
    });
  }
  x_ref_ = particles_.x;
  wall_ref_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) wall_ref_[w] = walls_[w].point;
  // Walls a particle can reach before the next rebuild: distance < R + skin now (it moves less
  // than skin/2 before the list is rebuilt).
  near_walls_.assign(n, 0);
  const int n_masked = int(std::min<std::size_t>(walls_.size(), 64));
  for (std::size_t i = 0; i < n; ++i)
    for (int w = 0; w < n_masked; ++w)
      if (walls_[w].distance(particles_.x[i]) < particles_.radius[i] + skin_)
        near_walls_[i] |= std::uint64_t(1) << w;

  ParticleId id_max = -1;
  for (ParticleId id : particles_.id) id_max = std::max(id_max, id);
  index_of_id_.assign(std::size_t(id_max + 1), -1);
  for (std::size_t i = 0; i < n; ++i) index_of_id_[particles_.id[i]] = int(i);
  index_list();
  ++rebuilds_;
}

void DemSystem::remove_particles(const std::vector<std::uint8_t>& remove, double carried) {
  const std::size_t n = particles_.size();
  if (remove.size() != n) throw std::invalid_argument("remove_particles: one flag per particle expected");
  std::vector<int> keep;
  keep.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (!remove[i]) keep.push_back(int(i));
  if (keep.size() == n) {
    rebuild_with(take_pair_history());
    return;
  }
  auto contact_springs = [this] {
    return std::visit([this](const auto& law) { return elastic_energy_with(law); }, law_);
  };
  const double springs_before = contact_springs();
  PairHistoryCopy history = take_pair_history();
  // What leaves carries its energy out: booked as (negative) external work, so the balance holds.
  for (std::size_t i = 0; i < n; ++i)
    if (remove[i]) external_work_ -= particle_energy(i);
  // Bonds with a removed end go (they did not break).
  std::vector<Bond> bonds;
  std::vector<std::uint8_t> faces;
  std::int64_t broken = 0;
  for (std::size_t k = 0; k < net_.bonds.size(); ++k) {
    if (remove[net_.ia[k]] || remove[net_.ib[k]]) {
      external_work_ -= bond_energy(net_.bonds[k]);
      if (!net_.bonds[k].broken)
        clear_bond_faces(k, !remove[net_.ia[k]], !remove[net_.ib[k]]);  // the survivor's face
      continue;
    }
    bonds.push_back(net_.bonds[k]);
    faces.push_back(net_.face_a[k]);
    broken += net_.bonds[k].broken ? 1 : 0;
  }
  net_.bonds.swap(bonds);
  net_.face_a.swap(faces);
  net_.broken = broken;
  particles_.permute(keep);
  apply_permutation(v_pred_, keep);
  apply_permutation(w_pred_, keep);
  if (kick_inv_mass_.size() == n) apply_permutation(kick_inv_mass_, keep);
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    apply_permutation(wall_hist_[w], keep);
    apply_permutation(wall_touch_[w], keep);
  }
  rebuild_with(std::move(history));  // the power-iteration vectors restart: the size changed
  if (!bodies_.empty()) remake_bodies();
  // The springs of the contacts that went with them (the others keep their histories and positions).
  external_work_ -= springs_before - contact_springs() + carried;
}

std::vector<std::array<int, 2>> DemSystem::touching(const std::vector<std::uint8_t>& mark) const {
  std::vector<std::array<int, 2>> out;
  const ParticleStore& P = particles_;
  auto add = [&](int i, int j) {
    if (mark[std::size_t(i)]) out.push_back({i, j});
    if (mark[std::size_t(j)]) out.push_back({j, i});
  };
  for (std::size_t p = 0; p < list_.n_pairs(); ++p) {
    const int i = list_.first[p], j = list_.second[p];
    if (!pair_touch_[p] || !(mark[std::size_t(i)] || mark[std::size_t(j)])) continue;
    const Vec3 x_j = list_.shift.empty() ? P.x[j] : Vec3(P.x[j] + list_.shift[p]);
    if ((x_j - P.x[i]).norm() < P.radius[i] + P.radius[j]) add(i, j);
  }
  for (std::size_t k = 0; k < net_.bonds.size(); ++k)
    if (!net_.bonds[k].broken) add(net_.ia[k], net_.ib[k]);
  return out;
}

void DemSystem::insert(const std::vector<SphereInit>& spheres, const std::vector<BondRequest>& bonds) {
  for (const SphereInit& s : spheres) {
    if (s.material < 0 || s.material >= int(materials_.size()) || materials_[s.material].rigid)
      throw std::invalid_argument("inserted particle with an unknown or rigid material");
    particles_.add(s);
    v_pred_.push_back(s.velocity);
    w_pred_.push_back(s.angular_velocity);
    if (!kick_inv_mass_.empty()) kick_inv_mass_.push_back(particles_.inv_mass.back());
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      wall_hist_[w].push_back(ContactHistory{});
      wall_touch_[w].push_back(0);
    }
  }
  update_rolling();
  rebuild();
  make_bodies();
  for (const SphereInit& s : spheres) external_work_ += particle_energy(std::size_t(index_of(s.id)));
  net_.pending = bonds;
  make_pending_bonds();
}

double DemSystem::particle_energy(std::size_t i) const {
  const ParticleStore& P = particles_;
  if (P.inv_mass[i] == 0.0) return 0.0;
  double e = 0.5 * P.v[i].squaredNorm() / P.inv_mass[i] - settings_.gravity.dot(P.x[i]) / P.inv_mass[i] +
             buoyancy_potential(settings_.water, P.lattice[i], P.radius[i], P.x[i].z());
  if (P.inv_inertia[i] > 0.0) e += 0.5 * P.w[i].squaredNorm() / P.inv_inertia[i];
  return e;
}

int DemSystem::index_of(ParticleId id) const {
  if (id < 0 || id >= ParticleId(index_of_id_.size())) return -1;
  return index_of_id_[id];
}

void DemSystem::step() {
  const double dt = settings_.dt;
  if (!(dt > 0.0)) throw std::logic_error("DemSystem::step: time step not set");
  // Opening half kick and drift, fused with the neighbour-list displacement check: rebuild when
  // some particle has moved more than half the skin since the last build.
  ParticleStore& P = particles_;
  const std::int64_t n = std::int64_t(P.size());
  const double h = 0.5 * dt;
  const double limit2 = 0.25 * skin_ * skin_;
  const double* inv_m = kick_inverse_mass();
  const DriftArrays arrays{components(P.x),      components(P.v),     components(P.w),
                           components(P.q),      components(v_pred_), components(w_pred_),
                           components(P.f),      components(P.t),     inv_m,
                           P.inv_inertia.data(), components(x_ref_)};
  // The force passes' blocks, split evenly: drifting each thread's blocks of the last pass 2 (whose
  // v, w, f and t it wrote) measured no faster on the 4-layer study scene (docs/performance.md).
  const std::int64_t block = block_;
  const std::int64_t blocks = (n + block - 1) / block;
  int need = 0;
  parallel_region(n > kParallelMin, [&] {
    // Each thread's flag, then one atomic OR (an orphaned `omp for` cannot reduce into `need`:
    // clang requires a reduction variable it can see to be shared).
    int mine = 0;
#pragma omp for schedule(static) nowait
    for (std::int64_t b = 0; b < blocks; ++b)
      mine |= kick_drift(arrays, b * block, std::min(n, (b + 1) * block), dt, limit2);
    if (mine) {
#pragma omp atomic
      need |= mine;
    }
  });
  if (!bodies_.empty() && open_bodies(dt, limit2)) need = 1;
  if (move_walls(time() + dt, limit2)) need = 1;
  if (need) rebuild();
  if (!external_) {
    compute_forces(h, dt);  // forces at t + dt, then the closing half kick
  } else {
    compute_forces(0.0, dt);
    external_->add_forces(P, v_pred_, w_pred_, P.f, P.t, dt);
    const double* inv_mk = kick_inverse_mass();
    parallel_region(n > kParallelMin, [&] {
#pragma omp for schedule(static)
      for (std::int64_t b = 0; b < blocks; ++b) {  // by blocks: each thread kicks the rows it computed
        const std::int64_t i_end = std::min(n, (b + 1) * block);
        for (std::int64_t i = b * block; i < i_end; ++i) {
          P.v[i] += (h * inv_mk[i]) * P.f[i];
          P.w[i] += (h * P.inv_inertia[i]) * P.t[i];
        }
      }
    });
  }
  if (!bodies_.empty()) close_bodies(h);
  drive_walls(dt);
  ++step_;
}

Vec3 DemSystem::driven_wall_force(std::size_t w) const {
  const std::size_t n_walls = walls_.size();
  Vec3 f = Vec3::Zero();
  if (block_wall_force_.empty()) return f;
  for (std::size_t b = 0; b < block_wall_force_.size() / n_walls; ++b)
    f += block_wall_force_[b * n_walls + w];
  return f;
}

void DemSystem::drive_walls(double dt) {
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    Wall& wall = walls_[w];
    if (!wall.driven()) continue;
    const Vec3 on_particles = driven_wall_force(w);
    // The pass booked the plate's work as F(t + dt)·u·dt with u its force-time velocity; velocity
    // Verlet's particles take ½(F(t) + F(t + dt))·Δx from it, Δx = s·e·dt its drift over the step.
    // The difference is first order in dt once the plate's speed changes, so it is booked here.
    external_work_ += (0.5 * (wall.force + on_particles).dot(wall.direction) * wall.speed -
                       on_particles.dot(wall.velocity)) *
                      dt;
    wall.force = on_particles;
    if (wall.far_field()) {  // s = |v| + (F̄ − F_p·e)/Z, F̄ low-passed over τ (wall.h)
      const double push = on_particles.dot(wall.direction);
      wall.far_force += (dt / wall.relaxation) * (push - wall.far_force);
      wall.speed = wall.speed_max + (wall.far_force - push) / wall.impedance;
      wall.velocity = wall.speed * wall.direction;
      continue;
    }
    const double a = (wall.drive_force - on_particles.dot(wall.direction)) / wall.mass;
    wall.speed = std::clamp(wall.speed + dt * a, -wall.speed_max, wall.speed_max);
    wall.velocity = force_time_velocity(wall, a, dt);
  }
}

void DemSystem::set_far_field_impedances() {
  const ParticleStore& P = particles_;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    Wall& wall = walls_[w];
    if (!wall.far_field()) continue;
    // The plane between the first and the second row of spheres behind the plate: the nearest
    // sphere's distance plus its radius (the rows of a lattice are 2R apart).
    double near = std::numeric_limits<double>::infinity(), plane = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const double d = wall.distance(P.x[i]);
      if (d < near) near = d, plane = d + P.radius[i];
    }
    // Each chain of masses m joined by springs k crossing it carries long waves along e with
    // impedance √(k·m) (a dashpot √(k·m) at its end absorbs them) at c = L₀·√(k/m); a bond at an
    // angle θ to e stiffens the chain along e by k_n·cos²θ. τ = far_length/c, c weighted by Z:
    // Σ Z_k·c_k = Σ k_n·L₀·cos²θ.
    double z = 0.0, zc = 0.0;
    for (std::size_t k = 0; k < net_.bonds.size(); ++k) {
      const Bond& b = net_.bonds[k];
      if (b.broken) continue;
      const int ia = net_.ia[k], ib = net_.ib[k];
      const Vec3 xa = P.x[std::size_t(ia)], xb = bond_x_b(k);
      if ((wall.distance(xa) - plane) * (wall.distance(xb) - plane) >= 0.0) continue;
      const double cos_t = std::abs((xb - xa).normalized().dot(wall.direction));
      const double inv_m = std::sqrt(P.inv_mass[std::size_t(ia)] * P.inv_mass[std::size_t(ib)]);
      if (!(inv_m > 0.0)) continue;
      z += cos_t * std::sqrt(b.k_n / inv_m);
      zc += b.k_n * b.length0 * cos_t * cos_t;
    }
    if (!(z > 0.0)) {
      throw std::invalid_argument("wall." + std::to_string(w) +
                                  ".far_field: no intact bond crosses the row behind the plate; a far-field "
                                  "wall backs a bonded sheet (it stands for the sheet's continuation)");
    }
    wall.impedance = z;
    wall.relaxation = wall.far_length / (zc / z);
  }
}

bool DemSystem::move_walls(double t, double limit2) {
  // A moving wall closes on a sphere by as much as the sphere on it: rebuild when either has gone
  // half the skin since the last rebuild (together at most the skin the wall mask was built with).
  bool need = wall_ref_.size() != walls_.size();
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    Wall& wall = walls_[w];
    if (!wall.moving()) continue;
    if (wall.driven()) {
      wall.point += (wall.speed * (t - time())) * wall.direction;  // at its half-step speed
    } else {
      wall.point = wall.origin + wall.velocity * t;
    }
    if (!need && (wall.point - wall_ref_[w]).squaredNorm() > limit2) need = true;
  }
  return need;
}

double DemSystem::time() const { return time_origin_ + double(step_ - step_origin_) * settings_.dt; }

std::int64_t DemSystem::n_contacts() const {
  std::int64_t c = 0;
  for (std::uint8_t t : pair_touch_) c += t;
  for (const auto& wt : wall_touch_)
    for (std::uint8_t t : wt) c += t;
  return c;
}

double DemSystem::max_speed() const {
  double m = 0.0;
  for (const Vec3& v : particles_.v) m = std::max(m, v.norm());
  return m;
}

template <class Law>
double DemSystem::elastic_energy_with(const Law& law) const {
  const ParticleStore& P = particles_;
  double e = 0.0;
  auto spring_energy = [&](const PairParams& pp, double overlap, double r_star, const ContactHistory& h,
                           double lever) {
    // With crushing the normal spring holds the elastic overlap δ − δ_p (contact_kernel.h).
    const double elastic = pp.crushing() && h.plastic > 0.0 ? std::max(0.0, overlap - h.plastic) : overlap;
    const NormalElastic el = law.normal(pp.e_star, pp.g_star, r_star, elastic);
    double s = el.energy + 0.5 * el.tangential_stiffness * h.xi.squaredNorm();
    if (has_rolling(pp, lever)) {
      const double kr = rolling_lever(pp, r_star, lever).stiffness(el.normal_stiffness);
      if (kr > 0.0) s += 0.5 * h.rolling.squaredNorm() / kr;
    }
    return s;
  };
  for (std::size_t p = 0; p < list_.n_pairs(); ++p) {
    if (!pair_touch_[p]) continue;
    const int i = list_.first[p], j = list_.second[p];
    const double r_sum = P.radius[i] + P.radius[j];
    const Vec3 x_j = list_.shift.empty() ? P.x[j] : Vec3(P.x[j] + list_.shift[p]);
    const double overlap = r_sum - (x_j - P.x[i]).norm();
    if (overlap <= 0.0) continue;
    const ContactHistory hist{pair_xi_[p], rolling_ ? pair_roll_[p] : Vec3::Zero(),
                              crushing_ ? pair_plastic_[p] : kFreshContact};
    const PairParams& pp = pairs_(P.material[i], P.material[j]);
    e += spring_energy(pp, overlap, P.radius[i] * P.radius[j] / r_sum, hist,
                       cell_rolling_lever(pp, P, std::size_t(i), std::size_t(j)));
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!wall_touch_[w][i]) continue;
      const double overlap = P.radius[i] - walls_[w].distance(P.x[i]);
      if (overlap <= 0.0) continue;
      const PairParams& pp = pairs_(P.material[i], walls_[w].material);
      e += spring_energy(pp, overlap, P.radius[i], wall_hist_[w][i], cell_rolling_lever(pp, P, i));
    }
  }
  return e;
}

EnergyReport DemSystem::energy() const {
  const ParticleStore& P = particles_;
  EnergyReport r;
  for (const RigidBody& b : bodies_) {  // their spheres' kinetic energies sum to these two
    r.kinetic += b.kinetic_translational();
    r.rotational += b.kinetic_rotational();
  }
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool own_motion = !P.rigid[i];  // a rigid floe's sphere moves with its body (above)
    if (P.inv_mass[i] > 0.0) {
      if (own_motion) r.kinetic += 0.5 * P.v[i].squaredNorm() / P.inv_mass[i];
      r.potential -= settings_.gravity.dot(P.x[i]) / P.inv_mass[i];
      r.potential += buoyancy_potential(settings_.water, P.lattice[i], P.radius[i], P.x[i].z());
    }
    if (own_motion && P.inv_inertia[i] > 0.0) r.rotational += 0.5 * P.w[i].squaredNorm() / P.inv_inertia[i];
  }
  r.elastic = std::visit([this](const auto& law) { return elastic_energy_with(law); }, law_);
  for (const Bond& b : net_.bonds) r.elastic += bond_energy(b);
  r.dissipated = dissipated_;
  r.crushing = crushed_;
  r.fracture = fracture_;
  r.water_work = water_work_;
  r.external_work = external_work_;
  if (external_) {
    r.elastic += external_->elastic_energy();
    r.dissipated += external_->dissipated();
    r.crushing += external_->crushed();
  }
  r.residual = r.mechanical() + r.dissipated - r.water_work - r.external_work - initial_total_;
  return r;
}

}  // namespace brash::dem
