#pragma once
// Strict text-to-number conversions shared by the file readers and the command line: the
// whole string must be one finite number. Return false on failure.
#include <string>

namespace sph {

// Accepts FORTRAN's D exponent (1.0D-3), as list-directed files write it.
bool parse_double(const std::string& s, double& out);
bool parse_long(const std::string& s, long& out);

}  // namespace sph
