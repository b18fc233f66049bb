#pragma once
// Extension point for contacts with bodies the DEM module does not know (the coupling layer's
// structure surface): called once per step, after the particle–particle and wall forces and before
// the closing half kick. Implementations add to f and t in a fixed order (determinism).
#include <vector>

#include "brash/dem/particles.h"
#include "brash/dem/types.h"

namespace brash::dem {

class ExternalContacts {
 public:
  virtual ~ExternalContacts() = default;
  // v_pred, w_pred: the velocities at the force time (see DemSystem). dt: the DEM step.
  virtual void add_forces(const ParticleStore& particles, const std::vector<Vec3>& v_pred,
                          const std::vector<Vec3>& w_pred, std::vector<Vec3>& f, std::vector<Vec3>& t,
                          double dt) = 0;
  // Stored elastic energy of the current contacts and energy dissipated so far, J.
  virtual double elastic_energy() const = 0;
  virtual double dissipated() const = 0;
  // Of dissipated(): the plastic work of contacts that crush (contact_kernel.h), J.
  virtual double crushed() const { return 0.0; }
  // Largest single-spring bound k·(1/m + ℓ²/I) over particles that can touch the body at the given
  // impact speed (for the time-step estimate), rad²/s².
  // `inv_mass`: per particle the inverse mass to take (a rigid floe's sphere: its body's largest).
  virtual double omega2_bound(const ParticleStore& particles, const std::vector<double>& inv_mass,
                              double impact_speed) const = 0;
};

}  // namespace brash::dem
