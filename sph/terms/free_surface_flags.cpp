#include "sph/terms/free_surface_flags.h"

#include "sph/physics/free_surface.h"

namespace sph::terms {

template <int D>
std::string FreeSurfaceByDensityOf<D>::describe() const {
  return "free surface rho < " + std::to_string(beta_).substr(0, 4) + " rho0 (2.115)";
}

template <int D>
void FreeSurfaceByDensityOf<D>::apply(ProjectionStage stage, ProjectionStepOf<D>& st) {
  if (stage == ProjectionStage::FreeSurface)
    physics::flag_free_surface(st.rho, rho0_, beta_, st.s.free_surface);
}

template <int D>
std::string FreeSurfaceByDivergenceOf<D>::describe() const {
  std::string t = "free surface also where";
  if (limit_ > 0) t += " div r < " + term_number(limit_) + " and rho < rho0 (Lee et al. 2008)";
  if (limit_ > 0 && alone_ > 0) t += ", and where";
  if (alone_ > 0) t += " the material alone gives div r < " + term_number(alone_) + " (a particle alone at a wall)";
  return t;
}

template <int D>
void FreeSurfaceByDivergenceOf<D>::apply(ProjectionStage stage, ProjectionStepOf<D>& st) {
  if (stage == ProjectionStage::FreeSurface)
    physics::flag_free_surface_divergence(st.s, st.pairs, st.rho, rho0_, limit_, alone_,
                                          st.s.free_surface);
}

template class FreeSurfaceByDensityOf<2>;
template class FreeSurfaceByDensityOf<3>;
template class FreeSurfaceByDivergenceOf<2>;
template class FreeSurfaceByDivergenceOf<3>;

}  // namespace sph::terms
