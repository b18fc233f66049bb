#pragma once
// Measures the restitution a contact realizes at a given time step by running one head-on impact
// through the DemSystem code path (the same kernel, integrator and neighbour list as a run).
#include <vector>

#include "brash/dem/contact_params.h"
#include "brash/dem/material.h"

namespace brash::dem {

struct ImpactProbe {
  double restitution = 0.0;   // rebound / approach relative normal speed
  double peak_force = 0.0;    // N
  double peak_overlap = 0.0;  // m
  double contact_time = 0.0;  // s (step resolution)
  long steps_in_contact = 0;
};

// Sphere of material a and radius r hitting a like-sized sphere of material b (wall = false) or a
// plane wall of material b (wall = true) at relative speed v, without gravity, stepped at dt.
ImpactProbe probe_impact(const std::vector<Material>& materials, const ContactSettings& contact,
                         const std::vector<PairOverride>& overrides, int material_a, int material_b,
                         bool wall, double radius, double speed, double dt);

}  // namespace brash::dem
