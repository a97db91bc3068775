#pragma once
// Verlet neighbour list with a skin (book 2.5.2.2): candidates within radius + skin are found
// by linked cells and reused until some particle has moved more than skin/2 since the build,
// which guarantees that no pair within `radius` is missed in between.
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/cell_search.h"
#include "sph/neighbors/periodic.h"

namespace sph::neighbors {

template <class V>
class VerletListOf {
 public:
  VerletListOf(double radius, double skin) : radius_(radius), skin_(skin) {}
  // What `skip` drops: every pair of two flagged particles, or only the pairs of two idle ones.
  enum class Skip { Flagged, Idle };
  // Rebuilds the candidates when needed (first call, particle count change, displacement);
  // returns true if it rebuilt. `skip` (optional, one flag per particle): no candidate pair
  // between two flagged particles (walls, in a scheme that never reads wall-wall pairs).
  // With Skip::Idle, only between two idle ones: flagged particles none of whose candidates is
  // unflagged (walls beyond the reach of the material, in a scheme that reads wall-wall pairs
  // only near it). While every particle moves less than skin/2, an idle particle has no
  // unflagged particle within `radius`, and a particle that is not idle keeps its whole row.
  bool update(const std::vector<V>& x, const std::vector<char>* skip = nullptr,
              Skip mode = Skip::Flagged);
  // The idle particles of the last rebuild (all 0 unless it ran with Skip::Idle).
  const std::vector<char>& idle() const { return idle_; }
  void invalidate() { built_ = false; }
  // A domain periodic along x: candidates at the nearest image, displacements across the ends.
  void set_periodic(const PeriodicX& period) { period_ = period; built_ = false; }
  const PeriodicX& periodic() const { return period_; }
  const NeighborRows& candidates() const { return rows_; }
  double radius() const { return radius_; }
  double skin() const { return skin_; }
  long builds() const { return builds_; }

 private:
  double radius_;
  double skin_;
  bool built_ = false;
  long builds_ = 0;
  PeriodicX period_;
  std::vector<V> x_at_build_;
  NeighborRows rows_;
  std::vector<char> idle_;
  double skipped_share_ = 0.0;   // the share of skipped (flagged, or idle) particles at the last build
  CellSearchWork<V> work_;
};

using VerletList = VerletListOf<Vec2>;
using VerletList3 = VerletListOf<Vec3>;

}  // namespace sph::neighbors
