#include "sph/terms/wall_effective_stress.h"

#include "sph/physics/wall_stress_extrapolation.h"

namespace sph::terms {

template <int D>
void WallEffectiveStressOf<D>::apply(MixtureOf<D>& mx) {
  const Vec<D> g_soil = mx.has_water ? mx.g * buoyancy_ : mx.g;
  physics::extrapolate_wall_stress(mx.s, mx.soil, mx.rho_s, g_soil, mx.wall_mask, seepage_);
}

template class WallEffectiveStressOf<2>;
template class WallEffectiveStressOf<3>;

}  // namespace sph::terms
