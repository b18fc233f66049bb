// Rolling resistance of lattice cells (docs/physics-choices.md "Rolling resistance of lattice
// cells"; contact_params.h cell_rolling_lever). A cell stands for a cube of ice of half-width R: it
// resists rolling as model C of Ai et al. (2011) with the lever ℓ_r = R in place of μ_r·R* and the
// spring of the cell's face (Jiang, Yu & Harris 2005): a face of width B = 2R carrying k_n uniformly.
// - The kernel: turned at a constant rate, the rolling spring grows as k_r·ω·t with k_r the face's
//   rotational stiffness, summed here over a 2,000 × 2,000 grid of springs k_n/N² at their offsets
//   from the axis (the closed form k_n·B²/12, and the kernel's spring, within 1e-6; the wind-up
//   follows the kernel's spring to 1e-12), and stops at
//   the limit ℓ·F_n (1e-12), where the resultant reaches the face's edge.
// - A spinning cube on a frictionless floor: the mobilised moment R·m·g stops it after
//   t* = I·ω₀/(R·m·g), having turned θ* = I·ω₀²/(2R·m·g), each within 1 %; the energy balance
//   closes (1e-3 of the spin energy). A free sphere, or a cell with cell_rolling off, keeps
//   spinning (exactly).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "brash/dem/contact_kernel.h"
#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

constexpr double kRho = 910.0, kE = 1e8, kNu = 0.3, kR = 0.05, kG = 9.81;

// The rotational stiffness about the face's y axis of a square face of side B whose normal
// stiffness k_n is spread over N × N equal springs at the cells' centres: Σ (k_n/N²)·x².
double face_rotational_stiffness(double kn, double B, int N) {
  double sum = 0.0;
  for (int a = 0; a < N; ++a) {
    const double x = -0.5 * B + (a + 0.5) * B / N;
    sum += N * (kn / (double(N) * N)) * x * x;  // the N springs of column a, all at offset x
  }
  return sum;
}

TEST(CellRolling, KernelSpringIsTheFacesRotationalStiffnessAndStopsAtLeverTimesFn) {
  PairParams pp;
  pp.rolling_damping = 0.3;
  pp.cell_rolling = true;
  ContactBody b;
  b.r_star = 0.5 * kR;
  b.rolling_inertia = 1e-3;
  b.rolling_lever = cell_rolling_lever(pp, true, kR);
  ASSERT_EQ(b.rolling_lever, kR);
  EXPECT_EQ(cell_rolling_lever(pp, false, kR), 0.0);  // not a pair of cells: the pair's μ_r (0)
  const double kn = 2e6, fn = 50.0, dt = 1e-5, w = 2.0;
  const double kr_face = face_rotational_stiffness(kn, 2.0 * kR, 2000);
  EXPECT_NEAR(kr_face, kn * 4.0 * kR * kR / 12.0, 1e-6 * kr_face);  // Jiang et al.'s k_n·B²/12
  const double kr = kFaceRollingCoefficient * kn * kR * kR;
  EXPECT_NEAR(kr, kr_face, 1e-6 * kr_face);
  Vec3 rolling = Vec3::Zero();
  const Vec3 n = Vec3::UnitZ(), wi(w, 0.0, 0.0);
  const int below = int(std::floor(kR * fn / (kr * w * dt))) - 1;
  for (int k = 1; k <= below; ++k) {
    ContactResult out;
    out.normal_force = fn;
    add_rolling_resistance(pp, n, wi, Vec3::Zero(), b, kn, dt, rolling, out);
    ASSERT_NEAR(rolling.norm(), kr * w * dt * k, 1e-12 * kr * w * dt * k) << "step " << k;
  }
  for (int k = 0; k < 10; ++k) {
    ContactResult out;
    out.normal_force = fn;
    add_rolling_resistance(pp, n, wi, Vec3::Zero(), b, kn, dt, rolling, out);
    if (k < 2) continue;  // the last two steps of the wind-up
    EXPECT_NEAR(rolling.norm(), kR * fn, 1e-12 * kR * fn);
    EXPECT_NEAR(out.torque_i.norm(), kR * fn, 1e-12 * kR * fn);  // fully mobilised: no damping
  }
}

