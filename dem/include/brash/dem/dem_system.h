#pragma once
// The DEM system: particles, walls, contact law and parameters, neighbour list and contact
// histories, stepped by velocity Verlet (kick–drift–kick) for translation and rotation
// (docs/design/PHYSICS.md §1.1, §1.4; docs/design/ARCHITECTURE.md "The flow of one coupled step").
//
// Determinism: every pair's force is computed once; the first particle of the pair sums it in list
// order at once; the second adds its share at once when it lies in the same fixed block of
// particles (rows run in order within a block), else later from the pair's slot, in pair order;
// reductions run over fixed blocks in a fixed order. A run therefore gives the same bits at any
// OpenMP thread count (same build, same machine).
#include <array>
#include <cstdint>
#include <vector>

#include "brash/dem/block_schedule.h"
#include "brash/dem/bond.h"
#include "brash/dem/bond_network.h"
#include "brash/dem/contact_kernel.h"
#include "brash/dem/contact_law_registry.h"
#include "brash/dem/contact_params.h"
#include "brash/dem/energy.h"
#include "brash/dem/external_contacts.h"
#include "brash/dem/material.h"
#include "brash/dem/neighbor_list.h"
#include "brash/dem/particles.h"
#include "brash/dem/rigid_body.h"
#include "brash/dem/state_archive.h"
#include "brash/dem/time_step.h"
#include "brash/dem/wall.h"
#include "brash/dem/water.h"

namespace brash::dem {

struct ContactBatch;  // contact_batch.h
struct BondBatch;     // bond_batch.h

struct DemSettings {
  ContactSettings contact;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
  double dt = 0.0;      // s; set before stepping
  double skin = 0.0;    // m; 0 → 0.1 × largest diameter
  WaterSettings water;  // buoyancy, drag, added mass (off by default)
  // Periodic axes (domain.periodic): particles and rigid floes leaving a face re-enter at the other
  // (wrapped at each neighbour rebuild; between rebuilds they stray less than the skin past it),
  // contacts and bonds meet across the faces at their minimum image (a bond's image is fixed at each
  // rebuild, BondNetwork::shift).
  Periodic periodic;
};

class DemSystem {
 public:
  DemSystem(std::vector<Material> materials, DemSettings settings, std::vector<PairOverride> overrides = {});

  // 1. Build the system.
  void add_sphere(const SphereInit& s) { particles_.add(s); }
  // A moving wall's origin is set so that it is at w.point now (at t = 0 for a scene's walls).
  // A driven wall (w.drive_force > 0, w.mass > 0, a non-zero velocity) starts at its velocity, as
  // does a far-field wall (w.far_length > 0, a non-zero velocity; its Z and τ are set at initialize()).
  void add_wall(Wall w) {
    w.origin = w.point - w.velocity * time();
    if (w.driven()) {
      if (w.drive_force > 0.0 && w.far_field())
        throw std::invalid_argument("a wall is either driven by a force or a far-field wall, not both");
      if ((w.drive_force > 0.0 && !(w.mass > 0.0)) || !(w.velocity.norm() > 0.0))
        throw std::invalid_argument("a driven wall needs a mass > 0 and a velocity (its top speed)");
      w.speed_max = w.velocity.norm();
      w.direction = w.velocity / w.speed_max;
      w.speed = w.speed_max;
    }
    walls_.push_back(w);
  }
  // Bond parameters (index returned) and bonds; the bonds are made at initialize() from the positions
  // then (L₀ = the distance of the centres).
  int add_bond_params(const BondParams& p);
  void add_bond(const BondRequest& b) { net_.pending.push_back(b); }
  // A constant force on a particle (by id), for load cases; replaces an earlier one.
  void set_applied_force(ParticleId id, const Vec3& force);
  // 2. Neighbour list, first forces, initial energy. Call once before step() and after adding.
  void initialize();
  // 3. One velocity Verlet step of dt.
  void step();

  // During a run (windowed domains): removes the particles with remove[i] != 0 (current order) with
  // their bonds (not counted as broken), or adds particles and bonds; both rebuild the neighbour list.
  // What leaves carries its energy out as (negative) external work: kinetic, rotational, potential,
  // its bonds' and its contacts' springs, and `carried` J more (its contacts with an outside body).
  void remove_particles(const std::vector<std::uint8_t>& remove, double carried = 0.0);
  void insert(const std::vector<SphereInit>& spheres, const std::vector<BondRequest>& bonds);
  // The particles touching a marked one (`mark` by index): overlapping it, or joined to it by an
  // intact bond; pairs (marked index, other index), a pair of two marked ones both ways.
  std::vector<std::array<int, 2>> touching(const std::vector<std::uint8_t>& mark) const;

  // Checkpoints: saves or loads (ar.loading()) the whole dynamic state: particles in their current
  // order, contact and bond histories, the neighbour list with its reference positions, bonds and
  // their events, counters and energy accounts. Load into a system built and initialized from the
  // same scene; it then continues bit for bit as the saved one would have.
  void archive_state(StateArchive& ar);

