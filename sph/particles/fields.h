#pragma once
// The field registry: the one list of what a particle carries. Each array of the particle set
// is named here once with the runs that hold it (allocation, removal of particles that leave,
// the memory count), and each column a file holds is named here once with its unit, the runs
// that have it, and the files that write it: the state file (FC.DAT, checkpoints,
// RESTART.DAT), MOVE.MGF and STEP.DAT read their columns, their headers and their digits from
// this table, in its order. A new field (a law's state variable, a phase's porosity) is one
// array in ParticleSetOf, one line in for_each_array and one line per column in fields.cpp.
#include <cstddef>
#include <string>
#include <vector>

#include "sph/config/mode.h"
#include "sph/particles/particle_set.h"

namespace sph {

// Which runs hold a field.
enum class FieldGroup {
  Base,          // every run
  Pressure,      // modes with a pressure solve or equation of state (mode_has_pressure)
  Stress,        // modes with a stress (mode_has_stress)
  CamClay,       // EP = 3: preconsolidation pressure and void ratio
  PorePressure,  // the soil-water mode: the excess pore pressure
};

bool mode_holds(Mode mode, FieldGroup group);

// Calls f(array, group, only_3d) for every per-particle array the state stage allocates (all
// but the 1.dat geometry and the scheme's carried acceleration, which have their own rules).
// Set is ParticleSetOf<D> or const ParticleSetOf<D>.
template <class Set, class F>
void for_each_state_array(Set& s, F&& f) {
  using G = FieldGroup;
  f(s.m, G::Base, false);
  f(s.rho, G::Base, false);
  f(s.p, G::Pressure, false);
  f(s.free_surface, G::Pressure, false);
  f(s.pex, G::PorePressure, false);
  auto& t = s.stress;
  for (auto* a : {&t.sxx, &t.syy, &t.szz, &t.sxy, &t.exx, &t.eyy, &t.exy, &t.plastic_strain})
    f(*a, G::Stress, false);
  for (auto* a : {&t.sxz, &t.syz, &t.ezz, &t.exz, &t.eyz}) f(*a, G::Stress, true);
  f(t.pc, G::CamClay, false);
  f(t.void_ratio, G::CamClay, false);
}

// Calls f(array) for the 1.dat geometry and the initial position.
template <class Set, class F>
void for_each_geometry_array(Set& s, F&& f) {
  f(s.id);
  f(s.pmat);
  f(s.pnbf);
  f(s.layer);
  f(s.gauge);
  f(s.x);
  f(s.v);
  f(s.normal);
  f(s.x0);
}

// The files a column is written to.
enum FieldFile : unsigned {
  kStateFile = 1u,  // the state file: every stored field, all digits (io/state_file)
  kMoveFile = 2u,   // MOVE.MGF snapshots (output/move_file)
  kStepFile = 4u,   // STEP.DAT time histories of the tracked particles (output/step_file)
  kVtkFile = 8u,    // the ParaView frames' point data (output/vtk_file; velocity and the
                    // points are written there as vectors)
};

// What a column holds: a real number, an integer (an id, a material), or a 0/1 flag.
enum class ValueKind { Real, Integer, Flag };

// One column: a stored field or one component of it, or a value derived from the fields
// (displacement, speed, the pressure a mode reports).
template <int D>
struct FieldColumn {
  const char* name;
  const char* unit;   // "" for a count or an index (no [unit] in the header)
  FieldGroup group;
  bool only_3d;
  ValueKind kind;
  unsigned files;     // FieldFile bits
  int move_digits;    // significant digits in MOVE.MGF
  int step_digits;    // in STEP.DAT
  double (*get)(const ParticleSetOf<D>&, int);
  void (*set)(ParticleSetOf<D>&, int, double);  // null for a derived column
};

// Every column, in the order the files write them.
template <int D>
const std::vector<FieldColumn<D>>& field_columns();

// The columns `file` writes for `mode`, in the registry's order.
template <int D>
std::vector<const FieldColumn<D>*> columns_of(Mode mode, FieldFile file);

// "name[unit]" (or "name" without a unit), as the table headers write a column.
template <int D>
std::string column_label(const FieldColumn<D>& c);

// The labels of the columns `file` writes for `mode` in `dimension` dimensions, each after a
// space: the rest of a "# columns:" header line.
std::string column_labels(Mode mode, FieldFile file, int dimension);

// Formats rows of columns as text: integers as integers, the others %.Ng with the digits the
// file gives each column, separated by single spaces. A row is written in a few calls, not one
// per value (a 10^5-particle frame of MOVE.MGF has 1.4e6 values): each run of up to eight
// real columns is one snprintf, an integer column a digit loop.
template <int D>
class RowFormat {
 public:
  RowFormat(std::vector<const FieldColumn<D>*> columns, int FieldColumn<D>::*digits);
  // Writes particle i's row (no newline) into buf; returns its length.
  int write(char* buf, std::size_t size, const ParticleSetOf<D>& s, int i) const;

 private:
  static constexpr int kChunk = 8;
  struct Segment {
    int first, count;
    bool integer;        // one integer column
    std::string format;  // the real columns' format, each preceded by a space but the row's first
  };
  std::vector<const FieldColumn<D>*> columns_;
  std::vector<Segment> segments_;
};

}  // namespace sph
