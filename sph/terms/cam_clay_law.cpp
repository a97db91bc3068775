#include "sph/terms/cam_clay_law.h"

#include <algorithm>
#include <cmath>

#include "sph/physics/linear_elastic.h"
#include "sph/terms/constitutive_law_loop.h"
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
CamClayLawOf<D>::CamClayLawOf(const Parameters& p)
    : lambda_(p.mcc_lambda),
      kappa_(p.mcc_kappa),
      M_(p.mcc_M),
      e0_(p.mcc_e0),
      cc_(physics::make_cam_clay(p.mcc_lambda, p.mcc_kappa, p.mcc_M, p.poisson)) {
  cc_.p_min = std::max(1.0, 1e-6 * p.mcc_p0);
}

template <int D>
std::string CamClayLawOf<D>::describe() const {
  return "Jaumann rate + Modified Cam-Clay (4.5.1), lambda " + term_number(lambda_) + ", kappa " +
         term_number(kappa_) + ", M " + term_number(M_) + ", e0 " + term_number(e0_);
}

template <int D>
int CamClayLawOf<D>::update(StressFields& st, const std::vector<physics::VelocityGradientOf<D>>& L,
                            const std::vector<char>& skip, double dt,
                            physics::RotationScheme rotation) const {
  using Stress = physics::StressOf<D>;
  using Strain = physics::StrainOf<D>;
  return jaumann_update_all<D>(
      st, L, skip, dt, rotation,
      [&](int i, const Stress& a, const Strain& de, double& dplastic, bool& yielded) {
        physics::CamClayStateOf<Stress> in;
        in.pc = st.pc[i];
        in.e = st.void_ratio[i];
        in.stress = a;
        const physics::CamClayResultOf<Stress> r = physics::modified_cam_clay_update(cc_, in, de);
        st.pc[i] = r.state.pc;
        st.void_ratio[i] = r.state.e;
        dplastic = r.plastic_shear;
        yielded = r.plastic;
        return r.state.stress;
      });
}

// Per particle: the bulk modulus of the mean stress and void ratio (kappa line), the shear
// modulus of the constant Poisson ratio, at the particle's density.
template <int D>
double CamClayLawOf<D>::wave_speed(const ParticleSetOf<D>& s, const std::vector<double>& rho,
                                   std::vector<double>& c) const {
  return state_wave_speed(s.size(), rho, c, [&](int i) {
    const physics::StressOf<D> st = physics::stress_at<D>(s.stress, i);
    const double K = physics::cam_clay_bulk_modulus(cc_, physics::pressure(st), s.stress.void_ratio[i]);
    return physics::elastic_moduli_from_bulk(K, cc_.poisson);
  });
}

template class CamClayLawOf<2>;
template class CamClayLawOf<3>;

}  // namespace sph::terms