  void set_dt(double dt);
  // Contacts with an outside body (the structure); not owned; nullptr = none.
  void set_external_contacts(ExternalContacts* external) { external_ = external; }
  double dt() const { return settings_.dt; }
  double time() const;
  std::int64_t step_count() const { return step_; }
  double skin() const { return skin_; }

  // ω_max, dt_crit, t_c and the Rayleigh step for the current spring network (docs/design/PHYSICS.md §1.4):
  // every pair in the neighbour list, every wall within the skin, and for each particle a contact
  // with its like, all at the overlap of an impact at `impact_speed`. `iterations` power iterations,
  // warm-started from the previous estimate's vector.
  TimeStepEstimate estimate_time_step(double impact_speed, int iterations = 50);

  EnergyReport energy() const;
  double max_speed() const;

  const ParticleStore& particles() const { return particles_; }
  ParticleStore& particles() { return particles_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const std::vector<Material>& materials() const { return materials_; }
  const PairTable& pair_table() const { return pairs_; }
  const NeighborList& neighbor_list() const { return list_; }
  std::int64_t n_rebuilds() const { return rebuilds_; }
  // Pairs of the list whose particles lie in different fixed blocks (each keeps a 48 B result slot).
  std::size_t n_cross_pairs() const { return cross_force_.size(); }
  std::int64_t n_contacts() const;
  const std::vector<Bond>& bonds() const { return net_.bonds; }
  const std::vector<BondParams>& bond_params() const { return net_.params; }
  std::int64_t n_bonds_intact() const { return std::int64_t(net_.bonds.size()) - net_.broken; }
  std::int64_t n_bonds_broken() const { return net_.broken_total; }
  const std::vector<BondEvent>& bond_events() const { return net_.events; }
  // Current particle indices of bond k's two ends.
  int bond_index_a(std::size_t k) const { return net_.ia[k]; }
  int bond_index_b(std::size_t k) const { return net_.ib[k]; }
  // The whole box lengths that bring bond k's end b to its minimum image seen from end a (zero
  // without periodic faces): the bond joins x_a and x_b + bond_shift(k).
  Vec3 bond_shift(std::size_t k) const { return net_.shift.empty() ? Vec3::Zero() : net_.shift[k]; }
  const WaterSettings& water() const { return settings_.water; }
  const Periodic& periodic() const { return settings_.periodic; }
  // Index of a particle id in the current (sorted) order, or −1.
  int index_of(ParticleId id) const;
  // Rigid floes: one body per floe id of the spheres added with `rigid`, made at initialize() and
  // insert() (dem/rigid_body.h). Their spheres make no pairs with each other; a bond requested
  // between two of them only covers their faces (water.h); each step sums the spheres' forces and
  // torques onto the body, moves the body and sets the spheres' positions, orientations and
  // velocities from it.
  const std::vector<RigidBody>& bodies() const { return bodies_; }

 private:
  struct PairHistoryCopy {
    std::vector<std::pair<std::uint64_t, int>> keys;  // (id pair, old slot), sorted
    std::vector<Vec3> xi, roll;
    std::vector<double> plastic;
  };
  PairHistoryCopy take_pair_history();
  void rebuild() { rebuild_with(take_pair_history()); }
  void rebuild_with(PairHistoryCopy old);
  void make_pending_bonds();
  void update_rolling();  // rolling_ on where μ_r > 0 or a free lattice cell resists rolling
  void wrap_periodic();   // free spheres and rigid floes (by their centre) back into the box
  // After the list or the bonds changed: index_bonds, then index_cross_pairs.
  void index_list();
  void index_bonds();        // particle indices, pair slots and per-particle adjacency of the bonds
  void index_cross_pairs();  // cross_slot_, cross_offsets_ and the zeroed slots
  // Forces and torques at the current positions; then v += kick_h·F/m_eff (0 at start-up). Bonds
  // advance by `increment_dt` (0 at start-up).
  // The passes are in force_passes.cpp.
  void compute_forces(double kick_h, double increment_dt);
  template <class Law>
  void compute_forces_with(const Law& law, double kick_h, double increment_dt);
  struct ForceStep;  // one call's sizes and settings
  template <class Law>
  void pair_block(const Law& law, const ForceStep& s, std::int64_t b, ContactBatch& B);
  void bond_block(const ForceStep& s, std::int64_t b, BondBatch& BB);
  template <class Law>
  void gather_block(const Law& law, const ForceStep& s, std::int64_t b, ContactBatch& B);
  void record_breaks(double time);
  double released_overlap(int slot) const;  // the plastic overlap a contact released by a bond starts at
  // Clears the face bits bond k covers, on end a and/or end b.
  void clear_bond_faces(std::size_t k, bool on_a, bool on_b);
  double particle_energy(std::size_t i) const;  // kinetic + rotational + gravity + buoyancy
  // Rigid floes (rigid_floes.cpp).
  void make_bodies();                           // a body for each rigid floe without one, by floe id
  void remake_bodies();                         // after a removal: each body from its remaining spheres
  std::vector<int> body_groups() const;         // per particle: its floe id if rigid, else −1
  bool open_bodies(double dt, double limit2);   // half kick, drift, spheres placed; true: rebuild
  bool move_walls(double t, double limit2);     // moving walls to time t; true: rebuild
  void drive_walls(double dt);                  // driven walls' speeds from this step's forces
  void set_far_field_impedances();              // far-field walls' Z and τ from the bonds behind them
  Vec3 driven_wall_force(std::size_t w) const;  // wall w's force on the particles, this step
  void close_bodies(double h);                  // forces summed, half kick, spheres' velocities
  void gather_bodies();                         // each body's force and torque from its spheres
  void archive_bodies(StateArchive& ar);        // the bodies and the spheres' rigid flags (dem_state.cpp)
  // Sphere positions and orientations (with `place`) and velocities from body b; v_pred and w_pred
  // from the velocity `vp` and angular momentum `Lp` predicted for the force time.
  void move_members(const RigidBody& b, bool place, const Vec3& vp, const Vec3& Lp);
  // Bond k's end b at its minimum image seen from end a (x_b itself without periodic faces).
  Vec3 bond_x_b(std::size_t k) const {
    const Vec3& x = particles_.x[std::size_t(net_.ib[k])];
    return net_.shift.empty() ? x : Vec3(x + net_.shift[k]);
  }
  const double* kick_inverse_mass() const {
    return kick_inv_mass_.size() == particles_.size() ? kick_inv_mass_.data() : particles_.inv_mass.data();
  }
  template <class Law>
  double elastic_energy_with(const Law& law) const;

  std::vector<Material> materials_;
  DemSettings settings_;
  PairTable pairs_;
  ContactLaw law_;
  ParticleStore particles_;
  std::vector<Wall> walls_;
  NeighborList list_;
  double skin_ = 0.0;

  ExternalContacts* external_ = nullptr;
  bool rolling_ = false;                  // rolling resistance on (μ_r > 0)
  std::vector<Vec3> pair_xi_;             // per pair of the list: tangential spring ξ
  std::vector<Vec3> pair_roll_;           // per pair: rolling spring moment (only with rolling)
  bool crushing_ = false;                 // a pair has a crushing pressure (local crushing)
  std::vector<double> pair_plastic_;      // per pair: plastic overlap δ_p (only with crushing)
  std::vector<std::uint8_t> pair_touch_;  // 1 while the pair is in contact
  std::vector<int> cross_slot_;           // per pair: its slot if it reaches across blocks, else −1
  std::vector<Vec3> cross_force_,
      cross_torque_j_;              // per slot: force on the first particle, torque on the second
  std::vector<int> cross_offsets_;  // per particle: its slots (as the second particle)
  std::vector<std::vector<ContactHistory>> wall_hist_;  // [wall][particle]
  std::vector<std::vector<std::uint8_t>> wall_touch_;
  std::vector<Vec3> x_ref_;                // positions at the last rebuild
  std::vector<Vec3> wall_ref_;             // wall points at the last rebuild (moving walls)
  std::vector<std::uint64_t> near_walls_;  // bit w: wall w within reach (first 64 walls)
  std::vector<Vec3> v_pred_, w_pred_;      // velocities at the force time (see gather_block)
  std::int64_t block_ = 1024;              // particles per fixed block (block_size, index_cross_pairs)
  std::vector<double> block_sum_;          // fixed-block partial sums (determinism)
  std::vector<double> block_water_, block_ext_, bond_block_;
  std::vector<Vec3> block_wall_force_;  // per block and wall: the driven walls' forces on the particles
  std::vector<double> block_crush_, bond_crush_, bond_fracture_;  // crushing and fracture, the same way
  // The threads' blocks in pass 1, the bond pass and pass 2, by measured time (speed only).
  BlockSchedule pair_schedule_, bond_schedule_, gather_schedule_;

  BondNetwork net_;                // the bonds (docs/design/PHYSICS.md §1.2)
  std::vector<RigidBody> bodies_;  // rigid floes, by floe id
  std::vector<std::pair<ParticleId, Vec3>> applied_;
  std::vector<double> kick_inv_mass_;  // 1/(m + m_a) with added mass; empty otherwise
  double water_work_ = 0.0, external_work_ = 0.0;
  std::vector<int> index_of_id_;
  std::vector<Vec3> power_u_, power_theta_;  // warm start of the power iteration (per particle DOF)
  double time_origin_ = 0.0;                 // time at the last change of dt
  std::int64_t step_origin_ = 0;

  std::int64_t step_ = 0;
  std::int64_t rebuilds_ = 0;
  double dissipated_ = 0.0;
  double crushed_ = 0.0, fracture_ = 0.0;  // of dissipated_: crushing work, energy released by breaks
  double initial_total_ = 0.0;
};

}  // namespace brash::dem
