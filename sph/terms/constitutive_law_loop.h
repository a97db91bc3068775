#pragma once
// The loop every law shares (the laws' .cpp files include it): for each particle not skipped,
// the Jaumann step with the law's pointwise update law(i, rotated stress, strain increment,
// plastic_shear, yielded) -> stress, then the strains. Instantiated by each law with its own
// update, so the loop has no dispatch.
#include <vector>

#include "sph/neighbors/parallel_threshold.h"
#include "sph/particles/particle_set.h"
#include "sph/physics/jaumann_rate.h"
#include "sph/physics/stress_fields.h"
#include "sph/physics/velocity_gradient.h"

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
