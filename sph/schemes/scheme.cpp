#include "sph/schemes/scheme.h"

#include <sstream>

namespace sph::schemes {

std::string term_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace sph::schemes
