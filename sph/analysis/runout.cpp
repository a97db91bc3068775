#include "sph/analysis/runout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "sph/core/error.h"
#include "sph/io/atomic_file.h"

namespace sph::analysis {

namespace {

double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (xs.empty() || x < xs.front() || x > xs.back()) return std::numeric_limits<double>::quiet_NaN();
  auto it = std::lower_bound(xs.begin(), xs.end(), x);
  const std::size_t k = static_cast<std::size_t>(it - xs.begin());
  if (k == 0) return ys[0];
  return ys[k - 1] + (ys[k] - ys[k - 1]) * (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
}

// The flow over the cells of a bed (the bins of a section in 2D, the cells of a map in 3D),
// frame by frame: per cell the depth (the particles' volume over the cell's area, or the top
// of its highest particle, by the measure), the largest speed and rho v^2 of the frame,
// folded into the maxima over the frames, the first arrival and the last depth.
struct FlowCells {
  FlowCells(const std::vector<double>& bed_z, const DepthMeasure& measure, double cell_area)
      : by_volume(measure.kind == DepthMeasure::Kind::Volume), area(cell_area), bed(bed_z),
        top(bed.size()), vmax(bed.size()), pmax(bed.size()), volume(bed.size()),
        depth0(bed.size(), 0.0), max_depth(bed.size(), 0.0), max_speed(bed.size(), 0.0),
        max_pressure(bed.size(), 0.0), arrival(bed.size(), std::numeric_limits<double>::quiet_NaN()),
        last_depth(bed.size(), 0.0), last_reached(bed.size(), 0) {}
  void begin_frame() {
    std::fill(top.begin(), top.end(), -1e300);
    std::fill(vmax.begin(), vmax.end(), 0.0);
    std::fill(pmax.begin(), pmax.end(), 0.0);
    std::fill(volume.begin(), volume.end(), 0.0);
  }
  // A particle in cell c of speed v and density rho whose top (centre plus half a spacing) is
  // at z_top.
  void add(std::size_t c, double z_top, double v, double rho) {
    top[c] = std::max(top[c], z_top);
    vmax[c] = std::max(vmax[c], v);
    pmax[c] = std::max(pmax[c], rho * v * v);
  }
  // A share of a particle's volume to cell c.
  void add_volume(std::size_t c, double v) { volume[c] += v; }
  bool usable(std::size_t c) const { return std::isfinite(bed[c]); }
  void end_frame(double time, bool first) {
    for (std::size_t c = 0; c < bed.size(); ++c) {
      const bool reached = top[c] > -1e299 && usable(c);
      const double depth = !usable(c) ? 0.0
                           : by_volume ? volume[c] / area
                           : reached   ? std::max(0.0, top[c] - bed[c])
                                       : 0.0;
      if (first) depth0[c] = depth;
      if (depth > 0 && std::isnan(arrival[c])) arrival[c] = time;
      max_depth[c] = std::max(max_depth[c], depth);
      max_speed[c] = std::max(max_speed[c], vmax[c]);
      max_pressure[c] = std::max(max_pressure[c], pmax[c]);
      last_depth[c] = depth;
      last_reached[c] = reached;
    }
  }
  bool by_volume;
  double area;
  std::vector<double> bed, top, vmax, pmax, volume;
  std::vector<double> depth0, max_depth, max_speed, max_pressure, arrival, last_depth;
  std::vector<char> last_reached;   // a particle in the cell in the last frame
};

// The cloud-in-cell share of a particle at fractional cell coordinate f (cell k spans
// [k, k + 1)) between the two cells whose centres bracket it: cell k0 takes w0, k0 + 1 takes
// 1 - w0.
void cic(double f, long& k0, double& w0) {
  const double g = f - 0.5;
  k0 = static_cast<long>(std::floor(g));
  w0 = 1.0 - (g - static_cast<double>(k0));
}

}  // namespace

Runout analyse_runout(const io::ColumnTable& move, const io::ColumnTable* terrain, double bin,
                      double density, const DepthMeasure& measure) {
  const bool three = move.column("z") >= 0;
  const int cx = move.require("x"), cz = move.require(three ? "z" : "y");
  const int cvx = move.require("vx"), cvz = move.require(three ? "vz" : "vy");
  const int cvy = three ? move.require("vy") : -1;
  const int cy = three ? move.require("y") : -1;
  const int cmat = move.require("pmat"), crho = move.column("rho");
  const auto& blocks = move.blocks();
  if (blocks.empty()) throw InputError({move.path(), 0, "frame"}, "holds no frame");
  if (!(bin > 0)) throw InputError({move.path(), 0, "bin"}, "the bin width must be positive");
  Runout r;
  r.three = three;
  auto speed = [&](const std::vector<double>& row) {
    const double vy = cvy >= 0 ? row[cvy] : 0.0;
    return std::sqrt(row[cvx] * row[cvx] + vy * vy + row[cvz] * row[cvz]);
  };
  auto material = [&](const std::vector<double>& row) { return row[cmat] > 0.5; };

  // Direction of motion: the mean horizontal displacement from the first to the last frame.
  double mean0 = 0.0, mean1 = 0.0, ym0 = 0.0, ym1 = 0.0;
  long n0 = 0, n1 = 0;
  for (const auto& row : blocks.front().rows)
    if (material(row)) { mean0 += row[cx]; ym0 += cy >= 0 ? row[cy] : 0.0; ++n0; }
  for (const auto& row : blocks.back().rows)
    if (material(row)) { mean1 += row[cx]; ym1 += cy >= 0 ? row[cy] : 0.0; ++n1; }
  if (n0 == 0) throw InputError({move.path(), 0, "pmat"}, "the first frame holds no material particle");
  r.direction = (n1 == 0 || mean1 / n1 >= mean0 / n0) ? 1 : -1;
  if (three && n1 > 0) {
    const double ex = mean1 / n1 - mean0 / n0, ey = ym1 / n1 - ym0 / n0;
    const double len = std::hypot(ex, ey);
    if (len > 0) { r.dir_x = ex / len; r.dir_y = ey / len; }
  } else if (three) {
    r.dir_x = 1.0;
    r.dir_y = 0.0;
  }
  const double d = r.direction;
  // Position along the direction of motion.
  auto along = [&](const std::vector<double>& row) {
    return three ? r.dir_x * row[cx] + r.dir_y * row[cy] : d * row[cx];
  };
  auto yof = [&](const std::vector<double>& row) { return cy >= 0 ? row[cy] : 0.0; };

  // Section bins over the terrain (TERRAIN.DAT) or over every position the material took.
  std::vector<double> tx, tbed, tsurf;
  if (terrain) {
    const int kx = terrain->require("x"), kb = terrain->require("bed"), ks = terrain->require("surface");
    for (const auto& b : terrain->blocks())
      for (const auto& row : b.rows) {
        tx.push_back(row[kx]);
        tbed.push_back(row[kb]);
        tsurf.push_back(row[ks]);
      }
    if (tx.size() < 2) throw InputError({terrain->path(), 0, "x"}, "needs at least two rows");
    for (std::size_t k = 1; k < tx.size(); ++k)
      if (!(tx[k] > tx[k - 1]))
        throw InputError({terrain->path(), 0, "x"}, "stations must increase from row to row");
  }
  const double x_lo = terrain ? tx.front() : 0.0;
  const long nbins = terrain ? static_cast<long>(std::ceil((tx.back() - tx.front()) / bin)) : 0;
  r.section.resize(nbins);
  for (long b = 0; b < nbins; ++b) {
    SectionBin& s = r.section[b];
    s.x = x_lo + (b + 0.5) * bin;
    s.bed = interpolate(tx, tbed, std::min(s.x, tx.back()));
    s.surface0 = interpolate(tx, tsurf, std::min(s.x, tx.back()));
  }

  std::vector<double> bin_bed(nbins);
  for (long b = 0; b < nbins; ++b) bin_bed[b] = r.section[b].bed;
  FlowCells cells(bin_bed, measure, bin);
  double peak_mean = 0.0, peak_mean_time = 0.0;
  for (std::size_t f = 0; f < blocks.size(); ++f) {
    const io::TableBlock& blk = blocks[f];
    RunoutFrame fr;
    fr.time = blk.time;
    double best = -1e300, worst = 1e300, sum_v = 0.0;
    long count = 0;
    cells.begin_frame();
    for (const auto& row : blk.rows) {
      if (!material(row)) continue;
      const double v = speed(row), s = along(row);
      if (s > best) { best = s; fr.front_x = row[cx]; fr.front_y = yof(row); fr.front_z = row[cz]; fr.front_speed = v; }
      if (s < worst) { worst = s; fr.rear_x = row[cx]; fr.rear_y = yof(row); fr.rear_z = row[cz]; fr.rear_speed = v; }
      fr.max_speed = std::max(fr.max_speed, v);
      fr.com_x += row[cx];
      fr.com_y += yof(row);
      fr.com_z += row[cz];
      sum_v += v;
      ++count;
      if (nbins) {
        const double f = (row[cx] - x_lo) / bin;
        const long b = static_cast<long>(std::floor(f));
        if (b >= 0 && b < nbins)
          cells.add(b, row[cz] + 0.5 * bin, v, crho >= 0 ? row[crho] : density);
        if (cells.by_volume) {
          // The particle's area (per unit width) between the two bins around it; a share
          // off the section goes to the bin that is on it.
          long b0;
          double w0;
          cic(f, b0, w0);
          const bool in0 = b0 >= 0 && b0 < nbins, in1 = b0 + 1 >= 0 && b0 + 1 < nbins;
          const double sum = (in0 ? w0 : 0.0) + (in1 ? 1.0 - w0 : 0.0);
          if (sum > 0) {
            if (in0) cells.add_volume(b0, measure.particle_volume * w0 / sum);
            if (in1) cells.add_volume(b0 + 1, measure.particle_volume * (1.0 - w0) / sum);
          }
        }
      }
    }
    if (count == 0) continue;  // every particle has left (outflow)
    {
      // The front of the mass: the particle with kMassFraction of the material behind it.
      std::vector<std::pair<double, const std::vector<double>*>> order;
      for (const auto& row : blk.rows)
        if (material(row)) order.push_back({along(row), &row});
      const std::size_t k = static_cast<std::size_t>(
          std::floor(kMassFraction * static_cast<double>(order.size() - 1)));
      std::nth_element(order.begin(), order.begin() + k, order.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      fr.mass_front_x = (*order[k].second)[cx];
      fr.mass_front_y = yof(*order[k].second);
    }
    fr.mean_speed = sum_v / count;
    fr.com_x /= count;
    fr.com_y /= count;
    fr.com_z /= count;
    auto travel = [&](double xa, double ya, double xb, double yb) {
      return three ? r.dir_x * (xb - xa) + r.dir_y * (yb - ya) : d * (xb - xa);
    };
    if (!r.frames.empty()) {
      const RunoutFrame& f0 = r.frames.front();
      fr.front_travel = travel(f0.front_x, f0.front_y, fr.front_x, fr.front_y);
      fr.rear_travel = travel(f0.rear_x, f0.rear_y, fr.rear_x, fr.rear_y);
      fr.mass_front_travel = travel(f0.mass_front_x, f0.mass_front_y, fr.mass_front_x, fr.mass_front_y);
    } else {
      // The crown: the highest material point at the start.
      double zmax = -1e300;
      for (const auto& row : blk.rows)
        if (material(row) && row[cz] > zmax) {
          zmax = row[cz];
          r.crown_x = row[cx];
          r.crown_y = yof(row);
          r.crown_z = row[cz];
        }
    }
    if (fr.front_speed > r.peak_front_speed) { r.peak_front_speed = fr.front_speed; r.peak_front_time = fr.time; }
    if (fr.rear_speed > r.peak_rear_speed) { r.peak_rear_speed = fr.rear_speed; r.peak_rear_time = fr.time; }
    if (fr.max_speed > r.peak_speed) { r.peak_speed = fr.max_speed; r.peak_speed_time = fr.time; }
    if (fr.mean_speed > peak_mean) { peak_mean = fr.mean_speed; peak_mean_time = fr.time; }
    cells.end_frame(fr.time, r.frames.empty());
    r.frames.push_back(fr);
  }
  if (r.frames.empty()) throw InputError({move.path(), 0, "pmat"}, "no frame holds material");
  for (long b = 0; b < nbins; ++b) {
    SectionBin& s = r.section[b];
    s.depth0 = cells.depth0[b];
    s.max_depth = cells.max_depth[b];
    s.max_speed = cells.max_speed[b];
    s.max_pressure = cells.max_pressure[b];
    s.arrival = std::isnan(cells.arrival[b]) ? -1.0 : cells.arrival[b];
    s.final_depth = cells.last_depth[b];
    s.holds_deposit = cells.last_reached[b] != 0;
  }
  const RunoutFrame& first = r.frames.front();
  const RunoutFrame& last = r.frames.back();
  r.runout = last.front_travel;
  r.mass_runout = last.mass_front_travel;
  r.drop = r.crown_z - last.front_z;
  r.reach = three ? std::hypot(last.front_x - r.crown_x, last.front_y - r.crown_y)
                  : d * (last.front_x - r.crown_x);
  r.fahrboeschung_deg = r.reach > 0 ? std::atan2(r.drop, r.reach) * 180.0 / M_PI : 90.0;
  r.com_drop = first.com_z - last.com_z;
  r.com_travel = three ? std::hypot(last.com_x - first.com_x, last.com_y - first.com_y)
                       : d * (last.com_x - first.com_x);
  r.duration = last.time - first.time;
  for (const RunoutFrame& fr : r.frames)
    if (fr.time > peak_mean_time && fr.mean_speed < 0.02 * peak_mean) {
      r.duration = fr.time - first.time;
      break;
    }
  // The deposit: its area over every bin, its length over the bins holding a particle.
  double sum_depth = 0.0;
  long deposit_bins = 0;
  for (const SectionBin& s : r.section) {
    r.deposit_max_depth = std::max(r.deposit_max_depth, s.final_depth);
    sum_depth += s.final_depth;
    if (s.holds_deposit) ++deposit_bins;
  }
  r.deposit_mean_depth = deposit_bins ? sum_depth / deposit_bins : 0.0;
  return r;
}

void write_runout_table(const std::string& path, const Runout& r, const std::string& provenance) {
  io::AtomicFile f(path);
  std::ostream& os = f.stream();
  io::configure_stream(os);
  os << "# " << provenance << "\n";
  os << "# front and rear of the moving mass per frame of MOVE.MGF; travel is horizontal, along "
        "the direction of motion (";
  if (r.three) os << "horizontal unit vector " << r.dir_x << " " << r.dir_y;
  else os << (r.direction > 0 ? "+x" : "-x");
  os << ")\n";
  os << "# columns: time[s] front_x[m] front_z[m] front_travel[m] front_speed[m/s] rear_x[m] "
        "rear_z[m] rear_travel[m] rear_speed[m/s] mean_speed[m/s] max_speed[m/s] com_x[m] "
        "com_z[m]" << (r.three ? " front_y[m] rear_y[m] com_y[m]" : "")
     << " mass_front_x[m] mass_front_travel[m]" << (r.three ? " mass_front_y[m]" : "") << "\n";
  for (const RunoutFrame& fr : r.frames) {
    os << fr.time << " " << fr.front_x << " " << fr.front_z << " " << fr.front_travel << " "
       << fr.front_speed << " " << fr.rear_x << " " << fr.rear_z << " " << fr.rear_travel << " "
       << fr.rear_speed << " " << fr.mean_speed << " " << fr.max_speed << " " << fr.com_x << " "
       << fr.com_z;
    if (r.three) os << " " << fr.front_y << " " << fr.rear_y << " " << fr.com_y;
    os << " " << fr.mass_front_x << " " << fr.mass_front_travel;
    if (r.three) os << " " << fr.mass_front_y;
    os << "\n";
  }
  f.commit();
}

void write_section_table(const std::string& path, const Runout& r, const std::string& provenance) {
  io::AtomicFile f(path);
  std::ostream& os = f.stream();
  io::configure_stream(os);
  os << "# " << provenance << "\n";
  os << "# along the section, bins of one particle spacing; maxima over the frames of MOVE.MGF; "
        "arrival -1: never reached\n";
  os << "# columns: x[m] bed[m] surface0[m] depth0[m] max_depth[m] max_speed[m/s] "
        "max_pressure[Pa] arrival[s] final_depth[m] final_surface[m]"
     << (r.has_post ? " post_surface[m]" : "") << "\n";
  for (const SectionBin& s : r.section) {
    os << s.x << " " << s.bed << " " << s.surface0 << " " << s.depth0 << " " << s.max_depth << " "
       << s.max_speed << " " << s.max_pressure << " " << s.arrival << " " << s.final_depth << " "
       << s.bed + s.final_depth;
    if (r.has_post) os << " " << s.post_surface;
    os << "\n";
  }
  f.commit();
}

HazardMaps hazard_maps(const io::ColumnTable& move, const geometry::Raster& bed, double density,
                       const DepthMeasure& measure) {
  const int cx = move.require("x"), cy = move.require("y"), cz = move.require("z");
  const int cvx = move.require("vx"), cvy = move.require("vy"), cvz = move.require("vz");
  const int cmat = move.require("pmat"), crho = move.column("rho");
  const double dx = bed.cell_x;
  const int cols = bed.cols, rows = bed.rows;
  FlowCells cells(bed.z, measure, std::abs(bed.cell_x * bed.cell_y));
  // Raster row of local row j (from the south edge); raster row 0 is the north edge.
  auto cell = [&](long i, long j) { return static_cast<std::size_t>(rows - 1 - j) * cols + i; };
  bool first = true;
  for (const io::TableBlock& blk : move.blocks()) {
    cells.begin_frame();
    for (const auto& row : blk.rows) {
      if (row[cmat] < 0.5) continue;
      // Local coordinates: column i from the west edge, row j from the south edge; raster
      // row 0 is the north edge.
      const long i = static_cast<long>(std::floor(row[cx] / dx));
      const long j = static_cast<long>(std::floor(row[cy] / dx));
      if (i >= 0 && j >= 0 && i < cols && j < rows) {
        const double v = std::sqrt(row[cvx] * row[cvx] + row[cvy] * row[cvy] + row[cvz] * row[cvz]);
        cells.add(cell(i, j), row[cz] + 0.5 * dx, v, crho >= 0 ? row[crho] : density);
      }
      if (!cells.by_volume) continue;
      // The particle's volume over the four cells around it (bilinear weights), shared among
      // those that are on the grid and hold a bed, so that none is lost at the edges.
      long i0, j0;
      double wx, wy;
      cic(row[cx] / dx, i0, wx);
      cic(row[cy] / dx, j0, wy);
      double w[4] = {wx * wy, (1 - wx) * wy, wx * (1 - wy), (1 - wx) * (1 - wy)};
      const long ci[4] = {i0, i0 + 1, i0, i0 + 1}, cj[4] = {j0, j0, j0 + 1, j0 + 1};
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) {
        if (ci[k] < 0 || cj[k] < 0 || ci[k] >= cols || cj[k] >= rows || !cells.usable(cell(ci[k], cj[k])))
          w[k] = 0.0;
        sum += w[k];
      }
      if (sum > 0)
        for (int k = 0; k < 4; ++k)
          if (w[k] > 0) cells.add_volume(cell(ci[k], cj[k]), measure.particle_volume * w[k] / sum);
    }
    cells.end_frame(blk.time, first);
    first = false;
  }
  HazardMaps h;
  h.bed = bed;
  auto map = [&](const std::vector<double>& values) {
    geometry::Raster r = bed;
    r.z = values;
    return r;
  };
  h.max_depth = map(cells.max_depth);
  h.max_speed = map(cells.max_speed);
  h.max_pressure = map(cells.max_pressure);
  h.arrival = map(cells.arrival);
  h.deposit = map(cells.last_depth);
  h.deposit_cells = map(std::vector<double>(cells.last_reached.begin(), cells.last_reached.end()));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (geometry::Raster* r : {&h.max_depth, &h.max_speed, &h.max_pressure, &h.deposit})
    for (std::size_t c = 0; c < r->z.size(); ++c)
      if (!std::isfinite(bed.z[c])) r->z[c] = nan;
  return h;
}

void write_hazard_table(const std::string& path, const HazardMaps& h, const std::string& provenance) {
  io::AtomicFile f(path);
  std::ostream& os = f.stream();
  io::configure_stream(os);
  os << "# " << provenance << "\n";
  os << "# hazard maps on the grid of BED.tif (map coordinates); arrival NaN: never reached\n";
  os << "# columns: x[m] y[m] bed[m] shade[-] max_depth[m] max_speed[m/s] max_pressure[Pa] "
        "arrival[s] deposit[m]\n";
  const geometry::Raster& b = h.bed;
  const double dx = b.cell_x, dy = std::abs(b.cell_y);
  // The bed at a neighbour of a cell; the cell's own where the neighbour is off the grid or
  // holds no data.
  auto z = [&](int c, int r, double own) {
    if (c < 0 || r < 0 || c >= b.cols || r >= b.rows) return own;
    const double v = b.value(c, r);
    return std::isfinite(v) ? v : own;
  };
  // Light from the north-west (azimuth 315 deg), 45 deg above the horizon.
  const double lx = -0.5, ly = 0.5, lz = std::sqrt(0.5);
  for (int r = 0; r < b.rows; ++r) {
    for (int c = 0; c < b.cols; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * b.cols + c;
      const double own = b.z[k];
      const double gx = (z(c + 1, r, own) - z(c - 1, r, own)) / (2 * dx);
      const double gy = (z(c, r - 1, own) - z(c, r + 1, own)) / (2 * dy);  // rows run south
      const double len = std::sqrt(1 + gx * gx + gy * gy);
      const double shade = std::max(0.0, (-gx * lx - gy * ly + lz) / len);
      os << b.centre_x(c) << " " << b.centre_y(r) << " " << b.z[k] << " " << shade << " "
         << h.max_depth.z[k] << " " << h.max_speed.z[k] << " " << h.max_pressure.z[k] << " "
         << h.arrival.z[k] << " " << h.deposit.z[k] << "\n";
    }
    os << "\n";
  }
  f.commit();
}

std::string runout_summary(const Runout& r) {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "direction %+d\ndirection_x %.4f\ndirection_y %.4f\n"
                "runout_m %.6g\nmass_runout_m %.6g\n"
                "front_travel_m %.6g\nrear_travel_m %.6g\n"
                "crown_x_m %.6g\ncrown_z_m %.6g\n"
                "drop_H_m %.6g\nreach_L_m %.6g\nfahrboeschung_deg %.4g\nH_over_L %.4g\n"
                "com_drop_m %.6g\ncom_travel_m %.6g\n"
                "peak_front_speed_m_s %.4g\npeak_front_time_s %.4g\n"
                "peak_rear_speed_m_s %.4g\npeak_rear_time_s %.4g\n"
                "peak_speed_m_s %.4g\npeak_speed_time_s %.4g\n"
                "duration_s %.4g\n"
                "deposit_max_depth_m %.4g\ndeposit_mean_depth_m %.4g\n",
                r.direction, r.three ? r.dir_x : double(r.direction), r.three ? r.dir_y : 0.0, r.runout, r.mass_runout, r.frames.back().front_travel, r.frames.back().rear_travel,
                r.crown_x, r.crown_z, r.drop, r.reach, r.fahrboeschung_deg,
                r.reach > 0 ? r.drop / r.reach : 0.0, r.com_drop, r.com_travel, r.peak_front_speed,
                r.peak_front_time, r.peak_rear_speed, r.peak_rear_time, r.peak_speed,
                r.peak_speed_time, r.duration, r.deposit_max_depth, r.deposit_mean_depth);
  std::string out = buf;
  if (r.deposit_area >= 0) {
    std::snprintf(buf, sizeof buf, "deposit_area_m2 %.6g\ndeposit_volume_m3 %.6g\n", r.deposit_area,
                  r.deposit_volume);
    out += buf;
  }
  if (r.toe_depth >= 0) {
    std::snprintf(buf, sizeof buf, "deposit_toe_depth_m %.4g\ndeposit_toe_x_m %.6g\n", r.toe_depth, r.toe_x);
    out += buf;
    if (r.three) {
      std::snprintf(buf, sizeof buf, "deposit_toe_y_m %.6g\n", r.toe_y);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, "deposit_toe_travel_m %.6g\n", r.toe_travel);
    out += buf;
  }
  if (r.has_post) {
    const PostFailureFit& f = r.post;
    const char* unit = r.three ? "m2" : "m";
    std::snprintf(buf, sizeof buf,
                  "post_min_depth_m %.4g\npost_rms_m %.4g\npost_max_difference_m %.4g\n"
                  "post_overlap %.4f\npost_extent_sim_%s %.6g\npost_extent_survey_%s %.6g\n",
                  r.post_min_depth, f.rms, f.max_difference, f.overlap, unit, f.extent_sim, unit,
                  f.extent_survey);
    out += buf;
    if (!r.three) {
      std::snprintf(buf, sizeof buf, "post_front_sim_m %.6g\npost_front_survey_m %.6g\n", f.front_sim,
                    f.front_survey);
      out += buf;
    }
  }
  return out;
}

