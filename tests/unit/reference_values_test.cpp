// Stored reference values, one small file per contact law, structure model and bonded case
// (tests/reference/*.txt, as LAMMPS's unittest YAML files): a short run of an example scene is
// summarized in a few dozen numbers (sums of positions, velocities and spins, the energy terms, the
// ice load's impulse and the structure's motion) that must equal the stored ones to 1e-11
// relative. This guards against any changed number, anywhere; it does not show the numbers right
// (the verification suite does). After a change meant to alter results:
//   BRASH_UPDATE_REFERENCE=1 build/tests/unit_app --gtest_filter='ReferenceValues*'
// rewrites the files; the diff then belongs in the commit, with its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "brash/app/scene/scene.h"
#include "brash/app/setup/simulation.h"
#include "brash_test_support.h"

using namespace brash;

namespace {

struct Case {
  const char* name;
  const char* scene;
  std::vector<std::string> overrides;
  double duration;  // s of simulated time stepped
};

// The summary of the state after `steps` steps.
std::map<std::string, double> summarize(const Case& c) {
  const app::Scene scene = app::read_scene(test::scenes_dir() / c.scene, c.overrides);
  app::Simulation sim = app::prepare_simulation(scene, false);
  while (sim.system->time() < c.duration) sim.step();
  const dem::DemSystem& sys = *sim.system;
  const dem::ParticleStore& P = sys.particles();
  std::map<std::string, double> v;
  dem::Vec3 x = dem::Vec3::Zero(), u = dem::Vec3::Zero(), w = dem::Vec3::Zero(), f = dem::Vec3::Zero();
  for (std::size_t i = 0; i < P.size(); ++i) x += P.x[i], u += P.v[i], w += P.w[i], f += P.f[i];
  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    v[std::string("sum_position_") + axis[k]] = x[k];
    v[std::string("sum_velocity_") + axis[k]] = u[k];
    v[std::string("sum_angular_velocity_") + axis[k]] = w[k];
    v[std::string("sum_force_") + axis[k]] = f[k];
  }
  const dem::EnergyReport e = sys.energy();
  v["energy_kinetic"] = e.kinetic, v["energy_rotational"] = e.rotational, v["energy_elastic"] = e.elastic;
  v["energy_potential"] = e.potential, v["energy_dissipated"] = e.dissipated;
  v["energy_water_work"] = e.water_work, v["energy_external_work"] = e.external_work;
  v["particles"] = double(P.size()), v["bonds_broken"] = double(sys.n_bonds_broken());
  v["dt"] = sim.dt, v["time"] = sys.time();
  if (const app::CoupledStructure* cs = sim.structure.get()) {
    const coupling::StructureContacts::IceLoad load = cs->contacts->take_ice_load();
    for (int k = 0; k < 3; ++k) {
      v[std::string("ice_load_impulse_") + axis[k]] = load.force_impulse[k];
      v[std::string("ice_load_moment_impulse_") + axis[k]] = load.moment_impulse[k];
    }
    v["structure_energy"] = cs->model->energy();
    v["structure_displacement_norm"] = cs->model->displacement().norm();
    v["structure_velocity_norm"] = cs->model->velocity().norm();
    v["substeps"] = cs->substeps;
  }
  return v;
}

std::filesystem::path reference_file(const Case& c) {
  return std::filesystem::path(BRASH_SOURCE_DIR) / "tests" / "reference" / (std::string(c.name) + ".txt");
}

void write_reference(const Case& c, const std::map<std::string, double>& v) {
  std::ofstream out(reference_file(c));
  out << "# " << c.name << ": " << c.scene;
  for (const std::string& o : c.overrides) out << " --set " << o;
  out << ", " << c.duration << " s (tests/unit/reference_values_test.cpp)\n";
  out << std::setprecision(17);
  for (const auto& [k, x] : v) out << k << " = " << x << "\n";
}

std::map<std::string, double> read_reference(const Case& c) {
  std::ifstream in(reference_file(c));
  std::map<std::string, double> v;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t eq = line.find(" = ");
    v[line.substr(0, eq)] = std::strtod(line.c_str() + eq + 3, nullptr);
  }
  return v;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      // Spheres tumbling into a box: the contact laws, friction, rolling resistance, walls.
      {"contact_hertz", "example.toml", {}, 0.6},
      {"contact_linear", "example.toml", {"contact.law=\"linear\""}, 0.6},
      {"contact_hertz_rolling", "example.toml", {"contact.rolling_friction=0.1"}, 0.6},
      // Bonded floes in water against the pile (first load at 0.1 s): the three structure models.
      {"structure_rigid", "broken_ice_pile.toml", {"structure.model=\"rigid\""}, 0.16},
      {"structure_modal", "broken_ice_pile.toml", {"structure.model=\"modal\""}, 0.16},
      {"structure_shell", "broken_ice_pile.toml", {"structure.model=\"shell\""}, 0.16},
      // A pushed level sheet whose bonds break at the pile.
      {"bonds_level_ice", "level_ice_pile.toml", {}, 0.3},
  };
  return c;
}

}  // namespace

class ReferenceValues : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ReferenceValues, MatchTheStoredFile) {
  const Case& c = cases()[GetParam()];
  const std::map<std::string, double> now = summarize(c);
  if (std::getenv("BRASH_UPDATE_REFERENCE")) {
    write_reference(c, now);
    GTEST_SKIP() << "rewrote " << reference_file(c);
  }
  ASSERT_TRUE(std::filesystem::exists(reference_file(c))) << reference_file(c) << " missing";
  const std::map<std::string, double> stored = read_reference(c);
  ASSERT_EQ(stored.size(), now.size()) << reference_file(c) << ": other quantities than this test's";
  for (const auto& [k, x] : stored) {
    ASSERT_TRUE(now.count(k)) << k;
    const double y = now.at(k);
    EXPECT_NEAR(y, x, 1e-11 * std::max(1.0, std::abs(x))) << c.name << ": " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, ReferenceValues, ::testing::Range<std::size_t>(0, 7),
                         [](const auto& info) { return std::string(cases()[info.param].name); });
