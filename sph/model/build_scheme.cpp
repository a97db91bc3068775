#include "sph/model/build_scheme.h"

#include <stdexcept>

#include "sph/core/error.h"
#include "sph/kernels/kernels.h"
#include "sph/physics/bingham_uzuoka1998.h"
#include "sph/schemes/projection_isph.h"
#include "sph/schemes/soil_water_coupled.h"
#include "sph/schemes/solid_explicit.h"
#include "sph/schemes/weakly_compressible.h"

namespace sph::model {

template <>
std::unique_ptr<schemes::Scheme> build_scheme<2>(const Parameters& p) {
  kernels::Kernel2 kernel;
  if (!kernels::make_kernel(p.kernel, p.smoothing_length, kernel))
    throw InputError({"2.dat", 0, "KERNEL"}, "unknown kernel '" + p.kernel + "'");
  switch (p.mode) {
    case Mode::Water:
      if (p.weakly_compressible()) return std::make_unique<schemes::WeaklyCompressible>(p, kernel);
      return std::make_unique<schemes::ProjectionISPH>(
          p, kernel, schemes::newtonian_viscosity(p.viscosity), "Newtonian");
    case Mode::Bingham:
      return std::make_unique<schemes::ProjectionISPH>(
          p, kernel, physics::bingham_viscosity(p),
          "Bingham, Mohr-Coulomb yield, eta' capped at eta_max (4.6-4.10, Uzuoka 1998)");
    case Mode::Elastic:        // EP = 1
    case Mode::DruckerPrager:  // EP = 2
    case Mode::CamClay:        // EP = 3
      return std::make_unique<schemes::SolidExplicit>(p, kernel);
    case Mode::SoilWater:      // NNB = 3
      return std::make_unique<schemes::SoilWaterCoupled>(p, kernel);
  }
  throw InputError({"2.dat", 0, "mode"},
                   std::string("mode ") + mode_family(p.mode) + "=" +
                       std::to_string(mode_value(p.mode)) + " (" + mode_name(p.mode) +
                       ") is not available in this build");
}

// 3D: every mode, as in 2D.
template <>
std::unique_ptr<schemes::Scheme3> build_scheme<3>(const Parameters& p) {
  kernels::Kernel3 kernel;
  if (!kernels::make_kernel(p.kernel, p.smoothing_length, kernel))
    throw InputError({"2.dat", 0, "KERNEL"}, "unknown kernel '" + p.kernel + "'");
  switch (p.mode) {
    case Mode::Water:
      if (p.weakly_compressible()) return std::make_unique<schemes::WeaklyCompressible3>(p, kernel);
      return std::make_unique<schemes::ProjectionISPH3>(
          p, kernel, schemes::newtonian_viscosity<3>(p.viscosity), "Newtonian");
    case Mode::Bingham:
      return std::make_unique<schemes::ProjectionISPH3>(
          p, kernel, physics::bingham_viscosity<3>(p),
          "Bingham, Mohr-Coulomb yield, eta' capped at eta_max (4.6-4.10, Uzuoka 1998)");
    case Mode::Elastic:
    case Mode::DruckerPrager:
    case Mode::CamClay:
      return std::make_unique<schemes::SolidExplicit3>(p, kernel);
    case Mode::SoilWater:
      return std::make_unique<schemes::SoilWaterCoupled3>(p, kernel);
  }
  throw InputError({"2.dat", 0, "mode"},
                   std::string("mode ") + mode_family(p.mode) + "=" +
                       std::to_string(mode_value(p.mode)) + " (" + mode_name(p.mode) +
                       ") is not available in this build");
}

}  // namespace sph::model