void fit_section_to_profile(Runout& r, const std::vector<Vec2>& profile, double min_depth) {
  std::vector<double> px, pz;
  for (const Vec2& q : profile) {
    px.push_back(q.x);
    pz.push_back(q.y);
  }
  std::vector<double> sim, survey, pos;
  for (SectionBin& s : r.section) {
    const bool inside = s.x >= px.front() && s.x <= px.back();
    s.post_surface = inside ? interpolate(px, pz, s.x) : std::numeric_limits<double>::quiet_NaN();
    sim.push_back(s.final_depth);
    survey.push_back(s.post_surface - s.bed);
    pos.push_back(s.x);
  }
  const double cell = r.section.size() > 1 ? r.section[1].x - r.section[0].x : 0.0;
  r.post = fit_post_failure(sim, survey, pos, cell, min_depth, r.direction);
  r.has_post = true;
  r.post_min_depth = min_depth;
}

geometry::Raster fit_maps_to_raster(Runout& r, const HazardMaps& h, const geometry::Raster& post,
                                    double min_depth) {
  const geometry::Raster& bed = h.bed;
  geometry::Raster diff = bed;
  std::vector<double> sim(bed.z.size()), survey(bed.z.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int row = 0; row < bed.rows; ++row)
    for (int col = 0; col < bed.cols; ++col) {
      const std::size_t c = static_cast<std::size_t>(row) * bed.cols + col;
      const double z = geometry::sample(post, bed.centre_x(col), bed.centre_y(row));
      const bool ok = std::isfinite(z) && std::isfinite(bed.z[c]);
      sim[c] = std::isfinite(h.deposit.z[c]) ? h.deposit.z[c] : 0.0;
      survey[c] = ok ? z - bed.z[c] : nan;
      diff.z[c] = ok ? sim[c] - std::max(survey[c], 0.0) : nan;
    }
  r.post = fit_post_failure(sim, survey, {}, std::abs(bed.cell_x * bed.cell_y), min_depth, 1);
  r.has_post = true;
  r.post_min_depth = min_depth;
  return diff;
}

