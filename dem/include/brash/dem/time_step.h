#pragma once
// Time-step estimates (docs/design/PHYSICS.md §1.4).
namespace brash::dem {

struct TimeStepEstimate {
  double omega_max = 0.0;     // rad/s, with the 10 % margin, max of power iteration and pair bounds
  double omega_power = 0.0;   // rad/s, power iteration alone (no margin)
  double omega_pair = 0.0;    // rad/s, largest single-spring bound
  double zeta = 0.0;          // largest damping ratio of the springs
  double dt_crit = 0.0;       // (2/ω_max)(√(1+ζ²) − ζ)
  double contact_time = 0.0;  // t_c at the impact speed (shortest over the candidate contacts)
  double rayleigh = 0.0;      // π R √(ρ/G) / (0.1631ν + 0.8766), smallest over the particles
  double impact_speed = 0.0;  // m/s used for the contact stiffnesses
  int power_iterations = 0;
  long n_springs = 0;       // springs of the power iteration
  long n_body_springs = 0;  // contacts touching a rigid floe (their effective masses; bounds only)
};

// Velocity Verlet's stability limit lowered for damping ratio ζ.
inline double critical_step(double omega_max, double zeta) {
  if (omega_max <= 0.0) return 1.0e300;
  const double s = zeta * zeta + 1.0;
  return (2.0 / omega_max) * (__builtin_sqrt(s) - zeta);
}

}  // namespace brash::dem
