#pragma once
// The particle store: one contiguous array per property (structure of arrays), persistent ids that
// stay with the particles when the store is sorted (docs/design/ARCHITECTURE.md "Data").
#include <cstddef>
#include <cstdint>
#include <vector>

#include "brash/dem/types.h"

namespace brash::dem {

struct SphereInit {
  ParticleId id = 0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  Quat orientation = Quat::Identity();  // a lattice cell's axes (its faces) in the world frame
  double radius = 0.0;
  double mass = 0.0;     // kg; 0 with fixed = true
  double inertia = 0.0;  // kg·m², about any axis (spheres and lattice cells are isotropic)
  int material = 0;
  int floe = -1;           // -1: not part of a floe
  bool lattice = false;    // stands for one cell of a simple-cubic lattice (buoyancy and drag of the cell)
  bool hexagonal = false;  // with lattice: a cell of a hexagonal sheet, a hexagonal prism (cell_shape.h)
  bool fixed = false;      // all 6 DOF held (inverse mass and inertia zero); moves at `velocity`
  bool rigid = false;      // a sphere of a rigid floe (floe ≥ 0): moves with its floe's rigid body
};

class ParticleStore {
 public:
  std::size_t size() const { return id.size(); }
  void add(const SphereInit& s);
  // Reorders every array so that new index k holds what old index order[k] held.
  void permute(const std::vector<int>& order);

  std::vector<ParticleId> id;
  std::vector<Vec3> x, v, w;  // position, velocity, angular velocity
  std::vector<Vec3> f, t;     // force and torque of the current step
  std::vector<Quat> q;        // orientation
  std::vector<double> radius, inv_mass, inv_inertia;
  std::vector<int> material, floe;
  // The CellShape (cell_shape.h): 0 a free sphere, 1 a cubic lattice cell, 2 a hexagonal prism
  // (docs/design/PHYSICS.md §1, "Represented volume").
  std::vector<std::uint8_t> lattice;
  std::vector<std::uint8_t> faces;  // lattice cells: bit k set = face k has an intact bond (cell_shape.h)
  std::vector<std::uint8_t> rigid;  // 1: a sphere of a rigid floe (dem/rigid_body.h)
};

// Reorders any per-particle array as ParticleStore::permute does; `order` may also select a subset
// (the result has order.size() entries).
template <class T>
void apply_permutation(std::vector<T>& values, const std::vector<int>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = values[order[k]];
  values.swap(out);
}

}  // namespace brash::dem
