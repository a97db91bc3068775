#pragma once
// The input files of the book's own program (ch. 3.2.2), read as they are:
//   2.dat: the particle count, the mode and the eight values of the Parameters window
//          (density, viscosity, gx, gy, total steps, time interval, file output interval,
//          screen output interval), bare values in that order, one or more a line, separated
//          by blanks or commas as a FORTRAN list-directed READ takes them. The Bingham mode
//          (2) needs its yield stress, for which the window has no box: two more values,
//          cohesion [Pa] and friction angle [deg].
//   1.dat: one particle a line, "x y ax ay pmat pnbf": its coordinates, its acceleration
//          (not used: the first step computes it), material (0 = boundary) and the degree-of-
//          freedom flag.
// The spacing, h, wall normals and layers are not in them; model/lattice_spacing.h and
// model/wall_normals.h derive them. docs/formats.md shows both layouts side by side.
#include <string>

#include "sph/config/parameters.h"
#include "sph/particles/particle_set.h"

namespace sph::io {

// True when the first record of the file is a bare number (no name beside it): the book's
// 2.dat. The project's 2.dat has 'value NAME' on every line.
bool is_book_parameters(const std::string& path);
// Reads the book's 2.dat and completes it from the 1.dat beside it (either layout), which the
// book's program always kept together: the spacing is the median nearest-neighbour distance
// of its particles (geometry/lattice_spacing.h), h = 1.2 DX (the project's 2D default), and
// STEP.DAT follows the first and the last material particle (in the book's order, top-left
// and bottom-right: the top and the toe of a column) as tracks 'first' and 'last'. Every
// value is checked where it is read (line and field named), then the physical checks run.
// `off_lattice`, when given, receives the share of particles whose nearest neighbour is more
// than 10 % off the derived spacing.
Parameters read_book_parameters(const std::string& path, double* off_lattice = nullptr);

// True when the first particle line has the book's six fields.
bool is_book_particles(const std::string& path);
// Reads the book's 1.dat: ids 1..N in file order, velocities zero, no gauges; layers and
// normals are left for model/wall_normals. `nonzero_accelerations` counts the lines whose
// ax, ay are not zero (reported: they are not used).
ParticleSet read_book_particles(const std::string& path, int& nonzero_accelerations);

}  // namespace sph::io
