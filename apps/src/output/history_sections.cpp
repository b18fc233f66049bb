#include "brash/app/output/history_sections.h"

#include <array>

#include "brash/coupling/structure_model.h"

namespace brash::app {
namespace {

// /time and the energy balance (docs/design/PHYSICS.md §1.5).
class EnergySection final : public HistorySection {
 public:
  explicit EnergySection(const dem::DemSystem& sys) : sys_(sys) {}
  void declare(HistoryWriter& w) override {
    time_ = w.add({"/time", "s", {}});
    for (const char* name : {"kinetic", "rotational", "elastic", "potential", "dissipated", "residual",
                             "water_work", "external_work", "crushing", "fracture"})
      energy_.push_back(w.add({std::string("/energy/") + name, "J", {}}));
  }
  void sample(HistoryWriter& w, const SampleState& s) override {
    const dem::EnergyReport& e = s.energy;
    const double t = sys_.time();
    const double values[10] = {e.kinetic,  e.rotational, e.elastic,       e.potential, e.dissipated,
                               e.residual, e.water_work, e.external_work, e.crushing,  e.fracture};
    w.append(time_, &t);
    for (std::size_t k = 0; k < 10; ++k) w.append(energy_[k], &values[k]);
  }

 private:
  const dem::DemSystem& sys_;
  SeriesId time_;
  std::vector<SeriesId> energy_;
};

// /bonds/broken and one row of /bonds/events per break since the last sample.
class BondSection final : public HistorySection {
 public:
  explicit BondSection(const dem::DemSystem& sys) : sys_(sys) {}
  void declare(HistoryWriter& w) override {
    broken_ = w.add({"/bonds/broken", "1", {}});
    events_ = w.add({"/bonds/events", "s, m, m, m, 1 (1 tension, 2 shear, 3 compression)", {5}});
  }
  void sample(HistoryWriter& w, const SampleState&) override {
    const double broken = double(sys_.n_bonds_broken());
    w.append(broken_, &broken);
    const auto& events = sys_.bond_events();
    for (; written_ < events.size(); ++written_) {
      const dem::BondEvent& ev = events[written_];
      const double row[5] = {ev.time, ev.position.x(), ev.position.y(), ev.position.z(),
                             double(int(ev.mode))};
      w.append(events_, row);
    }
  }
  void archive_state(dem::StateArchive& ar) override {
    std::int64_t n = std::int64_t(written_);
    ar.value("output/bond_events_written", n);
    written_ = std::size_t(n);
  }

 private:
  const dem::DemSystem& sys_;
  SeriesId broken_, events_;
  std::size_t written_ = 0;
};

// /particles/*: the monitored particles (output.monitor_particles).
class ParticleSection final : public HistorySection {
 public:
  ParticleSection(const dem::DemSystem& sys, std::vector<std::int64_t> ids)
      : sys_(sys), ids_(std::move(ids)) {}
  void declare(HistoryWriter& w) override {
    const hsize_t k = ids_.size();
    w.add_fixed("/particles/id", "1", ids_);
    position_ = w.add({"/particles/position", "m", {k, 3}});
    velocity_ = w.add({"/particles/velocity", "m/s", {k, 3}});
    angular_ = w.add({"/particles/angular_velocity", "rad/s", {k, 3}});
    force_ = w.add({"/particles/force", "N", {k, 3}});
  }
  void sample(HistoryWriter& w, const SampleState&) override {
    const auto& P = sys_.particles();
    std::vector<double> pos, vel, ang, frc;
    for (std::int64_t id : ids_) {
      const int i = sys_.index_of(id);
      for (int c = 0; c < 3; ++c) {
        pos.push_back(P.x[i][c]);
        vel.push_back(P.v[i][c]);
        ang.push_back(P.w[i][c]);
        frc.push_back(P.f[i][c]);
      }
    }
    w.append(position_, pos.data());
    w.append(velocity_, vel.data());
    w.append(angular_, ang.data());
    w.append(force_, frc.data());
  }

 private:
  const dem::DemSystem& sys_;
  std::vector<std::int64_t> ids_;
  SeriesId position_, velocity_, angular_, force_;
};

// /ice_load/*, /energy/structure and /structure/base_reaction: the interval's ice load and the
// supports' answer to it.
class IceLoadSection final : public HistorySection {
 public:
  explicit IceLoadSection(CoupledStructure& cs) : cs_(cs) {}
  void declare(HistoryWriter& w) override {
    force_ = w.add({"/ice_load/force", "N", {3}});
    moment_ = w.add({"/ice_load/moment", "N*m", {3}});
    force_max_ = w.add({"/ice_load/force_max", "N", {3}});
    energy_ = w.add({"/energy/structure", "J", {}});
    reaction_ = w.add({"/structure/base_reaction", "N (0:3), N*m (3:6)", {6}});
    if (!cs_.frequencies.empty()) w.add_fixed("/structure/modes/frequency", "Hz", cs_.frequencies);
  }
  void sample(HistoryWriter& w, const SampleState&) override {
    const coupling::StructureContacts::IceLoad load = cs_.contacts->take_ice_load();
    const dem::Vec3 f = load.duration > 0 ? dem::Vec3(load.force_impulse / load.duration) : dem::Vec3::Zero();
    const dem::Vec3 mo =
        load.duration > 0 ? dem::Vec3(load.moment_impulse / load.duration) : dem::Vec3::Zero();
    w.append(force_, f.data());
    w.append(moment_, mo.data());
    w.append(force_max_, load.force_max.data());
    const double es = cs_.model->energy();
    w.append(energy_, &es);
    // A rigid structure's supports answer the interval's ice load; a flexible one's come from its
    // motion and its last step's loads.
    std::array<double, 6> reaction{};
    if (cs_.kind == StructureKind::rigid) {
      for (int c = 0; c < 3; ++c) {
        reaction[std::size_t(c)] = -f[c];
        reaction[std::size_t(3 + c)] = -mo[c];
      }
    } else {
      reaction = coupling::support_reaction(*cs_.built.model, *cs_.model, cs_.stepper->last_loads(),
                                            cs_.rayleigh, dem::Vec3(0, 0, cs_.built.base_z));
    }
    w.append(reaction_, reaction.data());
  }