void deposit_toe(Runout& r, const HazardMaps* h, double depth) {
  const RunoutFrame& f0 = r.frames.front();
  const double ux = r.three ? r.dir_x : static_cast<double>(r.direction), uy = r.three ? r.dir_y : 0.0;
  double best = -std::numeric_limits<double>::infinity();
  auto consider = [&](double x, double y) {
    const double a = ux * x + uy * y;
    if (a > best) {
      best = a;
      r.toe_x = x;
      r.toe_y = y;
    }
  };
  if (h) {
    const geometry::Raster& d = h->deposit;
    for (int row = 0; row < d.rows; ++row)
      for (int col = 0; col < d.cols; ++col)
        if (d.value(col, row) > depth)
          consider((col + 0.5) * d.cell_x, (d.rows - 1 - row + 0.5) * std::abs(d.cell_y));
  } else {
    for (const SectionBin& b : r.section)
      if (b.final_depth > depth) consider(b.x, 0.0);
  }
  r.toe_depth = depth;
  r.toe_travel = std::isfinite(best) ? best - (ux * f0.front_x + uy * f0.front_y) : 0.0;
  if (!std::isfinite(best)) r.toe_x = r.toe_y = std::numeric_limits<double>::quiet_NaN();
}

void section_from_maps(Runout& r, const HazardMaps& h, const geometry::Raster* surface0,
                       const geometry::Raster* post, Vec2 from, Vec2 to, double every) {
  const std::vector<Vec2> bed = geometry::section_samples(h.bed, from, to, every);
  auto along = [&](const geometry::Raster& m) { return geometry::section_samples(m, from, to, every); };
  const std::vector<Vec2> dmax = along(h.max_depth), vmax = along(h.max_speed),
                          pmax = along(h.max_pressure), arr = along(h.arrival), dep = along(h.deposit);
  std::vector<Vec2> s0, ps;
  if (surface0) s0 = along(*surface0);
  if (post) ps = along(*post);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.section.clear();
  for (std::size_t k = 0; k < bed.size(); ++k) {
    if (!std::isfinite(bed[k].y))
      throw InputError({h.bed.path, 0, "section"},
                       "the section line leaves the maps at station " + std::to_string(bed[k].x) + " m");
    SectionBin b;
    b.x = bed[k].x;
    b.bed = bed[k].y;
    b.surface0 = surface0 && std::isfinite(s0[k].y) ? s0[k].y : b.bed;
    b.depth0 = std::max(0.0, b.surface0 - b.bed);
    b.max_depth = dmax[k].y;
    b.max_speed = vmax[k].y;
    b.max_pressure = pmax[k].y;
    b.arrival = std::isfinite(arr[k].y) ? arr[k].y : -1.0;
    b.final_depth = std::isfinite(dep[k].y) ? dep[k].y : 0.0;
    b.post_surface = post ? ps[k].y : nan;
    r.section.push_back(b);
  }
}

}  // namespace sph::analysis
