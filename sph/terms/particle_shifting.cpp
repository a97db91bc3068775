#include "sph/terms/particle_shifting.h"

#include "sph/physics/particle_shifting_lind2012.h"

namespace sph::terms {

template <int D>
std::string ParticleShiftingOf<D>::describe() const {
  return "particle shifting A = " + std::to_string(A_).substr(0, 4) + " (Lind 2012)";
}

template <int D>
void ParticleShiftingOf<D>::apply(ProjectionStage stage, ProjectionStepOf<D>& st) {
  if (stage == ProjectionStage::Placement)
    physics::shift_particles(st.s, st.pairs, st.rho, st.s.free_surface, A_, h_, dx_, st.dt, w_dx_);
}

template class ParticleShiftingOf<2>;
template class ParticleShiftingOf<3>;

}  // namespace sph::terms
