#pragma once
// The opening half kick and drift of velocity Verlet over a range of particles, written on the
// particle arrays' components so that the loop runs in SIMD lanes across particles (docs/design/PHYSICS.md
// §1.4):
//
//   v += h·F/m, ω += h·T/I (h = dt/2),  v_pred = v + h·F/m, ω_pred = ω + h·T/I,  x += dt·v,
//   q ← normalize(exp(ω dt/2) ⊗ q)   (cos and sin(a)/a of the half angle a by their series to a⁴
//                                      below a = 0.01, exact to round-off; by cos and sin above)
//
// and the neighbour list's displacement test |x − x_ref|² > limit2.
#include <cstdint>

namespace brash::dem {

struct DriftArrays {
  double* x;               // positions, 3 per particle
  double* v;               // velocities, 3
  double* w;               // angular velocities, 3
  double* q;               // orientations, 4 (Eigen's storage: x, y, z, w)
  double* v_pred;          // velocities predicted at the force time, 3
  double* w_pred;          // 3
  const double* f;         // forces, 3
  const double* t;         // torques, 3
  const double* inv_mass;  // 1 per particle (1/(m + m_a) with added mass)
  const double* inv_inertia;
  const double* x_ref;  // positions at the last neighbour-list build, 3
};

// Particles [begin, end). Returns 1 if some particle moved more than √limit2 from x_ref.
int kick_drift(const DriftArrays& a, std::int64_t begin, std::int64_t end, double dt, double limit2);

}  // namespace brash::dem
