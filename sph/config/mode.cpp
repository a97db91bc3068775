#include "sph/config/mode.h"

namespace sph {

bool mode_from_code(const std::string& family, long value, Mode& out) {
  if (family == "NNB") {
    if (value == 1) { out = Mode::Water; return true; }
    if (value == 2) { out = Mode::Bingham; return true; }
    if (value == 3) { out = Mode::SoilWater; return true; }
  } else if (family == "EP") {
    if (value == 1) { out = Mode::Elastic; return true; }
    if (value == 2) { out = Mode::DruckerPrager; return true; }
    if (value == 3) { out = Mode::CamClay; return true; }
  }
  return false;
}

bool mode_from_name(const std::string& name, Mode& out) {
  for (Mode m : {Mode::Water, Mode::Bingham, Mode::Elastic, Mode::DruckerPrager, Mode::CamClay,
                 Mode::SoilWater})
    if (name == mode_name(m)) { out = m; return true; }
  return false;
}

}  // namespace sph
