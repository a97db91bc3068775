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
  return "free surface also where div r < " + term_number(limit_) +
         " and rho < rho0 (Lee et al. 2008)";
}

template <int D>
void FreeSurfaceByDivergenceOf<D>::apply(ProjectionStage stage, ProjectionStepOf<D>& st) {
  if (stage == ProjectionStage::FreeSurface)
    physics::flag_free_surface_divergence(st.s, st.pairs, st.rho, rho0_, limit_,
                                          st.s.free_surface);
}

template <int D>
std::string FreeSurfaceAloneOf<D>::describe() const {
  return "free surface also where the material alone gives div r < " + term_number(limit_) +
         " (a particle alone at a wall)";
}

template <int D>
void FreeSurfaceAloneOf<D>::apply(ProjectionStage stage, ProjectionStepOf<D>& st) {
  if (stage == ProjectionStage::FreeSurface)
    physics::flag_free_surface_alone(st.s, st.pairs, rho0_, limit_, st.s.free_surface);
}

template class FreeSurfaceByDensityOf<2>;
template class FreeSurfaceByDensityOf<3>;
template class FreeSurfaceByDivergenceOf<2>;
template class FreeSurfaceByDivergenceOf<3>;
template class FreeSurfaceAloneOf<2>;
template class FreeSurfaceAloneOf<3>;

}  // namespace sph::terms
