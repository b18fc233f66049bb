// DemSystem checkpoints (see dem_system.h, archive_state).
#include <stdexcept>

#include "brash/dem/dem_system.h"

namespace brash::dem {

void DemSystem::archive_bodies(StateArchive& ar) {
  ar.array("particles/rigid", particles_.rigid);
  std::vector<std::int64_t> floe, counts, members;
  std::vector<double> mass;
  std::vector<Vec3> inertia, x, v, L, force, torque, offsets;
  std::vector<Quat> q, member_q;
  if (!ar.loading()) {
    for (const RigidBody& b : bodies_) {
      floe.push_back(b.floe);
      counts.push_back(std::int64_t(b.members.size()));
      mass.push_back(b.mass);
      inertia.push_back(b.inertia), x.push_back(b.x), v.push_back(b.v), L.push_back(b.L);
      force.push_back(b.force), torque.push_back(b.torque), q.push_back(b.q);
      members.insert(members.end(), b.members.begin(), b.members.end());
      offsets.insert(offsets.end(), b.offsets.begin(), b.offsets.end());
      member_q.insert(member_q.end(), b.member_q.begin(), b.member_q.end());
    }
  }
  ar.integers("bodies/floe", floe);
  ar.integers("bodies/members_count", counts);
  ar.integers("bodies/members", members);
  ar.doubles("bodies/mass", mass);
  ar.array("bodies/inertia", inertia);
  ar.array("bodies/x", x);
  ar.array("bodies/v", v);
  ar.array("bodies/L", L);
  ar.array("bodies/force", force);
  ar.array("bodies/torque", torque);
  ar.array("bodies/q", q);
  ar.array("bodies/offsets", offsets);
  ar.array("bodies/member_q", member_q);
  if (!ar.loading()) return;
  const std::size_t nb = floe.size();
  std::int64_t total = 0;
  for (std::int64_t c : counts) total += c;
  if (counts.size() != nb || mass.size() != nb || inertia.size() != nb || x.size() != nb || v.size() != nb ||
      L.size() != nb || force.size() != nb || torque.size() != nb || q.size() != nb ||
      std::int64_t(members.size()) != total || std::int64_t(offsets.size()) != total ||
      std::int64_t(member_q.size()) != total)
    throw std::runtime_error("checkpoint: inconsistent rigid-body state (array sizes differ)");
  bodies_.assign(nb, RigidBody{});
  std::size_t at = 0;
  for (std::size_t k = 0; k < nb; ++k) {
    RigidBody& b = bodies_[k];
    b.floe = int(floe[k]), b.mass = mass[k], b.inertia = inertia[k], b.x = x[k], b.v = v[k], b.L = L[k];
    b.force = force[k], b.torque = torque[k], b.q = q[k];
    const std::size_t end = at + std::size_t(counts[k]);
    b.members.assign(members.begin() + std::ptrdiff_t(at), members.begin() + std::ptrdiff_t(end));
    b.offsets.assign(offsets.begin() + std::ptrdiff_t(at), offsets.begin() + std::ptrdiff_t(end));
    b.member_q.assign(member_q.begin() + std::ptrdiff_t(at), member_q.begin() + std::ptrdiff_t(end));
    at = end;
  }
}

void DemSystem::archive_state(StateArchive& ar) {
  ParticleStore& P = particles_;
  ar.array("particles/id", P.id);
  ar.array("particles/x", P.x);
  ar.array("particles/v", P.v);
  ar.array("particles/w", P.w);
  ar.array("particles/f", P.f);
  ar.array("particles/t", P.t);
  ar.array("particles/q", P.q);
  ar.array("particles/radius", P.radius);
  ar.array("particles/inv_mass", P.inv_mass);
  ar.array("particles/inv_inertia", P.inv_inertia);
  ar.array("particles/material", P.material);
  ar.array("particles/floe", P.floe);
  ar.array("particles/lattice", P.lattice);
  ar.array("particles/faces", P.faces);
  ar.array("particles/v_pred", v_pred_);
  ar.array("particles/w_pred", w_pred_);
  ar.array("particles/kick_inv_mass", kick_inv_mass_);
  ar.array("particles/power_u", power_u_);
  ar.array("particles/power_theta", power_theta_);

  // The neighbour list as built at the last rebuild, with its reference positions and pair histories.
  ar.value("neighbors/skin", skin_);
  ar.array("neighbors/x_ref", x_ref_);
  ar.array("neighbors/first", list_.first);
  ar.array("neighbors/second", list_.second);
  ar.array("neighbors/row_start", list_.row_start);
  ar.array("neighbors/second_offsets", list_.second_offsets);
  ar.array("neighbors/second_pairs", list_.second_pairs);
  if (settings_.periodic.any()) ar.array("neighbors/shift", list_.shift);  // the pairs' periodic images
  ar.value("neighbors/grid_origin", list_.grid.origin);
  ar.value("neighbors/grid_cell", list_.grid.cell);
  ar.value("neighbors/grid_nx", list_.grid.nx);
  ar.value("neighbors/grid_ny", list_.grid.ny);
  ar.value("neighbors/grid_nz", list_.grid.nz);
  ar.array("neighbors/near_walls", near_walls_);
  ar.array("pairs/xi", pair_xi_);
  ar.array("pairs/roll", pair_roll_);
  // A checkpoint of a build without cell rolling has no rolling springs: they start at zero.
  if (ar.loading() && rolling_ && pair_roll_.size() != pair_xi_.size())
    pair_roll_.assign(pair_xi_.size(), Vec3::Zero());
  if (crushing_) ar.array("pairs/plastic", pair_plastic_);
  ar.array("pairs/touch", pair_touch_);
  std::int64_t n_walls = std::int64_t(walls_.size());
  ar.value("walls/count", n_walls);
  if (n_walls != std::int64_t(walls_.size()))
    throw std::runtime_error("checkpoint: the number of walls differs");
  wall_hist_.resize(walls_.size());
  wall_touch_.resize(walls_.size());
  wall_ref_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const std::string g = "walls/" + std::to_string(w) + "/";
    std::vector<Vec3> xi(wall_hist_[w].size()), roll(wall_hist_[w].size());
    std::vector<double> plastic(wall_hist_[w].size(), kFreshContact);
    for (std::size_t i = 0; i < xi.size(); ++i)
      xi[i] = wall_hist_[w][i].xi, roll[i] = wall_hist_[w][i].rolling, plastic[i] = wall_hist_[w][i].plastic;
    ar.array(g + "xi", xi);
    ar.array(g + "rolling", roll);
    if (crushing_) ar.array(g + "plastic", plastic);
    ar.array(g + "touch", wall_touch_[w]);
    if (walls_[w].moving()) {  // where it is and where it was at the last rebuild
      ar.value(g + "point", walls_[w].point);
      ar.value(g + "ref", wall_ref_[w]);
      if (walls_[w].driven()) {  // its speed now and its last step's force
        ar.value(g + "velocity", walls_[w].velocity);
        ar.value(g + "speed", walls_[w].speed);
        ar.value(g + "force", walls_[w].force);
        // Z and τ follow from the scene's bonds at initialize(), before a restart loads this.
        if (walls_[w].far_field()) ar.value(g + "far_force", walls_[w].far_force);
      }
    } else {
      wall_ref_[w] = walls_[w].point;
    }
    wall_hist_[w].resize(xi.size());
    for (std::size_t i = 0; i < xi.size(); ++i)
      wall_hist_[w][i] = ContactHistory{xi[i], roll[i], i < plastic.size() ? plastic[i] : kFreshContact};
  }

