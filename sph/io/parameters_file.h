#pragma once
// 2.dat: one value per line followed by its name and unit, in the order a FORTRAN
// list-directed READ of one record per line would take them (docs/formats.md).
#include <string>

#include "sph/config/parameters.h"

namespace sph::io {

void write_parameters(const std::string& path, const Parameters& p,
                      const std::string& provenance, const std::string& from = "");
// Reads and checks 2.dat. Fields may be omitted when they have a default; a field that does
// not apply to the file's mode, an unknown name or a bad value is an error naming the line.
// A 2.dat in the book's layout (bare values, io/book_files.h) is read as such, with book_layout
// set and the spacing and tracks derived from the 1.dat beside it.
Parameters read_parameters(const std::string& path);

}  // namespace sph::io
