#pragma once
// What the waterline monitor needs (docs/design/PHYSICS.md §4): the band, its sectors, the
// structure's outer radius, the ice temperature and the abrasion law.
#include <functional>
#include <memory>
#include <string>

namespace brash::coupling {

// Abrasion depth per metre of ice sliding past (m/m) at contact pressure p (Pa) and ice temperature
// T (°C). Laws are registered by name (waterline.abrasion_law).
struct AbrasionLaw {
  std::string name;
  std::function<double(double pressure, double temperature)> rate;
};

struct WaterlineSettings {
  double z = 0.0, band = 0.2;
  int sectors = 36;
  double outer_radius = 0.0;               // m, for the sector arc 2πR/s and the outer-skin test
  double ice_temperature = -5.0;           // °C
  std::shared_ptr<const AbrasionLaw> law;  // null: no abrasion
};

}  // namespace brash::coupling
