#pragma once
// Particle snapshots for ParaView: a VTK XML time series.
//   <dir>/<base>.pvd          the index: <Collection> of <DataSet timestep="T" file="..."/>,
//                             file names relative to the .pvd
//   <dir>/<base>_NNNNN.vtu    one VTK XML UnstructuredGrid per frame (NNNNN = frame 0, 1, ...)
// Each .vtu holds one VTK_VERTEX cell per particle, so ParaView shows the points with every
// filter (Glyph, Threshold on pmat, ...). Points are Float64 x y z [m], z = 0 in 2D. PointData:
//   id, pmat (Int32); velocity [m/s] (Float64, 3 components, vz = 0 in 2D); rho [kg/m3];
//   hydrodynamic modes: p [Pa], free (UInt8, eq. 2.115 free-surface flag);
//   elasto-plastic modes: p [Pa] = -(sxx + syy + szz)/3 (mean pressure, as MOVE.MGF writes it),
//   sxx syy szz sxy [Pa] (3D: also sxz syz; tension positive) and epsp [-] (accumulated plastic strain).
// FieldData TimeValue [s] and step let ParaView show the time of a lone .vtu.
// Arrays are format="binary": inline base64 of a UInt32 byte count followed by the
// little-endian values (VTK's own uncompressed layout, header_type="UInt32"), so one array
// holds at most 4 GiB (about 178 million particles for Points).
// Every file is written through io::AtomicFile: ParaView never reads half a frame or half an
// index.
#include <string>
#include <utility>
#include <vector>

#include "sph/config/mode.h"
#include "sph/particles/particle_set.h"

namespace sph::output {

class VtkSeries {
 public:
  // `mode` chooses the fields, as for MOVE.MGF; the sets written must carry them (pressure for
  // the hydrodynamic modes, stress for the elasto-plastic ones).
  VtkSeries(const std::string& dir, const std::string& base, Mode mode);
  // Writes <dir>/<base>_NNNNN.vtu for the next frame and records its time for the index.
  template <int D>
  void write_frame(const ParticleSetOf<D>& s, long step, double time);
  // Writes (or rewrites) the .pvd index listing every frame written so far with its time; it
  // may be called after each frame so that a killed run still leaves an index ParaView opens.
  void commit();
  int frames() const { return static_cast<int>(frames_.size()); }

 private:
  std::string dir_;
  std::string base_;
  Mode mode_;
  std::vector<std::pair<double, std::string>> frames_;  // time, .vtu file name
};

extern template void VtkSeries::write_frame<2>(const ParticleSetOf<2>&, long, double);
extern template void VtkSeries::write_frame<3>(const ParticleSetOf<3>&, long, double);

}  // namespace sph::output
