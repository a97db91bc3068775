#include "sph/kernels/kernels.h"

namespace sph::kernels {

namespace {

template <int D>
bool make(const std::string& name, double h, Kernel<D>& out) {
  if (name == "bspline") out = BSpline<D>(h);
  else if (name == "cubic") out = CubicSpline<D>(h);
  else if (name == "gauss") out = Gauss<D>(h);
  else if (name == "supergauss") out = SuperGauss<D>(h);
  else if (name == "exponential") out = Exponential<D>(h);
  else if (name == "wendland") out = Wendland<D>(h);
  else return false;
  return true;
}

}  // namespace

bool make_kernel(const std::string& name, double h, Kernel2& out) { return make(name, h, out); }
bool make_kernel(const std::string& name, double h, Kernel3& out) { return make(name, h, out); }

const char* kernel_names() { return "bspline, cubic, gauss, supergauss, exponential, wendland"; }

}  // namespace sph::kernels