 private:
  CoupledStructure& cs_;
  SeriesId force_, moment_, force_max_, energy_, reaction_;
};

// /waterline/*: pressure, excursion and abrasion per sector of the waterline band.
class WaterlineSection final : public HistorySection {
 public:
  explicit WaterlineSection(coupling::WaterlineMonitor& m) : m_(m) {}
  void declare(HistoryWriter& w) override {
    const hsize_t n = hsize_t(m_.sectors());
    w.add_fixed("/waterline/sector_angle", "degree (sector centres from +x)", m_.sector_angles());
    pressure_ = w.add({"/waterline/pressure", "Pa", {n}});
    excursion_ = w.add({"/waterline/excursion", "m", {n}});
    abrasion_ = w.add({"/waterline/abrasion", "m", {n}});
  }
  void sample(HistoryWriter& w, const SampleState&) override {
    const std::vector<double> pressure = m_.take_pressure();
    w.append(pressure_, pressure.data());
    w.append(excursion_, m_.excursion().data());
    w.append(abrasion_, m_.abrasion().data());
  }

 private:
  coupling::WaterlineMonitor& m_;
  SeriesId pressure_, excursion_, abrasion_;
};

// /structure/displacement, velocity, acceleration at the monitor nodes.
class StructureMonitorSection final : public HistorySection {
 public:
  explicit StructureMonitorSection(CoupledStructure& cs) : cs_(cs) {}
  void declare(HistoryWriter& w) override {
    const hsize_t n = cs_.monitor_nodes.size();
    w.add_fixed("/structure/monitor_names", cs_.monitor_names);
    displacement_ = w.add({"/structure/displacement", "m", {n, 3}});
    velocity_ = w.add({"/structure/velocity", "m/s", {n, 3}});
    acceleration_ = w.add({"/structure/acceleration", "m/s^2", {n, 3}});
  }
  void sample(HistoryWriter& w, const SampleState&) override {
    std::vector<double> u, v, a;
    for (int node : cs_.monitor_nodes)
      for (int c = 0; c < 3; ++c) {
        u.push_back(cs_.model->displacement()(6 * node + c));
        v.push_back(cs_.model->velocity()(6 * node + c));
        a.push_back(cs_.model->acceleration()(6 * node + c));
      }
    w.append(displacement_, u.data());
    w.append(velocity_, v.data());
    w.append(acceleration_, a.data());
  }

 private:
  CoupledStructure& cs_;
  SeriesId displacement_, velocity_, acceleration_;
};

// /calibration/*: the virtual test's displacement, force, stress and strain.
class CalibrationSection final : public HistorySection {
 public:
  CalibrationSection(CalibrationProbe& probe, const dem::DemSystem& sys) : probe_(probe), sys_(sys) {}
  void declare(HistoryWriter& w) override {
    ids_ = {w.add({"/calibration/displacement", "m", {}}), w.add({"/calibration/force", "N", {}}),
            w.add({"/calibration/stress", "Pa", {}}), w.add({"/calibration/strain", "1", {}})};
  }
  void sample(HistoryWriter& w, const SampleState&) override {
    const CalibrationProbe::Sample c = probe_.measure(sys_);
    const double values[4] = {c.displacement, c.force, c.stress, c.strain};
    for (std::size_t q = 0; q < 4; ++q) w.append(ids_[q], &values[q]);
  }

 private:
  CalibrationProbe& probe_;
  const dem::DemSystem& sys_;
  std::array<SeriesId, 4> ids_;
};

}  // namespace

std::vector<std::unique_ptr<HistorySection>> history_sections(Simulation& sim,
                                                              const std::vector<std::int64_t>& monitor_ids) {
  std::vector<std::unique_ptr<HistorySection>> s;
  const dem::DemSystem& sys = *sim.system;
  s.push_back(std::make_unique<EnergySection>(sys));
  s.push_back(std::make_unique<BondSection>(sys));
  if (!monitor_ids.empty()) s.push_back(std::make_unique<ParticleSection>(sys, monitor_ids));
  if (CoupledStructure* cs = sim.structure.get()) {
    s.push_back(std::make_unique<IceLoadSection>(*cs));
    s.push_back(std::make_unique<WaterlineSection>(*cs->waterline));
    if (!cs->monitor_nodes.empty()) s.push_back(std::make_unique<StructureMonitorSection>(*cs));
  }
  if (sim.calibration) s.push_back(std::make_unique<CalibrationSection>(*sim.calibration, sys));
  return s;
}

}  // namespace brash::app
