// The extension `brash._brash` (pybind11): scenes read and checked, runs stepped through the
// program's own RunSession (apps/include/brash/app/cli/run_session.h, so the outputs are the CLI's),
// the state as NumPy views without copies, and the statistics of `brash stats`. The package
// python/brash/__init__.py wraps it (Scene, Simulation, History, stats); docs/python.md.
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "brash/app/analysis/history_statistics.h"
#include "brash/app/cli/commands.h"
#include "brash/app/cli/run_session.h"
#include "brash/app/errors.h"
#include "brash/app/output/summary.h"
#include "brash/app/scene/scene.h"
#include "brash/app/setup/simulation.h"

namespace py = pybind11;
using brash::dem::Vec3;

namespace {

// A Python value as TOML text for a --set override: bool, int, float, str, list/tuple (or a NumPy
// array), dict (an inline table).
std::string toml_value(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return std::to_string(v.cast<long long>());
  if (py::isinstance<py::float_>(v)) {
    const double x = v.cast<double>();
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    std::ostringstream os;
    os << std::setprecision(17) << x;
    std::string s = os.str();
    if (s.find_first_of(".eE") == std::string::npos) s += ".0";
    return s;
  }
  if (py::isinstance<py::str>(v)) {
    std::string out = "\"";
    for (char c : v.cast<std::string>()) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }
  if (py::isinstance<py::dict>(v)) {
    std::string out = "{ ";
    bool first = true;
    for (auto item : v.cast<py::dict>()) {
      out += (first ? "" : ", ") + item.first.cast<std::string>() + " = " + toml_value(item.second);
      first = false;
    }
    return out + " }";
  }
  if (py::hasattr(v, "tolist") && !py::isinstance<py::list>(v)) return toml_value(v.attr("tolist")());
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string out = "[";
    bool first = true;
    for (auto item : v) {
      out += (first ? "" : ", ") + toml_value(item);
      first = false;
    }
    return out + "]";
  }
  throw py::type_error("brash: a scene value must be a bool, number, string, list or dict, not " +
                       py::str(v.get_type()).cast<std::string>());
}

brash::app::CommonOptions options(const std::filesystem::path& scene,
                                  const std::vector<std::string>& overrides,
                                  std::optional<std::filesystem::path> out_dir, int threads, bool force_dt) {
  brash::app::CommonOptions o;
  o.scene = scene;
  o.overrides = overrides;
  o.output_dir = std::move(out_dir);
  o.threads = threads;
  o.force_dt = force_dt;
  return o;
}

