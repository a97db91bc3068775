#include "sph/terms/xsph.h"

#include "sph/physics/xsph_monaghan1992.h"

namespace sph::terms {

template <int D>
std::string XsphOf<D>::describe() const {
  return "XSPH chi = " + std::to_string(chi_).substr(0, 4) + " (2.116)";
}

template <int D>
void XsphOf<D>::apply(ProjectionStage stage, ProjectionStepOf<D>& st) {
  if (stage != ProjectionStage::Motion) return;
  physics::xsph_velocity(st.s, st.pairs, st.rho, *st.vmove, chi_, vhat_);
  st.vmove = &vhat_;
}

template class XsphOf<2>;
template class XsphOf<3>;

}  // namespace sph::terms
