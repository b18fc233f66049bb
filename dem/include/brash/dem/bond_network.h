#pragma once
// The bonds of a DemSystem as one type (docs/design/PHYSICS.md §1.2): their parameters and
// constants, the bonds with their reference state, their indices into the particle store and the
// neighbour list, the forces and failures of the current step, and the breaks of the run.
// DemSystem owns one; its bond pass, rebuilds and checkpoints fill and read it.
#include <cstdint>
#include <vector>

#include "brash/dem/bond.h"
#include "brash/dem/types.h"

namespace brash::dem {

// A bond to create between two particles (by id) with parameters `params` (add_bond_params).
struct BondRequest {
  ParticleId a = 0, b = 0;
  int params = 0;
};

struct BondEvent {
  double time = 0.0;
  Vec3 position = Vec3::Zero();
  BondFailure mode = BondFailure::none;
  ParticleId a = 0, b = 0;
};

struct BondNetwork {
  std::vector<BondParams> params;
  std::vector<BondConstants> constants;  // bond_constants(params[k])
  std::vector<BondDampers> dampers;      // per bond, from its spheres' masses (index_bonds)
  std::vector<BondRequest> pending;      // made at initialize() from the positions
  std::vector<Bond> bonds;
  std::vector<std::uint8_t> face_a;  // face of a (its lattice frame) the bond covers
  std::vector<int> ia, ib;           // current particle indices of the two ends
  std::vector<int> slot;             // pair of the neighbour list, or −1
  // Periodic boxes only (else empty): per bond the whole box lengths to add to x[ib] − x[ia] for
  // its minimum image (set at each rebuild, when the particles are wrapped; index_bonds).
  std::vector<Vec3> shift;
  std::vector<BondForces> forces;         // of the current step (zero for broken bonds)
  std::vector<BondFailure> failure;       // failure found in the current step's pass
  std::vector<int> block_breaks;          // per fixed block of bonds: failures found in the pass
  std::vector<int> offsets, entries;      // per particle: 2·bond + (0: is a, 1: is b)
  std::vector<std::uint8_t> pair_bonded;  // per pair of the list: joined by an intact bond
  std::vector<BondEvent> events;
  std::int64_t broken = 0;         // broken bonds still in `bonds`
  std::int64_t broken_total = 0;   // every break of the run
  std::int64_t block_size = 1024;  // bonds per fixed block (block_size, index_bonds)

  std::int64_t n_intact() const { return std::int64_t(bonds.size()) - broken; }
};

}  // namespace brash::dem
