#include "brash/dem/particles.h"

#include "brash/dem/cell_shape.h"

namespace brash::dem {

void ParticleStore::add(const SphereInit& s) {
  id.push_back(s.id);
  x.push_back(s.position);
  v.push_back(s.velocity);
  w.push_back(s.angular_velocity);
  f.push_back(Vec3::Zero());
  t.push_back(Vec3::Zero());
  q.push_back(s.orientation);
  radius.push_back(s.radius);
  inv_mass.push_back(s.fixed || s.mass <= 0.0 ? 0.0 : 1.0 / s.mass);
  inv_inertia.push_back(s.fixed || s.inertia <= 0.0 ? 0.0 : 1.0 / s.inertia);
  material.push_back(s.material);
  floe.push_back(s.floe);
  lattice.push_back(!s.lattice ? kSphereCell : s.hexagonal ? kHexCell : kCubeCell);
  faces.push_back(0);
  rigid.push_back(s.rigid ? 1 : 0);
}

void ParticleStore::permute(const std::vector<int>& order) {
  apply_permutation(id, order);
  apply_permutation(x, order);
  apply_permutation(v, order);
  apply_permutation(w, order);
  apply_permutation(f, order);
  apply_permutation(t, order);
  apply_permutation(q, order);
  apply_permutation(radius, order);
  apply_permutation(inv_mass, order);
  apply_permutation(inv_inertia, order);
  apply_permutation(material, order);
  apply_permutation(floe, order);
  apply_permutation(lattice, order);
  apply_permutation(faces, order);
  apply_permutation(rigid, order);
}

}  // namespace brash::dem
