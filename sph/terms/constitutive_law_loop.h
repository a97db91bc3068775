#pragma once
// The definition of jaumann_update_all (terms/constitutive_law.h).
#include "sph/neighbors/parallel_threshold.h"

namespace sph::terms {

template <int D, class Update>
int jaumann_update_all(StressFields& st, const std::vector<physics::VelocityGradientOf<D>>& L,
                       const std::vector<char>& skip, double dt, physics::RotationScheme rotation,
                       Update&& law) {
  using Stress = physics::StressOf<D>;
  using Strain = physics::StrainOf<D>;
  const int n = static_cast<int>(L.size());
  int plastic = 0;
#pragma omp parallel for schedule(static) reduction(+ : plastic) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (skip[i]) continue;
    const Stress s0 = physics::stress_at<D>(st, i);
    double dplastic = 0.0;
    bool yielded = false;
    Stress s1 = physics::jaumann_step(s0, L[i], dt, rotation, [&](const Stress& a, const Strain& de) {
      return law(i, a, de, dplastic, yielded);
    });
    if (!physics::finite(s1)) s1 = s0;   // never reached by the laws; keeps NaN out regardless
    physics::store_stress(st, i, s1);
    physics::add_strain(st, i, physics::strain_rate(L[i]) * dt);
    st.plastic_strain[i] += dplastic;
    plastic += yielded;
  }
  return plastic;
}

}  // namespace sph::terms
