// Far-field walls (Wall::far_length > 0, docs/ice-bodies.md "Far-field walls"): a massless plate
// whose speed is s = v₀ + (F̄ − F_p)/Z, Z the impedance of the bonded chains behind it, F̄ the push
// low-passed over τ = far_length/c. A chain of n spheres moving at v₀ with its plate hits a fixed wall:
// - The impedance is the chain's √(k·m) (k = E_b·A/L₀ of its bonds) and τ = far_length/c, exactly.
// - The impact sends a compression wave up the chain carrying F = Z·v₀ (a semi-infinite elastic bar
//   hitting a rigid wall: Graff, Wave Motion in Elastic Solids, 1975, §2.1). A far-field plate lets
//   it leave: after the wave's arrival the plate's push stays at Z·v₀ and the plate stops (1 %); a
//   kinematic plate reflects it, doubling the push to 2·Z·v₀ (1 %), the control that the test can
//   fail.
// - Over times longer than τ the plate acts as a sheet of length far_length = c·τ behind the chain, pushed at
//   v₀ at its far end without reflections: the push grows at Z·v₀/(T + τ) (T the chain's transit
//   time; two springs in series: E·A/(L + c·τ)), the plate at v₀·T/(T + τ), within 1 %; the
//   kinematic plate's push at Z·v₀/T.
// - The energy balance closes (the plate's work booked as a driven wall's): residual below 1e-4 of
//   the work (of the chain's kinetic energy at impact where the plate stops and does little).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "brash/dem/dem_system.h"

using namespace brash::dem;

namespace {

constexpr double kR = 0.05, kRho = 900.0, kEb = 1e9, kV0 = 0.1;
constexpr int kN = 100;
// Contacts 100× stiffer than the bonds, so that the two end contacts add little compliance.
const Material kIce{"ice", kRho, 1e11, 0.3, 0.9, 0.0, false, -5};

double mass() { return kRho * 4.0 / 3.0 * M_PI * kR * kR * kR; }
double bond_k() { return kEb * M_PI * kR * kR / (2.0 * kR); }
double impedance() { return std::sqrt(bond_k() * mass()); }
double transit() { return (kN - 1) * 2.0 * kR / (2.0 * kR * std::sqrt(bond_k() / mass())); }

struct Series {
  std::vector<double> t, push, speed;
  double z = 0.0, tau = 0.0;
  EnergyReport energy;
};

// The chain along x from the plate (x = 0 at t = 0, moving at v₀) to a fixed wall at x = n·2R;
// far_length = c·τ (τ = 0: a kinematic plate); records the plate's push and speed every step until t_end.
Series run(double tau, double t_end) {
  DemSettings ds;
  ds.gravity = Vec3::Zero();
  DemSystem sys({kIce}, ds);
  BondParams bp;
  bp.youngs_modulus = kEb;
  bp.shear_modulus = 0.4 * kEb;
  bp.damping_ratio = 0.0;
  const int p = sys.add_bond_params(bp);
  for (int j = 0; j < kN; ++j) {
    SphereInit s;
    s.id = j;
    s.position = Vec3((2 * j + 1) * kR, 0.0, 0.0);
    s.velocity = Vec3(kV0, 0.0, 0.0);
    s.radius = kR;
    s.mass = mass();
    s.inertia = 0.4 * s.mass * kR * kR;
    sys.add_sphere(s);
  }
  for (int j = 0; j + 1 < kN; ++j) sys.add_bond(BondRequest{j, j + 1, p});
  Wall plate{Vec3::Zero(), Vec3::UnitX(), 0, Vec3(kV0, 0.0, 0.0)};
  plate.far_length = tau * 2.0 * kR * std::sqrt(bond_k() / mass());
  sys.add_wall(plate);
  sys.add_wall(Wall{Vec3(kN * 2.0 * kR, 0.0, 0.0), -Vec3::UnitX(), 0});
  sys.set_dt(0.05 * std::sqrt(mass() / bond_k()));
  sys.initialize();
  Series s;
  s.z = sys.walls()[0].impedance;
  s.tau = sys.walls()[0].relaxation;
  double work = 0.0;
  while (sys.time() < t_end) {
    sys.step();
    s.t.push_back(sys.time());
    const Wall& w = sys.walls()[0];
    if (tau > 0.0) {
      s.push.push_back(w.force.x());
      s.speed.push_back(w.speed);
    } else {  // a kinematic plate's push: its work over the step over its drift
      const double now = sys.energy().external_work;
      s.push.push_back((now - work) / (kV0 * sys.dt()));
      s.speed.push_back(kV0);
      work = now;
    }
  }
  s.energy = sys.energy();
  return s;
}

double mean_over(const Series& s, const std::vector<double>& y, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.t[i] >= t0 && s.t[i] <= t1) sum += y[i], ++n;
  return n ? sum / n : std::nan("");
}

