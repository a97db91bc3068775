#pragma once
// 2.dat: one value per line followed by its name and unit, in the order a FORTRAN
// list-directed READ of one record per line would take them (docs/formats.md).
#include <string>

#include "sph/config/parameters.h"

namespace sph::io {

void write_parameters(const std::string& path, const Parameters& p,
                      const std::string& provenance);
// Reads and checks 2.dat. Fields may be omitted when they have a default; a field that does
// not apply to the file's mode, an unknown name or a bad value is an error naming the line.
Parameters read_parameters(const std::string& path);

}  // namespace sph::io
