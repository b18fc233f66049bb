#pragma once
// Windowed domain (issue 5, `recycle = true`): ice of a generated body that leaves its region
// downstream is removed, and new floes of the same statistics are generated upstream in strips
// outside the region, one strip ahead, so the window around the structure stays filled. Flow runs
// along x, downstream in the direction of the body's drive (its velocity, or the current).
#include <cstdint>
#include <string>
#include <vector>

#include "brash/app/setup/ice_builder.h"
#include "brash/dem/dem_system.h"

namespace brash::app {

struct IdCounter {
  dem::ParticleId next_id = 0;
  int next_floe = 0;
};

class IceRecycler {
 public:
  // `floe_body[f]` = index of the [[ice]] body owning floe f (grown as strips are added).
  IceRecycler(const Scene& scene, int body, Obstacles obstacles, int bond_params_index, std::uint64_t seed);
  // Removes what left the window and adds a strip upstream when the upstream front has moved in by
  // half a strip. Returns true when particles changed.
  bool apply(dem::DemSystem& system, IdCounter& ids, std::vector<int>& floe_body);
  std::int64_t removed() const { return removed_; }
  std::int64_t inserted() const { return inserted_; }
  // Checkpoints (`prefix` names the recycler): strips made, the front, the counts.
  void archive_state(dem::StateArchive& ar, const std::string& prefix);

 private:
  const Scene& scene_;
  int body_;
  Obstacles obstacles_;
  int bond_params_;
  std::uint64_t seed_;
  double dir_ = 1.0;    // +1: downstream is +x
  double strip_ = 0.0;  // strip length along x
  int strips_ = 0;
  // How far the upstream-most ice lies inside the upstream edge of the region it was generated in (a
  // floe field's edge floes do not reach the region's edge): the next strip starts at that edge.
  double front_offset_ = 0.0;
  bool first_ = true;
  std::int64_t removed_ = 0, inserted_ = 0;
};

}  // namespace brash::app
