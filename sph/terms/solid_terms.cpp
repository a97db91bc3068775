#include "sph/terms/solid_terms.h"

#include "sph/terms/artificial_stress.h"
#include "sph/terms/artificial_viscosity.h"
#include "sph/terms/stress_divergence.h"

namespace sph::terms {

physics::MonaghanViscosity solid_artificial_viscosity(const Parameters& p) {
  return {p.av_alpha, p.av_beta, p.av_eps, p.smoothing_length};
}

template <int D>
TermListOf<D> solid_terms(const Parameters& p, double w_dx,
                          const std::vector<physics::CorrectionMatrix<D>>* corrections) {
  TermListOf<D> t;
  auto add = [&](auto term) { t.push_back(std::move(term)); };
  add(std::make_unique<StressDivergenceOf<D>>(p.stress_divergence == "corrected" ? corrections : nullptr));
  if (p.av_alpha > 0 || p.av_beta > 0)
    add(std::make_unique<ArtificialViscosityOf<D>>(solid_artificial_viscosity(p)));
  if (p.artificial_stress > 0)
    add(std::make_unique<ArtificialStressOf<D>>(physics::ArtificialStress{p.artificial_stress, 4.0, w_dx}));
  return t;
}

template TermListOf<2> solid_terms<2>(const Parameters&, double,
                                      const std::vector<physics::CorrectionMatrix<2>>*);
template TermListOf<3> solid_terms<3>(const Parameters&, double,
                                      const std::vector<physics::CorrectionMatrix<3>>*);

}  // namespace sph::terms
