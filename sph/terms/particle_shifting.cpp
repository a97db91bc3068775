#include "sph/terms/particle_shifting.h"


namespace sph::terms {

template <int D>
std::string ParticleShiftingOf<D>::describe() const {
  return "particle shifting A = " + std::to_string(A_).substr(0, 4) + " (Lind 2012)" +
         (correct_velocity_ ? ", the velocity by its Taylor step" : ", the velocity kept");
}

template <int D>
void ParticleShiftingOf<D>::apply(ProjectionStage stage, ProjectionStepOf<D>& st) {
  if (stage == ProjectionStage::Placement)
    physics::shift_particles(st.s, st.pairs, st.rho, st.s.free_surface, A_, h_, dx_, st.dt, w_dx_,
                            correct_velocity_, work_);
}

template class ParticleShiftingOf<2>;
template class ParticleShiftingOf<3>;

}  // namespace sph::terms
