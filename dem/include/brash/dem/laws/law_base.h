#pragma once
// What every contact law shares: the elastic state it returns, its scene parameters, and the
// contact settings it is made from (docs/design/ARCHITECTURE.md "Extension points").
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <string_view>

#include "brash/dem/laws/law_list.h"

namespace brash::dem {

// Elastic state of one normal contact: the elastic force, the normal stiffness S_n used by the
// damper and the time step, the tangential stiffness, and the stored normal elastic energy.
struct NormalElastic {
  double force = 0.0;
  double normal_stiffness = 0.0;
  double tangential_stiffness = 0.0;
  double energy = 0.0;
};

// One scene parameter of a law ([contact] KEY): its fallback (NaN: required with this law), the
// lower bound (open or closed; no upper bound unless `upper` is finite) and a line of doc.
struct LawParameter {
  std::string_view name;
  double fallback = 0.0;
  double lower = 0.0;
  bool lower_open = false;
  std::string_view doc;
  double upper = std::numeric_limits<double>::infinity();
  bool upper_open = false;
};

struct ContactSettings {
  LawKind law = LawKind::hertz;
  std::map<std::string, double> parameters;  // the law's parameters by name (absent: the law's fallback)
  double rolling_friction = 0.0;             // μ_r (Ai et al. 2011, model C); 0 = off
  double rolling_damping = 0.3;              // η_r
  // Lattice cells (free, not of a rigid floe) resist rolling against each other, walls and the
  // structure as the cubes or prisms they stand for: ℓ_r = their half-width R (rolling_lever()).
  bool cell_rolling = true;
  double parameter(std::string_view name, double fallback) const {
    const auto it = parameters.find(std::string(name));
    return it == parameters.end() ? fallback : it->second;
  }
};

}  // namespace brash::dem