  // Bonds (their reference state: L₀, frame and elastic forces) and their events.
  std::vector<std::int64_t> ends, flags;
  std::vector<double> rec;
  constexpr std::size_t kWidth = 25, kOldWidth = 24;  // 24: checkpoints written before `onset`
  std::size_t width = kWidth;
  if (!ar.loading()) {
    for (const Bond& b : net_.bonds) {
      ends.insert(ends.end(), {b.a, b.b, b.params});
      flags.push_back(b.broken ? 1 : 0);
      rec.insert(rec.end(), {b.length0,
                             b.radius,
                             b.area,
                             b.inertia,
                             b.polar,
                             b.k_n,
                             b.k_s,
                             b.k_b,
                             b.k_t,
                             b.normal.x(),
                             b.normal.y(),
                             b.normal.z(),
                             b.normal_force,
                             b.shear_force.x(),
                             b.shear_force.y(),
                             b.shear_force.z(),
                             b.bend_moment.x(),
                             b.bend_moment.y(),
                             b.bend_moment.z(),
                             b.twist_moment,
                             b.strain_rate,
                             b.plastic,
                             b.kappa,
                             b.damage,
                             b.onset});
    }
  }
  ar.integers("bonds/ends", ends);
  ar.integers("bonds/broken", flags);
  ar.doubles("bonds/state", rec);
  ar.array("bonds/face_a", net_.face_a);
  if (ar.loading()) {
    if (!flags.empty() && rec.size() == kOldWidth * flags.size()) width = kOldWidth;
    net_.bonds.resize(flags.size());
    for (std::size_t k = 0; k < net_.bonds.size(); ++k) {
      Bond& b = net_.bonds[k];
      b.a = ends[3 * k], b.b = ends[3 * k + 1], b.params = int(ends[3 * k + 2]);
      b.broken = flags[k] != 0;
      const double* r = &rec[k * width];
      b.length0 = r[0], b.radius = r[1], b.area = r[2], b.inertia = r[3], b.polar = r[4];
      b.k_n = r[5], b.k_s = r[6], b.k_b = r[7], b.k_t = r[8];
      b.normal = Vec3(r[9], r[10], r[11]);
      b.normal_force = r[12];
      b.shear_force = Vec3(r[13], r[14], r[15]);
      b.bend_moment = Vec3(r[16], r[17], r[18]);
      b.twist_moment = r[19];
      b.strain_rate = r[20];
      b.plastic = r[21];
      b.kappa = r[22];
      b.damage = r[23];
      // Checkpoints before the energy-equivalent softening law have no onset: a bond damaged then
      // continues from e₀ = σ_t/E (its old onset in tension).
      b.onset = width > 24 ? r[24] : 0.0;
    }
  }
  std::vector<double> ev;
  std::vector<std::int64_t> ev_ids;
  if (!ar.loading())
    for (const BondEvent& e : net_.events) {
      ev.insert(ev.end(), {e.time, e.position.x(), e.position.y(), e.position.z(), double(int(e.mode))});
      ev_ids.insert(ev_ids.end(), {e.a, e.b});
    }
  ar.doubles("bonds/events", ev);
  ar.integers("bonds/event_ends", ev_ids);
  if (ar.loading()) {
    net_.events.resize(ev.size() / 5);
    for (std::size_t k = 0; k < net_.events.size(); ++k) {
      const double* r = &ev[5 * k];
      net_.events[k] =
          BondEvent{r[0], Vec3(r[1], r[2], r[3]), BondFailure(int(r[4])), ev_ids[2 * k], ev_ids[2 * k + 1]};
    }
  }
  ar.value("bonds/n_broken", net_.broken);
  ar.value("bonds/n_broken_total", net_.broken_total);

