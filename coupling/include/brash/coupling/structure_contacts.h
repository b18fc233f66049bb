#pragma once
// Particle–structure contacts (docs/design/PHYSICS.md §3): broad phase on the surface grid, narrow phase sphere–
// triangle, one contact per touched feature (a feature shared by triangles counts once; an edge or
// vertex contact is dropped where an adjacent face — or, for a vertex, an adjacent edge — already
// touches: on flat and convex parts exactly the closest feature stays, concave parts keep several),
// the DEM contact law with the structure's material, and the loads on the structure: equivalent
// nodal forces and moments (statically equivalent to the contacts) and the ice load about a point,
// accumulated as impulses at every DEM step. Tangential history is kept per particle and follows
// the contact to the nearest new contact point (within a radius), so it survives crossing edges.
#include <Eigen/Core>
#include <vector>

#include "brash/coupling/structure_surface.h"
#include "brash/dem/contact_kernel.h"
#include "brash/dem/contact_law_registry.h"
#include "brash/dem/contact_params.h"
#include "brash/dem/external_contacts.h"
#include "brash/dem/state_archive.h"

namespace brash::coupling {

struct ContactRecord {
  dem::ParticleId particle = 0;
  int triangle = 0;
  Vec3 point = Vec3::Zero();   // p, the middle of the overlap
  Vec3 normal = Vec3::Zero();  // n_c, from the structure to the particle
  Vec3 force = Vec3::Zero();   // on the particle
  double normal_force = 0.0;
  double overlap = 0.0;
  Vec3 slip = Vec3::Zero();  // tangential velocity of the particle's contact point relative to the surface
};

class StructureContacts : public dem::ExternalContacts {
 public:
  // `pairs` and `law` as the DEM system uses them; `material` the structure's material index in
  // that table; `moment_origin` the point of the ice-load moment, (0, 0, base_z).
  StructureContacts(const StructureSurface& surface, const dem::PairTable& pairs,
                    const dem::ContactSettings& contact, int material, const Vec3& moment_origin);

  void add_forces(const dem::ParticleStore& particles, const std::vector<Vec3>& v_pred,
                  const std::vector<Vec3>& w_pred, std::vector<Vec3>& f, std::vector<Vec3>& t,
                  double dt) override;
  double elastic_energy() const override { return elastic_; }
  double dissipated() const override { return dissipated_; }
  double crushed() const override { return crushed_; }
  double omega2_bound(const dem::ParticleStore& particles, const std::vector<double>& inv_mass,
                      double impact_speed) const override;

  // Nodal impulse since the last take (6 per node: force·dt and moment·dt), for the structure step,
  // into `out` (of 6 per node; swapped, so that no vector is allocated or copied).
  void take_nodal_impulse(Eigen::VectorXd& out);
  // Ice load since the last take: impulse of force and moment on the structure, the time covered,
  // and per component the largest-magnitude per-step force (signed).
  struct IceLoad {
    Vec3 force_impulse = Vec3::Zero(), moment_impulse = Vec3::Zero(), force_max = Vec3::Zero();
    double duration = 0.0;
  };
  IceLoad take_ice_load();
  // Total impulse of force on the structure since the start (momentum checks).
  const Vec3& total_force_impulse() const { return total_impulse_; }
  // Cells crushed to their centre (docs/failure-laws.md "Crushed-through cells"): a crushing contact's
  // plastic overlap stops at kCrushReach·R, where the contact turns elastic. at_crushing_limit lists,
  // as of the last add_forces, the ids that have reached it and the contact's point on the skin;
  // touching says whether an id touched the structure then; release drops the contacts of ids about
  // to be removed and takes their elastic energy out of elastic_energy(), returning it (J).
  static constexpr double kCrushReach = 0.9;
  struct AtLimit {
    dem::ParticleId id;
    Vec3 point;
  };
  std::vector<AtLimit> at_crushing_limit() const;
  bool touching(dem::ParticleId id) const;
  double release(const std::vector<dem::ParticleId>& ids);
  // A particle found behind the one-sided skin (its id), or −1.
  dem::ParticleId behind_skin() const { return behind_; }
  const std::vector<ContactRecord>& contacts() const { return records_; }
  // Wall-clock seconds spent in add_forces so far.
  double seconds() const { return seconds_; }
  // Checkpoints: contact histories (by particle id), accumulated impulses and energies.
  void archive_state(dem::StateArchive& ar);

 private:
  struct History {
    Vec3 point;                 // the contact point it was taken at
    dem::ContactHistory state;  // the contact law's history (contact_kernel.h)
  };
  struct Scratch;  // a thread's narrow-phase scratch (structure_contacts.cpp)
  template <class Law>
  void evaluate(const Law& law, const dem::ParticleStore& P, const std::vector<Vec3>& v_pred,
                const std::vector<Vec3>& w_pred, double dt);

  const StructureSurface& surface_;
  const dem::PairTable& pairs_;
  dem::ContactLaw law_;
  int material_;
  Vec3 origin_;
  std::vector<std::vector<History>> history_;  // by particle id
  // Per particle id: the triangles within reach R + s of where the list was taken (s = a quarter of
  // R); while the particle stays within s of it and the grid is the same, its candidates are among them.
  struct CandidateList {
    Vec3 x = Vec3::Zero();
    double radius = -1.0;
    std::int64_t generation = -1;
    std::vector<int> listed;
  };
  std::vector<CandidateList> candidate_lists_;
  std::vector<int> near_;                  // particle indices near the surface this step
  std::vector<dem::ParticleId> near_ids_;  // their ids (accumulation order)
  std::vector<double> near_radius_;        // and radii
  struct alignas(64) NearPart {            // a thread's share of near_ (own cache lines)
    std::vector<int> near;
    dem::ParticleId id_max = -1;
  };
  std::vector<NearPart> near_parts_;
  std::vector<dem::ParticleId> with_history_;  // ids whose history is not empty
  std::vector<char> near_mark_;                // by id, scratch of add_forces (all zero between calls)
  std::vector<std::vector<ContactRecord>> per_particle_;
  std::vector<std::vector<dem::ContactResult>> results_;
  std::vector<std::vector<std::array<double, 3>>> bary_;
  std::vector<std::vector<Vec3>> lever_, torque_;
  std::vector<ContactRecord> records_;
  std::vector<double> diss_, crush_;
  std::vector<double> elastic_part_;
  std::vector<int> behind_part_;
  Eigen::VectorXd nodal_impulse_;
  IceLoad ice_;
  Vec3 total_impulse_ = Vec3::Zero();
  double elastic_ = 0.0, dissipated_ = 0.0, crushed_ = 0.0;
  dem::ParticleId behind_ = -1;
  double seconds_ = 0.0;
};

}  // namespace brash::coupling
