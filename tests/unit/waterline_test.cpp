// Waterline loading (docs/design/PHYSICS.md §4): the sector of a contact, the interval-mean pressure
// Σ F_n·dt / (interval × arc × band), the excursion Σ |v_t|·dt and the abrasion Σ rate(p, T)·Δs,
// on contacts whose forces and slip are given, so each number has a closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "brash/coupling/waterline.h"

using namespace brash;
using coupling::ContactRecord;
using coupling::Vec3;

namespace {

ContactRecord contact_at(double angle_deg, double z, double fn, double slip, double radius = 0.275) {
  ContactRecord c;
  const double a = angle_deg * M_PI / 180.0;
  c.point = Vec3(radius * std::cos(a), radius * std::sin(a), z);
  c.normal = Vec3(std::cos(a), std::sin(a), 0.0);  // outward: the outer skin
  c.normal_force = fn;
  c.slip = Vec3(0.0, 0.0, slip);
  return c;
}

}  // namespace

TEST(Waterline, SectorsPressureExcursionAndAbrasion) {
  coupling::WaterlineSettings s;
  s.z = 0.0;
  s.band = 0.2;
  s.sectors = 36;
  s.outer_radius = 0.275;
  s.ice_temperature = -10.0;
  // rate = 1e-6·(2 + 0.5·p/MPa − 0.1·T) m per m of sliding
  s.law = std::make_shared<coupling::AbrasionLaw>(coupling::AbrasionLaw{
      "linear", [](double p, double T) { return 1e-6 * (2.0 + 0.5 * p / 1e6 - 0.1 * T); }});
  coupling::WaterlineMonitor m(s);
  const auto angles = m.sector_angles();
  ASSERT_EQ(angles.size(), 36u);
  EXPECT_DOUBLE_EQ(angles[0], 5.0);
  EXPECT_DOUBLE_EQ(angles[18], 185.0);
  const double dt = 1e-3;
  const double area = 2.0 * M_PI * 0.275 / 36.0 * 0.2;  // sector arc × band
  // 10 steps with 100 N at 184° sliding at 0.3 m/s, then 10 steps with nothing: the interval mean
  // pressure is half the step pressure.
  for (int k = 0; k < 10; ++k) m.accumulate({contact_at(184.0, 0.05, 100.0, 0.3)}, dt);
  for (int k = 0; k < 10; ++k) m.accumulate({}, dt);
  // Outside the band, on the inner skin, or at another angle: not in sector 18.
  ContactRecord inner = contact_at(184.0, 0.0, 1e6, 1.0);
  inner.normal = -inner.normal;
  m.accumulate({contact_at(184.0, 0.11, 1e6, 1.0), inner}, 0.0);
  const std::vector<double> p = m.take_pressure();
  EXPECT_NEAR(p[18], 0.5 * 100.0 / area, 1e-9 * 100.0 / area);
  for (std::size_t k = 0; k < p.size(); ++k)
    if (k != 18) {
      EXPECT_EQ(p[k], 0.0) << k;
    }
  EXPECT_NEAR(m.excursion()[18], 10 * 0.3 * dt, 1e-15);
  const double p_step = 100.0 / area;
  EXPECT_NEAR(m.abrasion()[18], 1e-6 * (2.0 + 0.5 * p_step / 1e6 + 1.0) * 10 * 0.3 * dt, 1e-18);
  // The next interval starts from zero; excursion and abrasion accumulate.
  m.accumulate({contact_at(359.9, 0.0, 50.0, 0.1)}, dt);
  const std::vector<double> q = m.take_pressure();
  EXPECT_NEAR(q[35], 50.0 / area, 1e-9 * 50.0 / area);
  EXPECT_EQ(q[18], 0.0);
  EXPECT_NEAR(m.excursion()[18], 10 * 0.3 * dt, 1e-15);
}