// A read-only view of `rows` × `cols` doubles (or a 1-D view when cols = 0) at `data`, no copy,
// kept alive by `owner`.
template <class T>
py::array read_only_view(const T* data, std::size_t rows, std::size_t cols, py::handle owner) {
  py::array_t<T> a =
      cols == 0 ? py::array_t<T>({py::ssize_t(rows)}, {py::ssize_t(sizeof(T))}, rows ? data : nullptr, owner)
                : py::array_t<T>({py::ssize_t(rows), py::ssize_t(cols)},
                                 {py::ssize_t(cols * sizeof(T)), py::ssize_t(sizeof(T))},
                                 rows ? data : nullptr, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// An (n, 3) view of a vector of Vec3.
py::array vec3_view(const std::vector<Vec3>& v, py::handle owner) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
  if (v.empty()) return py::array_t<double>(std::vector<py::ssize_t>{0, 3});
  return read_only_view(v.front().data(), v.size(), 3, owner);
}

py::dict check(const std::filesystem::path& path, const std::vector<std::string>& overrides, bool force_dt) {
  const brash::app::Scene scene = brash::app::read_scene(path, overrides);
  const brash::app::Simulation sim = brash::app::prepare_simulation(scene, force_dt);
  const brash::dem::DemSystem& sys = *sim.system;
  py::dict d;
  d["resolved"] = scene.resolved_toml;
  d["unused_keys"] = scene.unused_keys;
  d["particles"] = sys.particles().size();
  d["bonds"] = sys.bonds().size();
  d["walls"] = sys.walls().size();
  d["rigid_bodies"] = sys.bodies().size();
  d["dt"] = sim.dt;
  d["dt_auto"] = sim.dt_auto;
  d["dt_crit"] = sim.estimate.dt_crit;
  d["contact_time"] = sim.estimate.contact_time;
  d["rayleigh_step"] = sim.estimate.rayleigh;
  d["omega_max"] = sim.estimate.omega_max;
  d["impact_speed"] = sim.impact_speed;
  d["steps"] = sim.n_steps;
  d["history_every"] = sim.history_every;
  d["duration"] = scene.run.duration;
  if (const brash::app::CoupledStructure* cs = sim.structure.get()) {
    py::dict s;
    s["model"] = brash::app::to_string(scene.structure.model);
    s["nodes"] = cs->built.model->mesh().nodes.size();
    s["triangles"] = cs->built.model->mesh().triangles.size();
    s["substeps"] = cs->substeps;
    s["coupling_limit"] = cs->coupling_limit;
    s["frequencies"] = cs->frequencies;
    d["structure"] = s;
  }
  return d;
}

std::string stats_json(const std::filesystem::path& history, std::optional<double> from,
                       std::optional<double> to, std::optional<double> threshold) {
  const brash::app::RunLoadStatistics r = brash::app::history_load_statistics(history, from, to, threshold);
  return brash::app::load_statistics_json(r).dump(-1, ' ', false, brash::app::Json::error_handler_t::replace);
}

// A run in progress: RunSession plus the views the Python side reads.
class Session {
 public:
  Session(const std::filesystem::path& scene, const std::vector<std::string>& overrides,
          std::optional<std::filesystem::path> out_dir, int threads, bool force_dt)
      : session_(options(scene, overrides, std::move(out_dir), threads, force_dt)) {}

  // Up to n steps, stopping at the end of run.duration (n < 0: to the end); returns the steps made.
  // Stops early, as the CLI, when a calibration test completes. Python's signals (Ctrl-C) are checked
  // every 1,000 steps.
  std::int64_t step(std::int64_t n) {
    std::int64_t made = 0;
    const std::int64_t left = std::max<std::int64_t>(0, sim().n_steps - sim().system->step_count());
    const std::int64_t todo = n < 0 ? left : std::min(n, left);
    while (made < todo && !done_) {
      const int r = session_.advance();
      ++made;
      if (r < 0) done_ = true;
      if (made % 1000 == 0 && PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return made;
  }
  py::dict finish() {
    const brash::app::RunReport r = session_.finish();
    py::dict d;
    d["wall_time"] = r.wall_time;
    d["steps"] = r.steps;
    d["particles"] = r.particles;
    d["simulated_time"] = r.simulated_time;
    d["summary"] = (session_.scene().output.dir / "summary.json").string();
    d["history"] = (session_.scene().output.dir / "history.h5").string();
    return d;
  }
  // The ice-load statistics of the history written so far (flushed first).
  std::string load_statistics(std::optional<double> from) {
    session_.output().flush();
    return stats_json(session_.output().history_file(),
                      from ? from : std::optional<double>(session_.scene().output.spin_up), std::nullopt,
                      std::nullopt);
  }
  brash::app::Simulation& sim() { return session_.simulation(); }
  const brash::app::Scene& scene() const { return session_.scene(); }
  bool done() const { return done_ || session_.at_end(); }

 private:
  brash::app::RunSession session_;
  bool done_ = false;
};

void register_errors(py::module_& m) {
  // brash.Error(exit_code): the program's error classes as Python exceptions, each with the exit
  // code `brash` gives it (docs/design/INTERFACE.md "Exit codes").
  static py::exception<std::runtime_error> base(m, "Error", PyExc_RuntimeError);
  static py::exception<brash::app::InputError> input(m, "InputError", base.ptr());
  static py::exception<brash::app::InstabilityError> unstable(m, "InstabilityError", base.ptr());
  static py::exception<brash::app::OutputError> output(m, "OutputError", base.ptr());
  input.attr("exit_code") = 2;
  unstable.attr("exit_code") = 3;
  output.attr("exit_code") = 4;
  base.attr("exit_code") = 1;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const brash::app::InputError& e) {
      input(e.what());
    } catch (const brash::app::InstabilityError& e) {
      unstable(e.what());
    } catch (const brash::app::OutputError& e) {
      output(e.what());
    }
  });
}

}  // namespace

// The energy accounts now (J).
static py::dict energy_dict(Session& s) {
  const brash::dem::EnergyReport e = s.sim().system->energy();
  py::dict d;
  d["kinetic"] = e.kinetic;
  d["rotational"] = e.rotational;
  d["elastic"] = e.elastic;
  d["potential"] = e.potential;
  d["dissipated"] = e.dissipated;
  d["crushing"] = e.crushing;
  d["fracture"] = e.fracture;
  d["water_work"] = e.water_work;
  d["external_work"] = e.external_work;
  d["residual"] = e.residual;
  return d;
}

