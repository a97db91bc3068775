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

}  // namespace

Runout analyse_runout(const io::ColumnTable& move, const io::ColumnTable* terrain, double bin,
                      double density) {
  const bool three = move.column("z") >= 0;
  const int cx = move.require("x"), cz = move.require(three ? "z" : "y");
  const int cvx = move.require("vx"), cvz = move.require(three ? "vz" : "vy");
  const int cvy = three ? move.require("vy") : -1;
  const int cmat = move.require("pmat"), crho = move.column("rho");
  const auto& blocks = move.blocks();
  if (blocks.empty()) throw InputError({move.path(), 0, "frame"}, "holds no frame");
  if (!(bin > 0)) throw InputError({move.path(), 0, "bin"}, "the bin width must be positive");
  Runout r;
  auto speed = [&](const std::vector<double>& row) {
    const double vy = cvy >= 0 ? row[cvy] : 0.0;
    return std::sqrt(row[cvx] * row[cvx] + vy * vy + row[cvz] * row[cvz]);
  };
  auto material = [&](const std::vector<double>& row) { return row[cmat] > 0.5; };

  // Direction of motion: the mean horizontal displacement from the first to the last frame.
  double mean0 = 0.0, mean1 = 0.0;
  long n0 = 0, n1 = 0;
  for (const auto& row : blocks.front().rows) if (material(row)) { mean0 += row[cx]; ++n0; }
  for (const auto& row : blocks.back().rows) if (material(row)) { mean1 += row[cx]; ++n1; }
  if (n0 == 0) throw InputError({move.path(), 0, "pmat"}, "the first frame holds no material particle");
  r.direction = (n1 == 0 || mean1 / n1 >= mean0 / n0) ? 1 : -1;
  const double d = r.direction;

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

  std::vector<double> top(nbins), vmax(nbins), pmax(nbins);
  double peak_mean = 0.0, peak_mean_time = 0.0;
  for (std::size_t f = 0; f < blocks.size(); ++f) {
    const io::TableBlock& blk = blocks[f];
    RunoutFrame fr;
    fr.time = blk.time;
    double best = -1e300, worst = 1e300, sum_v = 0.0;
    long count = 0;
    std::fill(top.begin(), top.end(), -1e300);
    std::fill(vmax.begin(), vmax.end(), 0.0);
    std::fill(pmax.begin(), pmax.end(), 0.0);
    for (const auto& row : blk.rows) {
      if (!material(row)) continue;
      const double v = speed(row), s = d * row[cx];
      if (s > best) { best = s; fr.front_x = row[cx]; fr.front_z = row[cz]; fr.front_speed = v; }
      if (s < worst) { worst = s; fr.rear_x = row[cx]; fr.rear_z = row[cz]; fr.rear_speed = v; }
      fr.max_speed = std::max(fr.max_speed, v);
      fr.com_x += row[cx];
      fr.com_z += row[cz];
      sum_v += v;
      ++count;
      if (nbins) {
        const long b = static_cast<long>(std::floor((row[cx] - x_lo) / bin));
        if (b >= 0 && b < nbins) {
          top[b] = std::max(top[b], row[cz] + 0.5 * bin);
          vmax[b] = std::max(vmax[b], v);
          const double rho = crho >= 0 ? row[crho] : density;
          pmax[b] = std::max(pmax[b], rho * v * v);
        }
      }
    }
    if (count == 0) continue;  // every particle has left (outflow)
    fr.mean_speed = sum_v / count;
    fr.com_x /= count;
    fr.com_z /= count;
    if (!r.frames.empty()) {
      fr.front_travel = d * (fr.front_x - r.frames.front().front_x);
      fr.rear_travel = d * (fr.rear_x - r.frames.front().rear_x);
    } else {
      // The crown: the highest material point at the start.
      double zmax = -1e300;
      for (const auto& row : blk.rows)
        if (material(row) && row[cz] > zmax) { zmax = row[cz]; r.crown_x = row[cx]; r.crown_z = row[cz]; }
    }
    if (fr.front_speed > r.peak_front_speed) { r.peak_front_speed = fr.front_speed; r.peak_front_time = fr.time; }
    if (fr.rear_speed > r.peak_rear_speed) { r.peak_rear_speed = fr.rear_speed; r.peak_rear_time = fr.time; }
    if (fr.max_speed > r.peak_speed) { r.peak_speed = fr.max_speed; r.peak_speed_time = fr.time; }
    if (fr.mean_speed > peak_mean) { peak_mean = fr.mean_speed; peak_mean_time = fr.time; }
    for (long b = 0; b < nbins; ++b) {
      SectionBin& s = r.section[b];
      const double depth = top[b] > -1e299 ? std::max(0.0, top[b] - s.bed) : 0.0;
      if (r.frames.empty()) s.depth0 = depth;
      if (depth > 0 && s.arrival < 0) s.arrival = fr.time;
      s.max_depth = std::max(s.max_depth, depth);
      s.max_speed = std::max(s.max_speed, vmax[b]);
      s.max_pressure = std::max(s.max_pressure, pmax[b]);
      s.final_depth = depth;
    }
    r.frames.push_back(fr);
  }
  if (r.frames.empty()) throw InputError({move.path(), 0, "pmat"}, "no frame holds material");
  const RunoutFrame& first = r.frames.front();
  const RunoutFrame& last = r.frames.back();
  r.runout = last.front_travel;
  r.drop = r.crown_z - last.front_z;
  r.reach = d * (last.front_x - r.crown_x);
  r.fahrboeschung_deg = r.reach > 0 ? std::atan2(r.drop, r.reach) * 180.0 / M_PI : 90.0;
  r.com_drop = first.com_z - last.com_z;
  r.com_travel = d * (last.com_x - first.com_x);
  r.duration = last.time - first.time;
  for (const RunoutFrame& fr : r.frames)
    if (fr.time > peak_mean_time && fr.mean_speed < 0.02 * peak_mean) {
      r.duration = fr.time - first.time;
      break;
    }
  double sum_depth = 0.0;
  long deposit_bins = 0;
  for (const SectionBin& s : r.section)
    if (s.final_depth > 0) {
      r.deposit_max_depth = std::max(r.deposit_max_depth, s.final_depth);
      sum_depth += s.final_depth;
      ++deposit_bins;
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
        "the direction of motion (" << (r.direction > 0 ? "+x" : "-x") << ")\n";
  os << "# columns: time[s] front_x[m] front_z[m] front_travel[m] front_speed[m/s] rear_x[m] "
        "rear_z[m] rear_travel[m] rear_speed[m/s] mean_speed[m/s] max_speed[m/s] com_x[m] "
        "com_z[m]\n";
  for (const RunoutFrame& fr : r.frames)
    os << fr.time << " " << fr.front_x << " " << fr.front_z << " " << fr.front_travel << " "
       << fr.front_speed << " " << fr.rear_x << " " << fr.rear_z << " " << fr.rear_travel << " "
       << fr.rear_speed << " " << fr.mean_speed << " " << fr.max_speed << " " << fr.com_x << " "
       << fr.com_z << "\n";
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
        "max_pressure[Pa] arrival[s] final_depth[m] final_surface[m]\n";
  for (const SectionBin& s : r.section)
    os << s.x << " " << s.bed << " " << s.surface0 << " " << s.depth0 << " " << s.max_depth << " "
       << s.max_speed << " " << s.max_pressure << " " << s.arrival << " " << s.final_depth << " "
       << s.bed + s.final_depth << "\n";
  f.commit();
}

std::string runout_summary(const Runout& r) {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "direction %+d\n"
                "runout_m %.6g\n"
                "front_travel_m %.6g\nrear_travel_m %.6g\n"
                "crown_x_m %.6g\ncrown_z_m %.6g\n"
                "drop_H_m %.6g\nreach_L_m %.6g\nfahrboeschung_deg %.4g\nH_over_L %.4g\n"
                "com_drop_m %.6g\ncom_travel_m %.6g\n"
                "peak_front_speed_m_s %.4g\npeak_front_time_s %.4g\n"
                "peak_rear_speed_m_s %.4g\npeak_rear_time_s %.4g\n"
                "peak_speed_m_s %.4g\npeak_speed_time_s %.4g\n"
                "duration_s %.4g\n"
                "deposit_max_depth_m %.4g\ndeposit_mean_depth_m %.4g\n",
                r.direction, r.runout, r.frames.back().front_travel, r.frames.back().rear_travel,
                r.crown_x, r.crown_z, r.drop, r.reach, r.fahrboeschung_deg,
                r.reach > 0 ? r.drop / r.reach : 0.0, r.com_drop, r.com_travel, r.peak_front_speed,
                r.peak_front_time, r.peak_rear_speed, r.peak_rear_time, r.peak_speed,
                r.peak_speed_time, r.duration, r.deposit_max_depth, r.deposit_mean_depth);
  return buf;
}

}  // namespace sph::analysis
