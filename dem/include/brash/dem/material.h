#pragma once
// Materials of particles, walls and structures (docs/design/PHYSICS.md §1.1).
#include <limits>
#include <string>

namespace brash::dem {

struct Material {
  std::string name;
  double density = 0.0;         // kg/m³
  double youngs_modulus = 0.0;  // Pa
  double poisson_ratio = 0.0;   // -
  double restitution = 1.0;     // coefficient of normal restitution, (0, 1]
  double friction = 0.0;        // Coulomb coefficient μ
  bool rigid = false;           // no compliance in contacts (an ideal wall)
  double temperature = -5.0;    // °C, for abrasion laws
  // p_c, Pa: the pressure at which the material crushes locally in a contact (contact_kernel.h,
  // "Crushing"); ∞ = elastic contacts.
  double crushing_pressure = std::numeric_limits<double>::infinity();
  // The area the crushing pressure acts on: the face of the cell a sphere stands for, (2R)²
  // (true), or the spheres' contact area πR*δ (false: Thornton's elastic–plastic sphere).
  bool crushing_face = true;
  // Rate-dependent crushing against a structure (contact_kernel.h, "Rate"): the pressure p_d at the
  // ductile–brittle transition (∞ = none; then crushing_pressure is the brittle branch), the creep
  // speed v_t at p_d, m/s, and the creep exponent n.
  double ductile_pressure = std::numeric_limits<double>::infinity();
  double transition_speed = 0.0;
  double creep_exponent = 3.0;

  // Compliance terms of the effective moduli: (1−ν²)/E and 2(2−ν)(1+ν)/E; zero for a rigid material.
  double normal_compliance() const {
    return rigid ? 0.0 : (1.0 - poisson_ratio * poisson_ratio) / youngs_modulus;
  }
  double shear_compliance() const {
    return rigid ? 0.0 : 2.0 * (2.0 - poisson_ratio) * (1.0 + poisson_ratio) / youngs_modulus;
  }
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

}  // namespace brash::dem
