#include "sph/terms/term.h"

#include <sstream>

namespace sph::terms {

std::string term_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace sph::terms
