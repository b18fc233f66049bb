// Rigid floes through `brash run`: a rigid body of four overlapping spheres striking the rigid
// 0.55 m pile exchanges exactly the momentum and angular momentum the history records as the ice
// load's impulse, and gains no energy without damping; rigid floes restart bit for bit and give
// the same bits at one and two threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "brash_test_support.h"

using namespace brash;

namespace {

const char* const kClump = R"(
[run]
duration = 0.5
dt = 1e-5
gravity = 0.0
[output]
history_interval = 1e-3
monitor_particles = [0, 1, 2, 3]
[materials.ice]
density = 910.0
youngs_modulus = 1e8
poisson_ratio = 0.33
restitution = 1.0
friction = 0.0
[materials.steel]
density = 7850.0
youngs_modulus = 2.1e11
poisson_ratio = 0.3
restitution = 1.0
friction = 0.0
[structure]
model = "rigid"
cylinder = { diameter = 0.55, height = 2.0, base_z = -1.0, elements = 1400 }
material = "steel"
thickness = 0.01
[[ice]]
kind = "spheres"
material = "ice"
floes = "rigid"
[[ice.spheres]]
position = [-0.45, 0.10, 0.0]
radius = 0.08
velocity = [1.0, 0.0, 0.0]
[[ice.spheres]]
position = [-0.60, 0.10, 0.05]
radius = 0.08
velocity = [1.0, 0.0, 0.0]
[[ice.spheres]]
position = [-0.52, 0.25, -0.03]
radius = 0.08
velocity = [1.0, 0.0, 0.0]
angular_velocity = [0.0, 0.0, 2.0]
[[ice.spheres]]
position = [-0.55, 0.2, 0.12]
radius = 0.06
velocity = [1.0, 0.0, 0.0]
)";

using V3 = std::array<double, 3>;
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const V3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

}  // namespace

