// The force passes of a step (see dem_system.h, compute_forces): pass 1 over the pairs of the
// neighbour list, the bond pass, and pass 2, the gather with walls, gravity, water and the closing
// half kick. Each pass runs over fixed blocks of particles (or bonds) that fix every sum's order,
// so no result depends on the thread count; the threads share the blocks by their measured times
// (block_schedule.h).
#include <algorithm>
#include <cmath>

#include "brash/dem/bond_batch.h"
#include "brash/dem/cell_shape.h"
#include "brash/dem/contact_batch.h"
#include "brash/dem/dem_system.h"
#include "brash/dem/parallel.h"

namespace brash::dem {
namespace {

double sum_in_order(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

constexpr int kAhead = 16;     // pairs ahead that the pair pass prefetches
constexpr int kBondAhead = 8;  // bonds ahead that the bond pass prefetches

}  // namespace

// One compute_forces call's sizes and settings, the same for every block.
struct DemSystem::ForceStep {
  std::int64_t n = 0, n_pairs = 0, block = 0, blocks = 0;  // particles, pairs, rows per block, blocks
  std::int64_t n_bonds = 0, bond_block = 0;                // bonds, bonds per block
  bool any_bonded = false;  // some pair of the list is joined by an intact bond
  bool added_mass = false;  // the water's added mass changes the kick's mass
  double dt = 0.0, kick_h = 0.0, increment_dt = 0.0;
};

void DemSystem::compute_forces(double kick_h, double increment_dt) {
  std::visit(
      [this, kick_h, increment_dt](const auto& law) { compute_forces_with(law, kick_h, increment_dt); },
      law_);
  record_breaks(time() + increment_dt);
}

void DemSystem::clear_bond_faces(std::size_t k, bool on_a, bool on_b) {
  if (on_a) particles_.faces[net_.ia[k]] &= std::uint8_t(~(1u << net_.face_a[k]));
  if (on_b)
    particles_.faces[net_.ib[k]] &=
        std::uint8_t(~(1u << opposite_face(particles_.lattice[net_.ib[k]], net_.face_a[k])));
}

double DemSystem::released_overlap(int slot) const {
  // A pair a bond held at an overlap was closed through the bond (its crushing was the bond's): its
  // contact starts free of stress, δ_p = δ, not on the crushing cap (which would create energy).
  const int i = list_.first[std::size_t(slot)], j = list_.second[std::size_t(slot)];
  const Vec3 x_j =
      list_.shift.empty() ? particles_.x[j] : Vec3(particles_.x[j] + list_.shift[std::size_t(slot)]);
  const double overlap = particles_.radius[i] + particles_.radius[j] - (x_j - particles_.x[i]).norm();
  return overlap > 0.0 ? overlap : kFreshContact;
}

void DemSystem::record_breaks(double time) {
  // In bond order, after the parallel pass, visiting only the blocks where bonds failed: the events
  // and the faces do not depend on threads.
  for (std::size_t b = 0; b < net_.block_breaks.size(); ++b) {
    if (net_.block_breaks[b] == 0) continue;
    const std::size_t k_end = std::min(net_.bonds.size(), (b + 1) * std::size_t(net_.block_size));
    for (std::size_t k = b * net_.block_size; k < k_end; ++k) {
      if (net_.failure[k] == BondFailure::none) continue;
      const int ia = net_.ia[k];
      net_.events.push_back(BondEvent{time, 0.5 * (particles_.x[ia] + bond_x_b(k)), net_.failure[k],
                                      net_.bonds[k].a, net_.bonds[k].b});
      if (const int slot = net_.slot[k]; slot >= 0) {
        net_.pair_bonded[slot] = 0;
        if (crushing_) pair_plastic_[slot] = released_overlap(slot);
      }
      clear_bond_faces(k, true, true);
      net_.failure[k] = BondFailure::none;
      ++net_.broken;
      ++net_.broken_total;
    }
  }
}

template <class Law>
void DemSystem::compute_forces_with(const Law& law, double kick_h, double increment_dt) {
  ForceStep s;
  s.n = std::int64_t(particles_.size());
  s.n_pairs = std::int64_t(list_.n_pairs());
  s.block = block_;  // rows per fixed block (index_cross_pairs)
  s.blocks = (s.n + s.block - 1) / s.block;
  s.n_bonds = std::int64_t(net_.bonds.size());
  s.bond_block = net_.block_size;  // bonds per fixed block (index_bonds)
  const std::int64_t bond_blocks = (s.n_bonds + s.bond_block - 1) / s.bond_block;
  s.any_bonded = !net_.pair_bonded.empty() && s.n_bonds > net_.broken;
  s.added_mass = kick_inv_mass_.size() == particles_.size();
  s.dt = settings_.dt;
  s.kick_h = kick_h;
  s.increment_dt = increment_dt;
  block_sum_.assign(std::size_t(2 * s.blocks), 0.0);
  block_water_.assign(std::size_t(s.blocks), 0.0);
  block_ext_.assign(std::size_t(s.blocks), 0.0);
  if (std::any_of(walls_.begin(), walls_.end(), [](const Wall& w) { return w.driven(); })) {
    block_wall_force_.assign(std::size_t(s.blocks) * walls_.size(), Vec3::Zero());
  } else {
    block_wall_force_.clear();
  }
  bond_block_.assign(std::size_t(bond_blocks), 0.0);
  block_crush_.assign(std::size_t(2 * s.blocks), 0.0);
  bond_crush_.assign(std::size_t(bond_blocks), 0.0);
  bond_fracture_.assign(std::size_t(bond_blocks), 0.0);
  net_.block_breaks.assign(std::size_t(bond_blocks), 0);
  double applied_work = 0.0;

  // Each pass's blocks shared by their measured times (block_schedule.h): no result depends on it.
  const bool worth = s.n + s.n_pairs + s.n_bonds > kParallelMin;
  const int team = region_threads(worth);
  pair_schedule_.plan(s.blocks, team);
  bond_schedule_.plan(bond_blocks, team);
  gather_schedule_.plan(s.blocks, team);
  parallel_region(worth, [&] {
    // The thread's contacts and bonds gathered for the SIMD kernels (contact_batch.h,
    // bond_batch.h); one per thread for the process, not allocated per step (compute_forces does
    // not nest).
    static thread_local ContactBatch B;
    static thread_local BondBatch BB;
    // Pass 1. No barrier after it: the bond pass neither reads what it writes (f, t, the pairs'
    // slots and histories) nor writes what it reads; the bond pass's barrier ends both.
    const std::pair<std::int64_t, std::int64_t> pair_blocks = pair_schedule_.range();
    for (std::int64_t b = pair_blocks.first; b < pair_blocks.second; ++b) {
      const double started = pair_schedule_.start();
      pair_block(law, s, b, B);
      pair_schedule_.finish(b, started);
    }
    const std::pair<std::int64_t, std::int64_t> own_bond_blocks = bond_schedule_.range();
    for (std::int64_t b = own_bond_blocks.first; b < own_bond_blocks.second; ++b) {
      const double started = bond_schedule_.start();
      bond_block(s, b, BB);
      bond_schedule_.finish(b, started);
    }
#pragma omp barrier
    if (!applied_.empty()) {  // the same for every thread: all or none meet the single's barrier
#pragma omp single
      for (const auto& [id, force] : applied_) {
        const int i = index_of(id);
        if (i < 0) continue;
        particles_.f[i] += force;
        applied_work += force.dot(v_pred_[i]) * increment_dt;
      }
    }
    // Pass 2. The region's end is its barrier.
    const std::pair<std::int64_t, std::int64_t> gather_blocks = gather_schedule_.range();
    for (std::int64_t b = gather_blocks.first; b < gather_blocks.second; ++b) {
      const double started = gather_schedule_.start();
      gather_block(law, s, b, B);
      gather_schedule_.finish(b, started);
    }
  });
  dissipated_ += sum_in_order(block_sum_) + sum_in_order(bond_block_);
  crushed_ += sum_in_order(block_crush_) + sum_in_order(bond_crush_);
  fracture_ += sum_in_order(bond_fracture_);
  water_work_ += sum_in_order(block_water_);
  external_work_ += sum_in_order(block_ext_) + applied_work;
}

// Pass 1, over the rows of block b of the list: each pair's force is computed once; the first
// particle sums its row in order at once, the second particle's share goes to the pair's slot.
template <class Law>
void DemSystem::pair_block(const Law& law, const ForceStep& s, std::int64_t b, ContactBatch& B) {
  ParticleStore& P = particles_;
  const std::int64_t n = s.n, n_pairs = s.n_pairs, block = s.block;
  const bool any_bonded = s.any_bonded;
  const double dt = s.dt;
  double diss = 0.0, crush = 0.0;
  const std::int64_t i_end = std::min(n, (b + 1) * block);
  // The block's second shares of its own pairs accumulate in f and t as the rows go (in pair
  // order); those of pairs reaching into later blocks wait in the pair's slot for pass 2.
  for (std::int64_t i = b * block; i < i_end; ++i) {
    P.f[i].setZero();
    P.t[i].setZero();
  }
  // The arrays' addresses in locals: a one-byte store (pair_touch_) may alias anything, and the
  // compiler would reload every vector's address from the system after each.
  const int* const row_start = list_.row_start.data();
  const int* const second = list_.second.data();
  const Vec3* const x = P.x.data();
  const double* const radius = P.radius.data();
  const double* const inv_mass = P.inv_mass.data();
  const int* const material = P.material.data();
  const Vec3* const vp = v_pred_.data();
  const Vec3* const wp = w_pred_.data();
  const Vec3* const vh = P.v.data();  // the half-step velocities: vp − vh is the half kick
  const Vec3* const wh = P.w.data();
  const Vec3* const shift = list_.shift.empty() ? nullptr : list_.shift.data();  // periodic images
  std::uint8_t* const touch = pair_touch_.data();
  const std::uint8_t* const bonded = net_.pair_bonded.data();
  Vec3* const xi = pair_xi_.data();
  Vec3* const roll = pair_roll_.data();
  double* const plastic = pair_plastic_.data();
  const bool crushing = crushing_;
  const int* const cross_slot = cross_slot_.data();
  Vec3* const cross_force = cross_force_.data();
  Vec3* const cross_torque = cross_torque_j_.data();
  Vec3* const f = P.f.data();
  Vec3* const t = P.t.data();
  const bool rolling = rolling_;
  const PairParams* const pair_table = &pairs_(0, 0);  // row-major, n_materials × n_materials
  const int n_materials = pairs_.n_materials();
  // Contacts are gathered into the thread's batch in pair order, computed together, and their
  // results added in that order: the first particle's row sum, then its own f and t.
  B.size = 0;
  B.crushing = crushing;
  std::int64_t row = -1;
  Vec3 Fi = Vec3::Zero(), Ti = Vec3::Zero();
  auto flush = [&] {
    pair_geometry(B);
    batch_contact_forces(law, B, dt);
    for (int c = 0; c < B.size; ++c) {
      const int p = B.tag[c], i = B.tag_i[c], j = B.tag_j[c];
      ContactResult res = B.result(c);
      xi[p] = B.history(c);
      if (crushing) {
        plastic[p] = B.plastic[c];
        crush += res.crushed;
      }
      if (rolling) {
        const PairParams& pp = pairs_(P.material[i], P.material[j]);
        ContactBody body;
        body.r_star = B.r_star[c];
        body.rolling_lever = cell_rolling_lever(pp, P, std::size_t(i), std::size_t(j));
        if (has_rolling(pp, body.rolling_lever)) {
          const double li = B.lever_i[c], lj = B.lever_j[c];
          const double ri =
              P.inv_inertia[i] > 0.0 ? 1.0 / (1.0 / P.inv_inertia[i] + li * li / P.inv_mass[i]) : 0.0;
          const double rj =
              P.inv_inertia[j] > 0.0 ? 1.0 / (1.0 / P.inv_inertia[j] + lj * lj / P.inv_mass[j]) : 0.0;
          body.rolling_inertia = (ri + rj) > 0.0 ? 1.0 / (ri + rj) : 0.0;
          add_rolling_resistance(pp, B.normal(c), B.w_i(c), B.w_j(c), body, B.sn[c], dt, roll[p], res,
                                 wp[i] - wh[i], wp[j] - wh[j]);
        }
      }
      if (i != row) {
        if (row >= 0) {
          f[row] += Fi;
          t[row] += Ti;
        }
        row = i;
        Fi.setZero();
        Ti.setZero();
      }
      if (j < i_end) {
        f[j] -= res.force_i;
        t[j] += res.torque_j;
      } else {
        const int e = cross_slot[p];
        cross_force[e] = res.force_i;
        cross_torque[e] = res.torque_j;
      }
      Fi += res.force_i;
      Ti += res.torque_i;
      diss += res.dissipated;
    }
    B.size = 0;
  };
  for (std::int64_t i = b * block; i < i_end; ++i) {
    const Vec3 x_i = x[i];
    const double r_i = radius[i], inv_m_i = inv_mass[i];
    for (int p = row_start[i]; p < row_start[i + 1]; ++p) {
      const int j = second[p];
      // The second particle of the pair kAhead on: with the column order it is often a slab
      // (hundreds of particles) ahead, a stream the hardware prefetchers do not all follow
      // (docs/performance.md, "Prefetching the pair pass").
      if (p + kAhead < n_pairs) {
        const int jf = second[p + kAhead];
        __builtin_prefetch(&x[jf]);
        __builtin_prefetch(&vp[jf]);
        __builtin_prefetch(&wp[jf]);
        __builtin_prefetch(&vh[jf]);
        __builtin_prefetch(&wh[jf]);
        __builtin_prefetch(&radius[jf]);
      }
      const double r_sum = r_i + radius[j];
      const Vec3 x_j = shift ? Vec3(x[j] + shift[p]) : x[j];
      const double dist2 = (x_j - x_i).squaredNorm();
      const double inv_sum = inv_m_i + inv_mass[j];
      if (dist2 >= r_sum * r_sum || inv_sum == 0.0 || dist2 == 0.0 || (any_bonded && bonded[p])) {
        if (touch[p]) {  // contact ended: history reset, no share for pass 2
          touch[p] = 0;
          xi[p].setZero();
          if (rolling) roll[p].setZero();
          if (crushing) plastic[p] = kFreshContact;
          if (const int e = cross_slot[p]; e >= 0) {
            cross_force[e].setZero();
            cross_torque[e].setZero();
          }
        }
        continue;
      }
      touch[p] = 1;
      if (B.full()) flush();
      // The crushing cap's face: the smaller of the two cells' base areas (cell_shape.h).
      const double face = crushing ? crushing_face(P, std::size_t(i), j) : 0.0;
      // The half kick at the contact point, on pair_geometry's normal and levers.
      const double dist = std::sqrt(dist2), half_overlap = 0.5 * (r_sum - dist);
      const Vec3 kick = contact_point_kick((x_j - x_i) / dist, r_i - half_overlap, radius[j] - half_overlap,
                                           vp[i] - vh[i], wp[i] - wh[i], vp[j] - vh[j], wp[j] - wh[j]);
      B.push_pair(p, int(i), j, x_i, x_j, r_i, radius[j], inv_m_i, inv_mass[j], vp[i], wp[i], vp[j], wp[j],
                  xi[p], pair_table[material[i] * n_materials + material[j]], crushing ? plastic[p] : 0.0,
                  face, kick);
    }
  }
  flush();
  if (row >= 0) {
    P.f[row] += Fi;
    P.t[row] += Ti;
  }
  block_sum_[b] = diss;
  block_crush_[b] = crush;
}

// The bonds of block b, each computed once into its slot (docs/design/PHYSICS.md §1.2): in SIMD batches
// (bond_batch.h), update_bond one by one where the batch leaves a bond to it and at start-up (dt = 0).
void DemSystem::bond_block(const ForceStep& s, std::int64_t b, BondBatch& BB) {
  ParticleStore& P = particles_;
  const std::int64_t n_bonds = s.n_bonds, bond_block = s.bond_block;
  const double increment_dt = s.increment_dt;
  double diss = 0.0, crush = 0.0, fracture = 0.0;
  int breaks = 0;
  const std::int64_t k_end = std::min(n_bonds, (b + 1) * bond_block);
  auto kinematics = [&](std::int64_t k) {
    const int ia = net_.ia[k], ib = net_.ib[k];
    return BondKinematics{P.x[ia],           bond_x_b(std::size_t(k)),
                          P.v[ia],           P.w[ia],
                          P.v[ib],           P.w[ib],
                          v_pred_[ia],       w_pred_[ia],
                          v_pred_[ib],       w_pred_[ib],
                          P.inv_mass[ia],    P.inv_mass[ib],
                          P.inv_inertia[ia], P.inv_inertia[ib]};
  };
  auto one_by_one = [&](std::int64_t k) {
    Bond& bond = net_.bonds[k];
    const BondResult r = update_bond(bond, net_.params[bond.params], net_.constants[bond.params],
                                     net_.dampers[k], kinematics(k), increment_dt);
    net_.forces[k] = r.forces;
    diss += r.dissipated;
    crush += r.crushed;
    fracture += r.softened + r.released;
    if (r.failure != BondFailure::none) {
      net_.failure[k] = r.failure;
      ++breaks;
    }
  };
  auto flush = [&] {
    batch_bond_updates(BB,
                       BondParticles{P.x.data(), P.v.data(), P.w.data(), v_pred_.data(), w_pred_.data(),
                                     net_.shift.empty() ? nullptr : net_.shift.data()},
                       increment_dt);
    for (int c = 0; c < BB.size; ++c) {
      const int k = BB.tag[c];
      if (BB.scalar[c]) {
        one_by_one(k);
        continue;
      }
      BB.store(c, net_.bonds[k]);
      const BondResult r = BB.result(c);
      net_.forces[k] = r.forces;
      diss += r.dissipated;
    }
    BB.size = 0;
  };
  BB.size = 0;
  for (std::int64_t k = b * bond_block; k < k_end; ++k) {
    // The bond kBondAhead on (200 B, four or five cache lines): the loop reads a bond's
    // lines for the first time at its `broken` flag, which took a fifth of the pass's samples.
    if (k + kBondAhead < n_bonds) {
      const char* ahead = reinterpret_cast<const char*>(&net_.bonds[k + kBondAhead]);
      for (std::size_t o = 0; o < sizeof(Bond); o += 64) __builtin_prefetch(ahead + o);
      __builtin_prefetch(ahead + sizeof(Bond) - 1);
    }
    const Bond& bond = net_.bonds[k];
    if (bond.broken) continue;  // its forces stay zero from the step it broke (update_bond)
    // The batch has neither plastic shortening nor damage: those bonds one by one.
    if (!(increment_dt > 0.0) || bond.plastic != 0.0 || bond.damage > 0.0) {
      one_by_one(k);
      continue;
    }
    if (BB.full()) flush();
    BB.push(int(k), bond, net_.params[bond.params], net_.constants[bond.params], net_.dampers[k], net_.ia[k],
            net_.ib[k], increment_dt);
  }
  flush();
  bond_block_[b] = diss;
  bond_crush_[b] = crush;
  bond_fracture_[b] = fracture;
  net_.block_breaks[b] = breaks;
}

// Pass 2 over block b: each particle adds, in pair order, the pairs where it is second, then walls
// and gravity; then the closing half kick. Every sum has a fixed order: same bits at any thread count.
// Velocities at the force time t (v_pred_, w_pred_): the half-step velocities of the kick plus half
// a step of the previous forces. Damping and the tangential spring then see v(t) to O(dt²) instead
// of v(t − dt/2) (the clipped-restitution mapping assumes the exact velocity; with v(t − dt/2) it is
// off by O(dt/t_c)). They are filled by the opening kick of step().
template <class Law>
void DemSystem::gather_block(const Law& law, const ForceStep& s, std::int64_t b, ContactBatch& B) {
  ParticleStore& P = particles_;
  const std::int64_t n = s.n, block = s.block, blocks = s.blocks;
  const bool added_mass = s.added_mass;
  const double dt = s.dt, kick_h = s.kick_h, increment_dt = s.increment_dt;
  const WaterSettings& water = settings_.water;
  const Vec3 gravity = settings_.gravity;
  const int n_walls = int(walls_.size());
  double diss = 0.0, crush = 0.0, water_w = 0.0, ext_w = 0.0;
  Vec3* const driven_walls = block_wall_force_.empty() ? nullptr : block_wall_force_.data();
  const std::int64_t i_end = std::min(n, (b + 1) * block);
  // Wall contacts go through the batch like pairs; their results are added to f and t after the
  // cross-block pairs and bonds, in particle and wall order.
  B.size = 0;
  B.crushing = crushing_;
  auto flush_walls = [&] {
    batch_contact_forces(law, B, dt);
    for (int c = 0; c < B.size; ++c) {
      const int wi = B.tag[c], i = B.tag_i[c];
      ContactResult res = B.result(c);
      ContactHistory& hist = wall_hist_[wi][i];
      hist.xi = B.history(c);
      if (crushing_) {
        hist.plastic = B.plastic[c];
        crush += res.crushed;
      }
      if (rolling_) {
        const PairParams& pp = pairs_(P.material[i], walls_[wi].material);
        ContactBody body;
        body.r_star = B.r_star[c];
        body.rolling_lever = cell_rolling_lever(pp, P, std::size_t(i));
        if (has_rolling(pp, body.rolling_lever)) {
          if (P.inv_inertia[i] > 0.0)
            body.rolling_inertia = 1.0 / P.inv_inertia[i] + B.lever_i[c] * B.lever_i[c] * B.m_star[c];
          add_rolling_resistance(pp, B.normal(c), B.w_i(c), Vec3::Zero(), body, B.sn[c], dt, hist.rolling,
                                 res, w_pred_[i] - P.w[i]);
        }
      }
      P.f[i] += res.force_i;
      P.t[i] += res.torque_i;
      diss += res.dissipated;
      ext_w += res.force_i.dot(walls_[wi].velocity) * increment_dt;  // a moving wall's work
      if (driven_walls) driven_walls[std::size_t(b) * walls_.size() + std::size_t(wi)] += res.force_i;
    }
    B.size = 0;
  };
  auto wall_contact = [&](std::int64_t i, int wi) {
    const Wall& wall = walls_[wi];
    const double overlap = P.radius[i] - wall.distance(P.x[i]);
    if (overlap <= 0.0 || P.inv_mass[i] == 0.0) {
      if (wall_touch_[wi][i]) {
        wall_touch_[wi][i] = 0;
        wall_hist_[wi][i] = ContactHistory{};
      }
      return;
    }
    ContactGeometry g;
    g.normal = -wall.normal;
    g.overlap = overlap;
    g.lever_i = P.radius[i] - 0.5 * overlap;
    g.lever_j = 0.0;
    ContactBody body;
    body.m_star = 1.0 / P.inv_mass[i];
    body.r_star = P.radius[i];
    body.face_area = crushing_face(P, std::size_t(i));
    wall_touch_[wi][i] = 1;
    if (B.full()) flush_walls();
    B.push_contact(wi, int(i), -1, g, body, v_pred_[i], w_pred_[i], wall.velocity, Vec3::Zero(),
                   wall_hist_[wi][i].xi, pairs_(P.material[i], wall.material), wall_hist_[wi][i].plastic,
                   contact_point_kick(g.normal, g.lever_i, 0.0, v_pred_[i] - P.v[i], w_pred_[i] - P.w[i],
                                      Vec3::Zero(), Vec3::Zero()));
  };
  // The arrays' addresses in locals (see pair_block).
  Vec3* const f = P.f.data();
  Vec3* const t = P.t.data();
  const int* const cross_offsets = cross_offsets_.data();
  const Vec3* const cross_force = cross_force_.data();
  const Vec3* const cross_torque = cross_torque_j_.data();
  const int* const bond_offsets = net_.offsets.data();
  const int* const bond_entries = net_.entries.data();
  const BondForces* const bond_forces = net_.forces.data();
  const std::uint64_t* const near_walls = near_walls_.data();
  for (std::int64_t i = b * block; i < i_end; ++i) {
    Vec3 F = f[i], T = t[i];
    for (int e = cross_offsets[i]; e < cross_offsets[i + 1]; ++e) {
      F -= cross_force[e];
      T += cross_torque[e];
    }
    for (int e = bond_offsets[i]; e < bond_offsets[i + 1]; ++e) {
      const BondForces& r = bond_forces[bond_entries[e] >> 1];
      if (bond_entries[e] & 1) {
        F -= r.force_a;
        T += r.torque_b;
      } else {
        F += r.force_a;
        T += r.torque_a;
      }
    }
    f[i] = F;
    t[i] = T;
    // Walls within reach at the last rebuild, in wall order; walls past the 64th always.
    for (std::uint64_t mask = near_walls[i]; mask != 0; mask &= mask - 1)
      wall_contact(i, __builtin_ctzll(mask));
    for (int wi = 64; wi < n_walls; ++wi) wall_contact(i, wi);
  }
  flush_walls();
  Vec3* const v = P.v.data();
  Vec3* const w = P.w.data();
  const double* const inv_mass = P.inv_mass.data();
  const double* const inv_inertia = P.inv_inertia.data();
  for (std::int64_t i = b * block; i < i_end; ++i) {
    Vec3 F = f[i], T = t[i];
    double inv_m = inv_mass[i];
    if (inv_m > 0.0) {
      F += gravity / inv_m;
      if (water.enabled) {
        const WaterLoad wl =
            water_load(water, P.lattice[i], P.radius[i], P.x[i], v_pred_[i], w_pred_[i], P.q[i], P.faces[i]);
        F += wl.force;
        T += wl.torque;
        double power = wl.drag.dot(v_pred_[i]) + wl.torque.dot(w_pred_[i]);
        if (added_mass) {
          // Added mass m_a: the particle responds as m + m_a; the water's force −m_a·a works on it.
          inv_m = 1.0 / (1.0 / P.inv_mass[i] + wl.added_mass);
          kick_inv_mass_[i] = inv_m;
          power -= wl.added_mass * inv_m * F.dot(v_pred_[i]);
        }
        water_w += power * increment_dt;
      }
    } else if (increment_dt > 0.0 && v[i].squaredNorm() > 0.0) {
      ext_w -= F.dot(v[i]) * increment_dt;  // a particle moved at a prescribed velocity (pusher)
    }
    f[i] = F;
    t[i] = T;
    // The closing half kick of velocity Verlet, fused into the gather.
    v[i] += (kick_h * inv_m) * F;
    w[i] += (kick_h * inv_inertia[i]) * T;
  }
  block_sum_[blocks + b] = diss;
  block_crush_[blocks + b] = crush;
  block_water_[b] = water_w;
  block_ext_[b] = ext_w;
}

}  // namespace brash::dem