struct Spin {
  double stop_time = -1.0, angle = 0.0, spin_energy = 0.0, residual = 0.0, final_spin = 0.0;
};

// A cube (or a sphere, `lattice` false) resting on a frictionless floor, set spinning about x at ω₀
// once it has settled; stepped for `duration` s after that.
Spin spin_on_floor(bool lattice, bool cell_rolling, double w0, double duration) {
  Material m{"ice", kRho, kE, kNu, 0.3, 0.0, false, -5};
  DemSettings s;
  s.gravity = Vec3(0.0, 0.0, -kG);
  s.dt = 2e-6;
  s.skin = 0.005;
  s.contact.cell_rolling = cell_rolling;
  DemSystem sys({m}, s);
  sys.add_wall(Wall{Vec3::Zero(), Vec3::UnitZ(), 0});
  SphereInit c;
  c.id = 0;
  c.radius = kR;
  c.position = Vec3(0.0, 0.0, kR);
  c.mass = kRho * 8.0 * kR * kR * kR;        // the cube of edge 2R
  c.inertia = 2.0 / 3.0 * c.mass * kR * kR;  // m(2R)²/6
  c.lattice = lattice;
  sys.add_sphere(c);
  sys.initialize();
  while (sys.time() < 0.05) sys.step();  // settle on the floor (damped by e = 0.3)
  ParticleStore& P = sys.particles();
  P.w[0] = Vec3(w0, 0.0, 0.0);
  P.v[0] = Vec3::Zero();
  Spin out;
  out.spin_energy = 0.5 * c.inertia * w0 * w0;
  const double e0 = sys.energy().residual;
  const double t0 = sys.time();
  double previous = w0;
  while (sys.time() < t0 + duration) {
    sys.step();
    const double wx = sys.particles().w[0].x();
    if (out.stop_time < 0.0) {  // the angle turned up to the first stop
      out.angle += 0.5 * (previous + std::max(wx, 0.0)) * sys.dt();
      if (wx <= 0.0) out.stop_time = sys.time() - t0;
      previous = wx;
    }
  }
  out.final_spin = sys.particles().w[0].x();
  out.residual = sys.energy().residual - e0;
  return out;
}

// Model C's damper acts, uncapped, while the spring winds up to the limit: at the settled contact it
// takes c_r·M/(k_r·I) ≈ 0.68 rad/s off the spin whatever ω₀ (c_r = 2η_r·√(I_r·k_r)); at ω₀ = 150 rad/s
// that is 0.45 %, inside the tolerance.
TEST(CellRolling, SpinningCubeOnAFloorStopsAtTheMobilisedMomentsClosedForm) {
  const double w0 = 150.0;
  const double m = kRho * 8.0 * kR * kR * kR, inertia = 2.0 / 3.0 * m * kR * kR;
  const double moment = kR * m * kG;
  const double t_stop = inertia * w0 / moment;
  const Spin cube = spin_on_floor(true, true, w0, 1.5 * t_stop);
  ASSERT_GT(cube.stop_time, 0.0) << "the cube kept spinning";
  EXPECT_NEAR(cube.stop_time, t_stop, 0.01 * t_stop);
  // The spring's wind-up adds M/(2k_r) ≈ 7e-4 rad, under 1e-4 of θ*.
  const double theta = inertia * w0 * w0 / (2.0 * moment);
  EXPECT_NEAR(cube.angle, theta, 0.01 * theta);
  EXPECT_LT(std::abs(cube.residual), 1e-3 * cube.spin_energy);
  EXPECT_LT(std::abs(cube.final_spin), 0.01 * w0);
}

TEST(CellRolling, ASphereOrACellWithCellRollingOffKeepsSpinning) {
  const double w0 = 5.0;
  const Spin sphere = spin_on_floor(false, true, w0, 0.05);
  EXPECT_EQ(sphere.final_spin, w0);
  const Spin off = spin_on_floor(true, false, w0, 0.05);
  EXPECT_EQ(off.final_spin, w0);
}

}  // namespace
