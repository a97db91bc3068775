#include "sph/terms/wall_guard.h"

#include "sph/physics/wall_penetration_guard.h"

namespace sph::terms {

template <int D>
void WallGuardOf<D>::apply(ProjectionStage stage, ProjectionStepOf<D>& st) {
  if (stage == ProjectionStage::Placement)
    st.report.wall_corrections = physics::guard_wall_penetration(st.s, st.pairs, dx_, 0.25 * dx_);
}

template class WallGuardOf<2>;
template class WallGuardOf<3>;

}  // namespace sph::terms
