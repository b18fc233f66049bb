#pragma once
// Generated ice of a scene (`kind` = "broken" | "level"; docs/design/INTERFACE.md [[ice]], docs/design/PHYSICS.md §1, §1.2,
// §1.3): the lattice field in a region, kept clear of the structure and the walls, placed at its
// floating equilibrium, moving with the current unless given a velocity, with a pusher on its
// upstream edge if asked.
#include <cstdint>
#include <string>
#include <vector>

#include "brash/app/scene/scene.h"
#include "brash/dem/dem_system.h"
#include "brash/dem/ice_field.h"

namespace brash::app {

// What generated ice keeps clear of: the structure as a vertical cylinder about the z axis (outer
// radius, z range) and the walls.
struct Obstacles {
  bool cylinder = false;
  double radius = 0.0, z_lo = 0.0, z_hi = 0.0;  // outer radius and z range of the shell
  double half_thickness = 0.0;                  // of the shell wall
  std::vector<WallSpec> walls;

  // A sphere at c of radius r within the cylinder's z range and closer to the axis than
  // `reach` + r.
  bool near_axis(const dem::Vec3& c, double r, double reach) const;
  // Overlaps or lies inside the cylinder taken as solid (generated ice), or a wall.
  bool blocks(const dem::Vec3& c, double r) const;
  // Overlaps the shell wall itself (an explicit sphere may sit inside a hollow pile).
  bool overlaps_shell(const dem::Vec3& c, double r) const;
};

struct GeneratedBody {
  dem::LatticeBody lattice;
  dem::FloeField field;
  double z_bottom = 0.0;
};

dem::Vec3 body_velocity(const Scene& scene, const IceSpec& body);
// Bottom of the lattice: the floating equilibrium z_w − (ρ_i/ρ_w)·h with water, −h/2 without.
double body_z_bottom(const Scene& scene, const IceSpec& body);

// The body's ice in `region` (its own region, or a strip of it when recycling), ids from `first_id`,
// floe numbers from `first_floe`, random stream `seed`. Throws InputError naming the body's keys.
GeneratedBody generate_body(const Scene& scene, const IceSpec& body, const dem::Region2& region,
                            std::uint64_t seed, const Obstacles& obstacles, dem::ParticleId first_id,
                            int first_floe, int bond_params_index);

}  // namespace brash::app
