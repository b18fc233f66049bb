#include "brash/dem/restitution_probe.h"

#include <cmath>

#include "brash/dem/dem_system.h"

namespace brash::dem {

ImpactProbe probe_impact(const std::vector<Material>& materials, const ContactSettings& contact,
                         const std::vector<PairOverride>& overrides, int material_a, int material_b,
                         bool wall, double radius, double speed, double dt) {
  DemSettings settings;
  settings.contact = contact;
  settings.gravity = Vec3::Zero();
  DemSystem sys(materials, settings, overrides);
  const double gap = 0.25 * speed * dt;  // contact starts within the first steps
  auto sphere = [&](int material, double x, double v, ParticleId id) {
    SphereInit s;
    s.id = id;
    s.position = Vec3(x, 0.0, 0.0);
    s.velocity = Vec3(v, 0.0, 0.0);
    s.radius = radius;
    s.mass = materials[material].density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    s.inertia = 0.4 * s.mass * radius * radius;
    s.material = material;
    return s;
  };
  if (wall) {
    sys.add_sphere(sphere(material_a, -radius - gap, speed, 0));
    sys.add_wall(Wall{Vec3::Zero(), Vec3(-1.0, 0.0, 0.0), material_b});
  } else {
    sys.add_sphere(sphere(material_a, -radius - 0.5 * gap, 0.5 * speed, 0));
    sys.add_sphere(sphere(material_b, radius + 0.5 * gap, -0.5 * speed, 1));
  }
  sys.set_dt(dt);
  sys.initialize();
  ImpactProbe out;
  bool touched = false;
  const auto& P = sys.particles();
  auto rel_speed = [&]() {
    const int a = sys.index_of(0);
    if (wall) return -P.v[a].x();
    const int b = sys.index_of(1);
    return P.v[b].x() - P.v[a].x();
  };
  auto overlap = [&]() {
    const int a = sys.index_of(0);
    if (wall) return radius + P.x[a].x();
    const int b = sys.index_of(1);
    return 2.0 * radius - (P.x[b].x() - P.x[a].x());
  };
  for (long step = 0; step < 100000000L; ++step) {
    sys.step();
    const double d = overlap();
    if (d > 0.0) {
      touched = true;
      ++out.steps_in_contact;
      out.peak_overlap = std::max(out.peak_overlap, d);
      out.peak_force = std::max(out.peak_force, P.f[sys.index_of(0)].norm());
    } else if (touched) {
      break;
    }
  }
  out.contact_time = double(out.steps_in_contact) * dt;
  out.restitution = rel_speed() / speed;
  return out;
}

}  // namespace brash::dem