  // Clock, counters and energy accounts.
  ar.value("clock/dt", settings_.dt);
  ar.value("clock/time_origin", time_origin_);
  ar.value("clock/step_origin", step_origin_);
  ar.value("clock/step", step_);
  ar.value("clock/rebuilds", rebuilds_);
  ar.value("energy/dissipated", dissipated_);
  ar.value("energy/crushing", crushed_);
  ar.value("energy/fracture", fracture_);
  ar.value("energy/water_work", water_work_);
  ar.value("energy/external_work", external_work_);
  ar.value("energy/initial_total", initial_total_);
  // Rigid floes: only in scenes that have them (a loading system is built from the same scene).
  if (!bodies_.empty()) {
    archive_bodies(ar);
  } else if (ar.loading()) {
    P.rigid.assign(P.id.size(), 0);
  }

  if (ar.loading()) {
    const std::size_t n = P.size();
    if (P.x.size() != n || v_pred_.size() != n || x_ref_.size() != n || list_.row_start.size() != n + 1 ||
        pair_touch_.size() != list_.n_pairs() || ends.size() != 3 * net_.bonds.size() ||
        rec.size() != width * net_.bonds.size())
      throw std::runtime_error("checkpoint: inconsistent DEM state (array sizes differ)");
    ParticleId id_max = -1;
    for (ParticleId id : P.id) id_max = std::max(id_max, id);
    index_of_id_.assign(std::size_t(id_max + 1), -1);
    for (std::size_t i = 0; i < n; ++i) index_of_id_[std::size_t(P.id[i])] = int(i);
    net_.pending.clear();
    index_list();
  }
}

}  // namespace brash::dem
