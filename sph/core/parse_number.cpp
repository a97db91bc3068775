#include "sph/core/parse_number.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace sph {

bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  // FORTRAN list-directed files may write exponents with D (1.0D-3); accept them.
  std::string t = s;
  for (char& c : t)
    if (c == 'D' || c == 'd') c = 'e';
  const char* begin = t.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE) return false;
  if (!std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parse_long(const std::string& s, long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(s.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE) return false;
  out = v;
  return true;
}

}  // namespace sph