// Least-squares slope of y over [t0, t1].
double slope_over(const Series& s, const std::vector<double>& y, double t0, double t1) {
  double st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.t[i] < t0 || s.t[i] > t1) continue;
    st += s.t[i], sy += y[i], stt += s.t[i] * s.t[i], sty += s.t[i] * y[i], ++n;
  }
  return (n * sty - st * sy) / (n * stt - st * st);
}

}  // namespace

TEST(FarFieldWall, ImpedanceIsTheChainsRootOfStiffnessTimesMassAndTauItsLengthOverC) {
  const Series s = run(1.0, 0.0);
  EXPECT_NEAR(s.z, impedance(), 1e-12 * impedance());
  EXPECT_NEAR(s.tau, 1.0, 1e-12);
}

TEST(FarFieldWall, AnImpactWaveLeavesThroughItAndReflectsFromAKinematicPlate) {
  const double T = transit(), F = impedance() * kV0;
  const Series far = run(1000.0 * T, 2.0 * T), kin = run(0.0, 2.0 * T);
  const double far_push = mean_over(far, far.push, 1.3 * T, 1.9 * T);
  const double kin_push = mean_over(kin, kin.push, 1.3 * T, 1.9 * T);
  std::printf("push after the wave: far-field %.5g N, kinematic %.5g N (Z·v0 = %.5g N)\n", far_push, kin_push,
              F);
  EXPECT_NEAR(far_push, F, 0.01 * F);
  EXPECT_LT(std::abs(mean_over(far, far.speed, 1.3 * T, 1.9 * T)), 0.01 * kV0) << "the plate stopped";
  EXPECT_NEAR(kin_push, 2.0 * F, 0.01 * 2.0 * F);
  // The plate has stopped, so it did little work: the scale is the chain's kinetic energy at impact.
  EXPECT_LT(std::abs(far.energy.residual), 1e-4 * 0.5 * kN * mass() * kV0 * kV0);
}

TEST(FarFieldWall, OverLongTimesItIsASheetOfLengthCTauBehindTheChain) {
  const double T = transit(), tau = 2.0 * T, Z = impedance();
  const Series far = run(tau, 40.0 * T), kin = run(0.0, 40.0 * T);
  const double far_rate = slope_over(far, far.push, 20.0 * T, 40.0 * T);
  const double kin_rate = slope_over(kin, kin.push, 20.0 * T, 40.0 * T);
  std::printf("push rate: far-field %.5g N/s (Z·v0/(T+tau) %.5g), kinematic %.5g N/s (Z·v0/T %.5g)\n",
              far_rate, Z * kV0 / (T + tau), kin_rate, Z * kV0 / T);
  EXPECT_NEAR(far_rate, Z * kV0 / (T + tau), 0.01 * Z * kV0 / (T + tau));
  EXPECT_NEAR(kin_rate, Z * kV0 / T, 0.01 * Z * kV0 / T);
  EXPECT_NEAR(mean_over(far, far.speed, 20.0 * T, 40.0 * T), kV0 * T / (T + tau), 0.01 * kV0 * T / (T + tau));
  EXPECT_LT(std::abs(far.energy.residual), 1e-4 * std::abs(far.energy.external_work));
}

// Without a bonded sheet behind it a far-field wall has no impedance: initialize() refuses it,
// naming the wall.
TEST(FarFieldWall, WithoutBondsBehindItIsRefused) {
  DemSettings ds;
  ds.gravity = Vec3::Zero();
  DemSystem sys({kIce}, ds);
  SphereInit s;
  s.position = Vec3(kR, 0.0, 0.0);
  s.radius = kR;
  s.mass = mass();
  s.inertia = 0.4 * s.mass * kR * kR;
  sys.add_sphere(s);
  Wall plate{Vec3::Zero(), Vec3::UnitX(), 0, Vec3(kV0, 0.0, 0.0)};
  plate.far_length = 10.0;
  sys.add_wall(plate);
  try {
    sys.initialize();
    FAIL() << "a far-field wall without bonds was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wall.0.far_field: no intact bond"), std::string::npos) << e.what();
  }
}
