#pragma once
// Analytic plane walls. The normal points into the particles' side. A wall with a velocity moves
// rigidly, without turning: its point is origin + velocity·t (a plate pushing a field's edge).
// A driven wall (drive_force > 0) is a plate of mass `mass` pushed along its velocity's direction e
// by the constant force `drive_force` against what the particles push back with, its speed s along e
// kept within ±|velocity| (docs/ice-bodies.md "Driven walls"): m·ds/dt = F_d − F_p·e, integrated
// as the particles are (leapfrog speeds for the drift, the half-step speed plus half a step of the
// last acceleration at the force time).
// A far-field wall (far_length > 0) stands for a sheet of that length beyond it, pushed at
// |velocity| at its far end (docs/ice-bodies.md "Far-field walls"). Massless, its speed along e is
// s = |velocity| + (F̄ − F_p·e)/Z: Z the sheet's longitudinal impedance, F̄ the push low-passed with
// time constant τ = far_length/c, Z and c those of the bonded chains behind the plate (set at
// initialize()). A disturbance shorter than τ leaves through it as through a viscous boundary
// (Lysmer & Kuhlemeyer 1969, "Finite dynamic model for infinite media", J. Eng. Mech. Div. ASCE
// 95(EM4):859–877); over longer times it is the sheet's spring E·A/far_length in series.
#include "brash/dem/types.h"

namespace brash::dem {

struct Wall {
  Vec3 point = Vec3::Zero();    // where the wall is now (origin + velocity·t)
  Vec3 normal = Vec3::UnitZ();  // unit
  int material = 0;
  Vec3 velocity = Vec3::Zero();   // m/s; zero: immovable
  Vec3 origin = Vec3::Zero();     // the point at t = 0
  double drive_force = 0.0;       // N; > 0: a driven wall
  double mass = 0.0;              // kg, of a driven wall
  Vec3 direction = Vec3::Zero();  // a driven wall's e (its velocity's at the start)
  double speed_max = 0.0;         // m/s, |velocity| at the start
  Vec3 force = Vec3::Zero();      // a driven wall's force on the particles at the last step
  double speed = 0.0;             // a driven wall's half-step speed along e (its drift over a step);
                                  // `velocity` is then its velocity at the force time
  double far_length = 0.0;        // m; > 0: a far-field wall
  double relaxation = 0.0;        // τ, s, of a far-field wall (initialize())
  double impedance = 0.0;         // Z, N·s/m, of a far-field wall (initialize())
  double far_force = 0.0;         // F̄, N, of a far-field wall

  double distance(const Vec3& x) const { return (x - point).dot(normal); }
  bool far_field() const { return far_length > 0.0; }
  // Its speed follows the particles' push (a driven or a far-field wall).
  bool driven() const { return drive_force > 0.0 || far_field(); }
  bool moving() const { return driven() || velocity.squaredNorm() > 0.0; }
};

}  // namespace brash::dem