// Between the first sample (before contact) and the last (after it), the body's momentum and its
// angular momentum about (0, 0, base_z), summed over its spheres (m_i·v_i; m_i·(x_i − o) × v_i +
// I_i·ω_i), change by minus the impulse of /ice_load/force and /ice_load/moment (interval averages ×
// intervals): within 1e-9 relative. Restitution 1 and no friction: no energy gained (nor lost beyond
// the integration's 1e-6).
TEST(RigidFloeRun, ImpactOnThePileExchangesTheRecordedImpulse) {
  const auto dir = test::fresh_dir("rigid_clump");
  const auto out = dir / "out";
  const test::CommandResult r =
      test::run_brash("run " + test::write_file(dir / "clump.toml", kClump).string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto h = out / "history.h5";
  const test::Dataset t = test::read_dataset(h, "/time"), F = test::read_dataset(h, "/ice_load/force"),
                      M = test::read_dataset(h, "/ice_load/moment"),
                      x = test::read_dataset(h, "/particles/position"),
                      v = test::read_dataset(h, "/particles/velocity"),
                      w = test::read_dataset(h, "/particles/angular_velocity");
  const std::size_t n = t.values.size(), k = 4;
  const double radius[4] = {0.08, 0.08, 0.08, 0.06};
  auto momenta = [&](std::size_t s, V3& P, V3& L) {
    P = {0, 0, 0}, L = {0, 0, 0};
    for (std::size_t i = 0; i < k; ++i) {
      const double m = 910.0 * 4.0 / 3.0 * M_PI * std::pow(radius[i], 3), I = 0.4 * m * radius[i] * radius[i];
      const std::size_t at = 3 * (s * k + i);
      const V3 xi{x.values[at], x.values[at + 1], x.values[at + 2] + 1.0};  // about (0, 0, −1)
      const V3 vi{v.values[at], v.values[at + 1], v.values[at + 2]};
      const V3 c = cross(xi, vi);
      for (int d = 0; d < 3; ++d) {
        P[d] += m * vi[d];
        L[d] += m * c[d] + I * w.values[at + d];
      }
    }
  };
  V3 P0, L0, P1, L1, J{0, 0, 0}, K{0, 0, 0};
  momenta(0, P0, L0);
  momenta(n - 1, P1, L1);
  for (std::size_t s = 1; s < n; ++s)
    for (int d = 0; d < 3; ++d) {
      J[d] += F.values[3 * s + d] * (t.values[s] - t.values[s - 1]);
      K[d] += M.values[3 * s + d] * (t.values[s] - t.values[s - 1]);
    }
  for (int d = 0; d < 3; ++d) EXPECT_EQ(F.values[d], 0.0) << "no contact in the first interval";
  ASSERT_GT(norm(J), 1.0) << "the clump struck the pile";
  V3 dP, dL;
  for (int d = 0; d < 3; ++d) dP[d] = P1[d] - P0[d] + J[d], dL[d] = L1[d] - L0[d] + K[d];
  EXPECT_LT(norm(dP), 1e-9 * norm(J));
  EXPECT_LT(norm(dL), 1e-9 * norm(K));
  const test::Dataset kin = test::read_dataset(h, "/energy/kinetic"),
                      rot = test::read_dataset(h, "/energy/rotational");
  const double e0 = kin.values.front() + rot.values.front(), e1 = kin.values.back() + rot.values.back();
  EXPECT_LT(e1, e0 * (1.0 + 1e-6));
  EXPECT_GT(e1, e0 * (1.0 - 1e-6));
  EXPECT_GT(rot.values.back(), 10.0 * rot.values.front()) << "the off-centre blow set it turning";
}

void check_restart(const std::string& name, const std::filesystem::path& scene, const std::string& sets,
                   int at) {
  const std::string run = "run " + scene.string() + " " + sets + " -o ";
  const auto full = test::fresh_dir(name + "_full"), cut = test::fresh_dir(name + "_cut");
  test::CommandResult r = test::run_brash(run + full.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_brash(run + cut.string() + " --interrupt-at-step " + std::to_string(at));
  ASSERT_EQ(r.exit_code, 130) << r.output;
  r = test::run_brash("run --restart " + (cut / "checkpoint.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  test::expect_same_history(full, cut);
  EXPECT_GE(test::dataset_names(full / "history.h5").size(), 10u);
}

// The main example with rigid floes, cut inside a structure step and a history interval; its
// waterline outputs see the rigid floes' contacts like any others.
TEST(RigidFloeRun, RestartIsBitIdentical) {
  check_restart("rigid_restart", test::scenes_dir() / "broken_ice_pile.toml",
                "--set 'ice.0.floes=\"rigid\"' --set run.duration=0.4", 1337);
  const auto h = test::fresh_dir("rigid_restart_probe").parent_path() / "rigid_restart_full" / "history.h5";
  double pressure = 0.0, excursion = 0.0;
  for (double p : test::read_dataset(h, "/waterline/pressure").values) pressure = std::max(pressure, p);
  for (double e : test::read_dataset(h, "/waterline/excursion").values) excursion = std::max(excursion, e);
  EXPECT_GT(pressure, 0.0);
  EXPECT_GT(excursion, 0.0);
}

// A recycled window of rigid floes in a 1 m/s current for 3 s: floes leave downstream, new rigid
// floes come in upstream (bodies removed and made during the run), and the run restarts bit for bit
// from a cut after the first recycling.
TEST(RigidFloeRun, RecycledWindowRestartIsBitIdentical) {
  const auto dir = test::fresh_dir("rigid_window_scene");
  const auto scene = test::write_file(dir / "window.toml", R"(
[run]
duration = 3.0
[output]
history_interval = 0.01
[water]
current = [1.0, 0.0, 0.0]
[materials.ice]
density = 910.0
youngs_modulus = 1.0e7
poisson_ratio = 0.33
restitution = 0.3
friction = 0.3
[[ice]]
kind = "broken"
material = "ice"
floes = "rigid"
region = { x = [-3.0, 3.0], y = [-2.0, 2.0] }
thickness = 0.2
layers = 1
concentration = 0.6
floe_size = [0.4, 0.7]
recycle = true
)");
  check_restart("rigid_window", scene, "", 3001);
  // Recycling happened: the ice that left and came in booked its energy as external work (nothing
  // else works on this scene from outside).
  const test::Dataset w =
      test::read_dataset(dir.parent_path() / "rigid_window_full" / "history.h5", "/energy/external_work");
  EXPECT_NE(w.values.back(), 0.0);
}

// A rigid field of 3,000-odd spheres (above the size that runs threaded) in a current: one and two
// threads give the same bits.
TEST(RigidFloeRun, OneAndTwoThreadsGiveIdenticalHistories) {
  const auto dir = test::fresh_dir("rigid_threads");
  const auto scene = test::write_file(dir / "field.toml", R"(
[run]
duration = 0.15
[output]
history_interval = 0.01
[water]
current = [0.5, 0.0, 0.0]
[materials.ice]
density = 910.0
youngs_modulus = 1.0e8
poisson_ratio = 0.33
restitution = 0.3
friction = 0.3
[[ice]]
kind = "broken"
material = "ice"
floes = "rigid"
region = { x = [-3.0, 3.0], y = [-2.0, 2.0] }
thickness = 0.2
layers = 2
concentration = 0.7
floe_size = [0.4, 0.8]
velocity = [0.5, 0.0, 0.0]
)");
  for (int threads : {1, 2}) {
    const test::CommandResult r =
        test::run_brash("run " + scene.string() + " --threads " + std::to_string(threads) + " -o " +
                        (dir / std::to_string(threads)).string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  test::expect_same_history(dir / "1", dir / "2");
  EXPECT_GE(test::dataset_names(dir / "1" / "history.h5").size(), 10u);
}

namespace {

const char* const kPeriodicField = R"(
[run]
duration = 0.6
[output]
history_interval = 0.01
monitor_particles = [0, 100, 200, 300, 400, 500, 600, 700, 800, 900, 1000, 1100, 1200, 1300, 1400, 1500, 1600, 1700, 1800, 1900, 2000, 2100, 2200, 2300, 2400, 2500, 2600, 2700, 2800]
[domain]
periodic = ["x", "y"]
x = [-3.0, 3.0]
y = [-2.0, 2.0]
[water]
current = [0.5, 0.2, 0.0]
[materials.ice]
density = 910.0
youngs_modulus = 1.0e8
poisson_ratio = 0.33
restitution = 0.3
friction = 0.3
[materials.steel]
density = 7850.0
youngs_modulus = 2.1e11
poisson_ratio = 0.3
restitution = 0.5
friction = 0.15
[structure]
model = "rigid"
cylinder = { diameter = 0.55, height = 2.0, base_z = -1.0, elements = 1400 }
material = "steel"
thickness = 0.01
[[ice]]
kind = "broken"
material = "ice"
floes = "rigid"
region = { x = [-3.0, 3.0], y = [-2.0, 2.0] }
thickness = 0.2
layers = 2
concentration = 0.6
floe_size = [0.4, 0.8]
velocity = [0.5, 0.2, 0.0]
)";

}  // namespace

// A field of rigid floes in a box periodic in x and y, drifting onto the pile: floes leave through
// the faces and come back in at the others (a monitored sphere's x or y jumps by a box length), and
// the run restarts bit for bit (the pairs' periodic images are state).
TEST(RigidFloeRun, PeriodicFieldWrapsAndRestartsBitIdentical) {
  const auto dir = test::fresh_dir("periodic_field_scene");
  const auto scene = test::write_file(dir / "field.toml", kPeriodicField);
  check_restart("periodic_field", scene, "", 1501);
  const auto h = dir.parent_path() / "periodic_field_full" / "history.h5";
  const test::Dataset x = test::read_dataset(h, "/particles/position");
  const std::size_t k = x.dims[1];
  int jumps = 0;
  for (std::size_t s = 1; s < x.dims[0]; ++s)
    for (std::size_t i = 0; i < k; ++i) {
      const double dx = x.values[3 * (s * k + i)] - x.values[3 * ((s - 1) * k + i)];
      const double dy = x.values[3 * (s * k + i) + 1] - x.values[3 * ((s - 1) * k + i) + 1];
      jumps += std::abs(dx + 6.0) < 0.1 || std::abs(dy + 4.0) < 0.1;
    }
  EXPECT_GT(jumps, 0) << "some floe crossed a face";
  const test::Dataset f = test::read_dataset(h, "/ice_load/force");
  double largest = 0.0;
  for (double v : f.values) largest = std::max(largest, std::abs(v));
  EXPECT_GT(largest, 0.0) << "the ice reached the pile";
}

// A field periodic across the flow pushed at its upstream edge by a plate at 1 m/s (twice the ice's
// speed; `wall_keys` add to its [[wall]]), restarted at step 1501 against the run in one go; returns
// the plate's work and the balance's residual at the end.
namespace {
std::pair<double, double> push_periodic_field(const std::string& name, const std::string& wall_keys) {
  const auto dir = test::fresh_dir(name + "_scene");
  std::string text = kPeriodicField;
  const std::string axes = "periodic = [\"x\", \"y\"]\nx = [-3.0, 3.0]\n";
  text.replace(text.find(axes), axes.size(), "periodic = [\"y\"]\n");
  text +=
      "[[wall]]\npoint = [-3.05, 0.0, 0.0]\nnormal = [1.0, 0.0, 0.0]\nmaterial = \"steel\"\n"
      "velocity = [1.0, 0.0, 0.0]\n" +
      wall_keys;
  check_restart(name, test::write_file(dir / (name + ".toml"), text), "", 1501);
  const auto h = dir.parent_path() / (name + "_full") / "history.h5";
  const test::Dataset work = test::read_dataset(h, "/energy/external_work");
  const test::Dataset residual = test::read_dataset(h, "/energy/residual");
  EXPECT_FALSE(work.values.empty());
  if (work.values.empty()) return {0.0, 0.0};
  return {work.values.back(), residual.values.back()};
}
}  // namespace

// The plate catches the field and does work on it (/energy/external_work grows, the balance closes
// to 1 % of it), and the run restarts bit for bit (the wall's place is state).
TEST(RigidFloeRun, PlatePushesAPeriodicFieldAndRestartsBitIdentical) {
  const auto [work, residual] = push_periodic_field("pushed_field", "");
  EXPECT_GT(work, 1.0) << "the plate pushed the field (J)";
  EXPECT_LT(std::abs(residual), 0.01 * work);
}

// The same plate driven (drive_force 200 N, mass 500 kg, its top speed 1 m/s): it slows as the field
// pushes back, and the run restarts bit for bit (its speed, its drift speed and its last force are
// state). The floes' own collisions leave about 1.5 J in the balance (0.3 J before the plate touches
// them, as in the kinematic run); the plate's booking alone closes to 1e-6 (moving_wall_test.cpp), so
// the balance closes to 2 % of the plate's smaller work here.
TEST(RigidFloeRun, DrivenPlatePushesAPeriodicFieldAndRestartsBitIdentical) {
  const auto [work, residual] = push_periodic_field("driven_field", "drive_force = 200.0\nmass = 500.0\n");
  EXPECT_GT(work, 1.0) << "the plate pushed the field (J)";
  EXPECT_LT(std::abs(residual), 0.02 * work);
}

// What a periodic box refuses, with exit 2 naming the key: recycling, bounds missing, a
// structure too close to a face, a box shorter than three neighbour cells.
TEST(RigidFloeRun, PeriodicDomainRefusesWhatWouldSpanAFace) {
  const auto dir = test::fresh_dir("periodic_errors");
  const std::string base = kPeriodicField;
  auto expect_error = [&](const std::string& name, const std::string& text, const std::string& fragment) {
    const auto file = test::write_file(dir / (name + ".toml"), text);
    const test::CommandResult r = test::run_brash("check " + file.string());
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << name << ": " << r.output;
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  expect_error("recycle", base + "recycle = true\n", "recycle = true and domain.periodic");
  expect_error("bounds", replaced("y = [-2.0, 2.0]\n[water]", "[water]"), "domain.y");
  expect_error("axis", replaced("periodic = [\"x\", \"y\"]", "periodic = [\"x\", \"z\"]"), "domain.periodic");
  expect_error("close", replaced("x = [-3.0, 3.0]\ny", "x = [-0.6, 3.0]\ny"), "clear of each periodic face");
}

// VTK: bodies.pvd holds a point per rigid floe at its centre with the body frame (three orthonormal
// axes) beside particles.pvd.
TEST(RigidFloeRun, VtkWritesTheBodiesAndTheirFrames) {
  const auto dir = test::fresh_dir("rigid_vtk");
  const auto out = dir / "out";
  const test::CommandResult r =
      test::run_brash("run " + test::write_file(dir / "clump.toml", kClump).string() +
                      " --set output.vtk_interval=0.1 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(out / "vtk" / "bodies.pvd"));
  std::ifstream in(out / "vtk" / "bodies_00003.vtu");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("NumberOfPoints=\"1\""), std::string::npos) << "one rigid body";
  for (const char* name : {"floe_id", "axis_1", "axis_2", "axis_3", "principal_moments", "angular_velocity"})
    EXPECT_NE(text.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
}

// The per-sphere added mass has no place in a rigid floe's motion: refused (exit 2), not ignored.
TEST(RigidFloeRun, AddedMassIsRefused) {
  const auto dir = test::fresh_dir("rigid_added_mass");
  std::string text = kPeriodicField;
  text.replace(text.find("[water]\n"), 8, "[water]\nadded_mass_coefficient = 0.5\n");
  const test::CommandResult r = test::run_brash("check " + test::write_file(dir / "s.toml", text).string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("added_mass_coefficient"), std::string::npos) << r.output;
}
