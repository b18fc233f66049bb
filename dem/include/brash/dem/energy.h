#pragma once
// Energy bookkeeping of the particle system (docs/design/PHYSICS.md §4, "Energy"), J.
namespace brash::dem {

struct EnergyReport {
  double kinetic = 0.0;  // translational
  double rotational = 0.0;
  double elastic = 0.0;        // contact springs (normal, tangential, rolling) and bonds
  double potential = 0.0;      // gravitational (and buoyancy, with water)
  double dissipated = 0.0;     // accumulated: damping, friction, crushing, broken bonds
  double crushing = 0.0;       // of which: plastic work of crushing contacts and yielding bonds
  double fracture = 0.0;       // of which: elastic energy released by bonds as they broke
  double water_work = 0.0;     // accumulated work of water forces on the particles
  double external_work = 0.0;  // accumulated work of pushers and other prescribed motion
  double structure = 0.0;      // kinetic + strain energy of the structure
  double residual = 0.0;       // (total now − work in + dissipated) − total at the start

  double mechanical() const { return kinetic + rotational + elastic + potential + structure; }
};

}  // namespace brash::dem