// A particle-store column of the running system as a read-only view (Vec3 columns: (N, 3)).
template <auto Member>
py::array store_view(py::object self) {
  const auto& column = self.cast<Session&>().sim().system->particles().*Member;
  using T = typename std::decay_t<decltype(column)>::value_type;
  if constexpr (std::is_same_v<T, Vec3>)
    return vec3_view(column, self);
  else
    return read_only_view(column.data(), column.size(), 0, self);
}

// The Session class: stepping, the state as views, the energy, an applied force.
static void bind_session(py::module_& m) {
  py::class_<Session>(m, "Session")
      .def(py::init<const std::filesystem::path&, const std::vector<std::string>&,
                    std::optional<std::filesystem::path>, int, bool>(),
           py::arg("scene"), py::arg("overrides"), py::arg("out_dir"), py::arg("threads"),
           py::arg("force_dt"))
      .def("step", &Session::step, py::arg("n"))
      .def("finish", &Session::finish)
      .def("load_statistics", &Session::load_statistics, py::arg("t_from") = py::none())
      .def_property_readonly("done", &Session::done)
      .def_property_readonly("time", [](Session& s) { return s.sim().system->time(); })
      .def_property_readonly("step_count", [](Session& s) { return s.sim().system->step_count(); })
      .def_property_readonly("n_steps", [](Session& s) { return s.sim().n_steps; })
      .def_property_readonly("dt", [](Session& s) { return s.sim().dt; })
      .def_property_readonly("output_dir", [](Session& s) { return s.scene().output.dir; })
      .def_property_readonly("ids", &store_view<&brash::dem::ParticleStore::id>)
      .def_property_readonly("positions", &store_view<&brash::dem::ParticleStore::x>)
      .def_property_readonly("velocities", &store_view<&brash::dem::ParticleStore::v>)
      .def_property_readonly("angular_velocities", &store_view<&brash::dem::ParticleStore::w>)
      .def_property_readonly("forces", &store_view<&brash::dem::ParticleStore::f>)
      .def_property_readonly("radii", &store_view<&brash::dem::ParticleStore::radius>)
      .def_property_readonly("structure_displacement",
                             [](py::object self) -> py::object {
                               Session& s = self.cast<Session&>();
                               const brash::app::CoupledStructure* cs = s.sim().structure.get();
                               if (!cs) return py::none();
                               const Eigen::VectorXd& u = cs->model->displacement();
                               return read_only_view(u.data(), std::size_t(u.size() / 6), 6, self);
                             })
      .def_property_readonly("ice_impulse",
                             [](Session& s) -> py::object {
                               const brash::app::CoupledStructure* cs = s.sim().structure.get();
                               if (!cs) return py::none();
                               const Vec3& p = cs->contacts->total_force_impulse();
                               return py::make_tuple(p.x(), p.y(), p.z());
                             })
      .def("energy", &energy_dict)
      .def(
          "set_applied_force",
          [](Session& s, std::int64_t id, const std::array<double, 3>& f) {
            if (s.sim().system->index_of(id) < 0)
              throw py::key_error("no particle with id " + std::to_string(id));
            s.sim().system->set_applied_force(id, Vec3(f[0], f[1], f[2]));
          },
          py::arg("id"), py::arg("force"));
}

PYBIND11_MODULE(_brash, m) {
  m.doc() = "brash's C++ core (use the package brash: Scene, Simulation, History, stats)";
  m.attr("version") = brash::app::kVersion;
  register_errors(m);
  m.def(
      "read_scene",
      [](const std::filesystem::path& path, const std::vector<std::string>& overrides) {
        const brash::app::Scene s = brash::app::read_scene(path, overrides);
        py::dict d;
        d["resolved"] = s.resolved_toml;
        d["unused_keys"] = s.unused_keys;
        return d;
      },
      py::arg("path"), py::arg("overrides"));
  m.def("check", &check, py::arg("path"), py::arg("overrides"), py::arg("force_dt") = false);
  m.def("toml_value", [](py::handle v) { return toml_value(v); });
  m.def("stats_json", &stats_json, py::arg("history"), py::arg("t_from") = py::none(),
        py::arg("t_to") = py::none(), py::arg("threshold") = py::none());

  bind_session(m);
}
