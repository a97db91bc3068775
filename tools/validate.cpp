// validate: the validation measures of the water scenes against experiment and theory.
//   validate martin-moyce DIR   surge front and column height against Martin and Moyce (1952)
//   validate ritter DIR         depth profiles against Ritter's (1892) solution
//   validate hydrostatic DIR    pressure against rho g (H - y) and the spurious velocity
//   validate dambreak-start DIR the first instants of a released column against its inviscid
//                               initial acceleration (the face and three columns inside)
//   validate wall-force DIR     mean force gauges of water at rest: a side wall against
//                               rho g H^2 / 2, the bed against the weight (FORCE.DAT, FC.DAT)
// DIR holds 2.dat and MOVE.MGF of a run. Results go to stdout; --series FILE writes the curves
// for plotting; --max-error E makes the exit status 3 when the main error exceeds E.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "sph/analysis/curve_error.h"
#include "sph/analysis/released_column.h"
#include "sph/analysis/ritter.h"
#include "sph/analysis/surge_front.h"
#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/geometry/lattice_spacing.h"
#include "sph/io/atomic_file.h"
#include "sph/io/column_table.h"
#include "sph/io/parameters_file.h"

namespace {

using sph::Vec2;

struct Frame {
  double time;
  std::vector<Vec2> x, v;      // in the x-vertical section
  std::vector<double> p;
  std::vector<sph::Vec3> x3;   // 3D runs: the positions in space
};

// The material particles of each frame in the x-vertical section: x and y of a 2D run, x and
// z of a 3D one (z up; the particles of every y project onto the section, so that the front,
// the column height and the pressure profile are measured as in 2D).
std::vector<Frame> material_frames(const sph::io::ColumnTable& t) {
  const bool three_d = t.column("z") >= 0;
  const int cpm = t.require("pmat"), cx = t.require("x"), cy = t.require(three_d ? "z" : "y"),
            cvx = t.require("vx"), cvy = t.require(three_d ? "vz" : "vy"), cp = t.require("p");
  const int cy3 = three_d ? t.require("y") : -1;
  std::vector<Frame> out;
  for (const auto& b : t.blocks()) {
    Frame f{b.time, {}, {}, {}, {}};
    for (const auto& r : b.rows) {
      if (r[cpm] == 0) continue;
      if (three_d) f.x3.push_back({r[cx], r[cy3], r[cy]});
      f.x.push_back({r[cx], r[cy]});
      f.v.push_back({r[cvx], r[cvy]});
      f.p.push_back(r[cp]);
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) v.push_back(std::stod(tok));
  return v;
}

int martin_moyce(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double dx = par.spacing;
  const double g = norm(par.gravity<3>());
  const double a = cli.get_double("--width", 0.1);
  const double n2 = cli.get_double("--n2", 2.0);
  const std::string data = cli.get("--data", GEOSPH_SOURCE_DIR "/reference/martin_moyce_1952");
  const double bound = cli.get_double("--max-error", -1);
  // The stored series are those of n^2 = 2 (the book's column, 2a high); another n^2 would be
  // compared with them while the header said otherwise.
  if (n2 != 2.0)
    cli.problem("--n2: only the n^2 = 2 series of Martin and Moyce (1952) are stored (" + data +
                "/front_n2.txt, height_n2.txt)");
  cli.finish();
  sph::io::ColumnTable move(dir + "/MOVE.MGF");
  const auto frames = material_frames(move);
  std::vector<double> T, Z, tau, H;
  for (const Frame& f : frames) {
    T.push_back(f.time * std::sqrt(2 * g / a) * std::sqrt(n2 / 2.0));
    Z.push_back((f.x3.empty() ? sph::analysis::surge_front(f.x, dx)
                              : sph::analysis::surge_front(f.x3, dx)) / a);
    tau.push_back(f.time * std::sqrt(g / a));
    H.push_back(sph::analysis::column_height(f.x, 0.0, dx) / (n2 * a));
  }
  std::vector<double> Tr, Zr, taur, Hr;
  sph::analysis::read_reference(data + "/front_n2.txt", Tr, Zr);
  sph::analysis::read_reference(data + "/height_n2.txt", taur, Hr);
  const auto ef = sph::analysis::curve_error(T, Z, Tr, Zr);
  const auto eh = sph::analysis::curve_error(tau, H, taur, Hr);
  if (cli.has("--series")) {
    sph::io::AtomicFile f(cli.get("--series"));
    f.stream() << "# validate martin-moyce " << dir << "\n# columns: time[s] T[-] Z[-] tau[-] H[-]\n";
    for (std::size_t k = 0; k < T.size(); ++k)
      f.stream() << frames[k].time << " " << T[k] << " " << Z[k] << " " << tau[k] << " " << H[k] << "\n";
    f.commit();
  }
  std::printf("# Martin and Moyce (1952), n^2 = %g: relative errors over the measured points\n", n2);
  std::printf("# columns: measure points mean_error max_error\n");
  std::printf("front_Z %d %.4f %.4f\n", ef.points, ef.mean, ef.max);
  std::printf("height_H %d %.4f %.4f\n", eh.points, eh.mean, eh.max);
  if (bound > 0 && (ef.mean > bound || eh.mean > bound)) {
    std::fprintf(stderr, "validate: mean error above the bound %g\n", bound);
    return 3;
  }
  return 0;
}

int ritter(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double dx = par.spacing;
  const double g = norm(par.gravity<3>());
  const double h0 = cli.get_double("--h0", 0.0);
  const double dam = cli.get_double("--dam-x", 0.0);
  const double bound = cli.get_double("--max-error", -1);
  std::vector<double> times = {0.3, 0.7, 1.0};
  if (cli.has("--times")) times = parse_list(cli.get("--times"));
  if (!(h0 > 0)) cli.problem("--h0: the reservoir depth is needed (m)");
  cli.finish();
  sph::io::ColumnTable move(dir + "/MOVE.MGF");
  const auto frames = material_frames(move);
  std::printf("# Ritter (1892), h0 = %g m: mean |h - h_ritter| / h0 over the rarefaction fan\n", h0);
  std::printf("# columns: time[s] L1_error[-] front_sph[m] front_ritter[m]\n");
  std::ofstream series;
  std::unique_ptr<sph::io::AtomicFile> sf;
  if (cli.has("--series")) {
    sf = std::make_unique<sph::io::AtomicFile>(cli.get("--series"));
    sf->stream() << "# validate ritter " << dir << "\n# columns: time[s] x[m] h_sph[m] h_ritter[m]\n";
  }
  double worst = 0.0;
  int block = 0;
  for (double t : times) {
    const Frame* best = nullptr;
    for (const Frame& f : frames)
      if (!best || std::abs(f.time - t) < std::abs(best->time - t)) best = &f;
    if (!best || std::abs(best->time - t) > 0.5 * par.dt * par.output_every + 1e-9) {
      std::fprintf(stderr, "validate: no snapshot at t = %g s\n", t);
      return 1;
    }
    const double c0 = std::sqrt(g * h0);
    auto prof = sph::analysis::depth_profile(best->x, dam, 0.0, dx, -1.5 * c0 * t, 2.5 * c0 * t);
    const double e = sph::analysis::ritter_l1_error(prof, best->time, h0, g);
    worst = std::max(worst, e);
    double front = 0.0;
    for (std::size_t b = 0; b < prof.x.size(); ++b)
      if (prof.h[b] > 0) front = prof.x[b] + 0.5 * dx;
    std::printf("%g %.4f %.4f %.4f\n", best->time, e, front, 2 * c0 * best->time);
    if (sf) {
      if (block++) sf->stream() << "\n\n";
      for (std::size_t b = 0; b < prof.x.size(); ++b)
        sf->stream() << best->time << " " << prof.x[b] << " " << prof.h[b] << " "
                     << sph::analysis::ritter_depth(prof.x[b], best->time, h0, g) << "\n";
    }
  }
  if (sf) sf->commit();
  if (bound > 0 && worst > bound) {
    std::fprintf(stderr, "validate: L1 error %g above the bound %g\n", worst, bound);
    return 3;
  }
  return 0;
}

int hydrostatic(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double dx = par.spacing;
  const double g = norm(par.gravity<3>());
  const double window = cli.get_double("--window", 0.5);
  const double bound = cli.get_double("--max-error", -1);
  cli.finish();
  sph::io::ColumnTable move(dir + "/MOVE.MGF");
  const auto frames = material_frames(move);
  const Frame& f = frames.back();
  // The initial depth H: the top of the first frame (the surface settles by a fraction of dx).
  double H = 0.0;
  for (const Vec2& x : frames.front().x) H = std::max(H, x.y + 0.5 * dx);
  // The pressure of one frame carries the projection's step-to-step noise: now and then the
  // whole column's pressure jumps for a step (single frames of the 5 mm tank range over
  // 1-17 %). The error is the median over the frames of the last `window` seconds, with their
  // largest beside it, and the speed is their largest.
  auto frame_rms = [&](const Frame& fr, double& top) {
    top = 0.0;
    for (const Vec2& x : fr.x) top = std::max(top, x.y + 0.5 * dx);
    double se = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < fr.x.size(); ++i) {
      const double depth = top - fr.x[i].y;
      if (depth < 2 * dx) continue;   // the surface rows hold p = 0 (eq. 2.115)
      const double exact = par.density * g * depth;
      se += (fr.p[i] - exact) * (fr.p[i] - exact);
      ++n;
    }
    return n ? std::sqrt(se / n) / (par.density * g * H) : 0.0;
  };
  // The surface rows' pairing (docs/validation.md, "The surface row pairs up"): the share of
  // the particles of the two top rows (within 2 dx of the initial surface H) whose nearest
  // neighbour is nearer than 0.5 dx, the largest over the frames, and the same below them.
  auto paired_shares = [&](const Frame& fr, double& band, double& interior) {
    const std::vector<double> nn = sph::geometry::nearest_neighbour_distances(fr.x);
    int nb = 0, pb = 0, ni = 0, pi = 0;
    for (std::size_t i = 0; i < fr.x.size(); ++i) {
      const bool surface = fr.x[i].y > H - 2 * dx;
      const bool paired = nn[i] < 0.5 * dx;
      (surface ? nb : ni) += 1;
      (surface ? pb : pi) += paired;
    }
    band = nb ? static_cast<double>(pb) / nb : 0.0;
    interior = ni ? static_cast<double>(pi) / ni : 0.0;
  };
  std::vector<double> per_frame;
  double vmax = 0.0, top = 0.0, paired_band = 0.0, paired_interior = 0.0;
  for (const Frame& fr : frames) {
    if (fr.time < f.time - window - 1e-12) continue;
    per_frame.push_back(frame_rms(fr, top));
    for (const Vec2& v : fr.v) vmax = std::max(vmax, norm(v));
    double band, interior;
    paired_shares(fr, band, interior);
    paired_band = std::max(paired_band, band);
    paired_interior = std::max(paired_interior, interior);
  }
  const int nf = static_cast<int>(per_frame.size());
  std::sort(per_frame.begin(), per_frame.end());
  const double rms = nf % 2 ? per_frame[nf / 2] : 0.5 * (per_frame[nf / 2 - 1] + per_frame[nf / 2]);
  const double rms_max = per_frame.back();  // `top` is left at the last frame's, for --series
  const double vrel = vmax / std::sqrt(g * H);
  if (cli.has("--series")) {
    sph::io::AtomicFile s(cli.get("--series"));
    s.stream() << "# validate hydrostatic " << dir << "\n# columns: depth[m] p_sph[Pa] p_exact[Pa]\n";
    for (std::size_t i = 0; i < f.x.size(); ++i)
      s.stream() << top - f.x[i].y << " " << f.p[i] << " " << par.density * g * (top - f.x[i].y) << "\n";
    s.commit();
  }
  std::printf("# hydrostatic tank, %d frames from t = %g s to %g s, depth H = %g m\n", nf,
              f.time - window, f.time, H);
  std::printf("# columns: measure value\n");
  std::printf("pressure_rms_error_over_rho_g_H %.5f\n", rms);
  std::printf("pressure_rms_error_largest_frame %.5f\n", rms_max);
  std::printf("max_velocity_over_sqrt_gH %.5f\n", vrel);
  std::printf("surface_rows_paired_share %.4f\n", paired_band);
  std::printf("interior_paired_share %.4f\n", paired_interior);
  if (bound > 0 && (rms > bound || vrel > bound)) {
    std::fprintf(stderr, "validate: error above the bound %g\n", bound);
    return 3;
  }
  return 0;
}

int wall_force(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double dx = par.spacing;
  const double g = norm(par.gravity<3>());
  const double t0 = cli.get_double("--from", 0.5);
  const std::string side = cli.get("--side", "right"), bed = cli.get("--bed", "bed");
  const double bound = cli.get_double("--max-error", -1);
  cli.finish();
  auto gauge_of = [&](const std::string& name) {
    for (std::size_t k = 0; k < par.gauges.size(); ++k)
      if (par.gauges[k] == name) return static_cast<int>(k) + 1;
    throw sph::InputError({dir + "/2.dat", 0, "GAUGE"}, "no gauge named '" + name + "'");
  };
  const int gs = gauge_of(side), gb = gauge_of(bed);
  // The depth H from the first frame, the weight from the masses of FC.DAT.
  sph::io::ColumnTable move(dir + "/MOVE.MGF");
  double H = 0.0;
  const auto frames = material_frames(move);
  for (const Vec2& x : frames.front().x) H = std::max(H, x.y + 0.5 * dx);
  sph::io::ColumnTable fc(dir + "/FC.DAT");
  const int cm = fc.require("m"), cpm = fc.require("pmat");
  double mass = 0.0;
  for (const auto& b : fc.blocks())
    for (const auto& r : b.rows)
      if (r[cpm] != 0) mass += r[cm];
  sph::io::ColumnTable ft(dir + "/FORCE.DAT");
  // 3D: the vertical force is fz, and the forces are whole [N]: per metre of the width the
  // material spans across y.
  const bool three_d = ft.column("fz") >= 0;
  const int ct = ft.require("time"), cg = ft.require("gauge"), cfx = ft.require("fx"),
            cfy = ft.require(three_d ? "fz" : "fy");
  double width = 1.0;
  if (three_d) {
    double ylo = 1e300, yhi = -1e300;
    for (const sph::Vec3& x : frames.front().x3) ylo = std::min(ylo, x.y), yhi = std::max(yhi, x.y);
    width = yhi - ylo + dx;
  }
  double fs = 0.0, fb = 0.0;
  int ns = 0, nb = 0;
  for (const auto& b : ft.blocks())
    for (const auto& r : b.rows) {
      if (r[ct] < t0) continue;
      if (static_cast<int>(r[cg]) == gs) { fs += std::abs(r[cfx]); ++ns; }
      if (static_cast<int>(r[cg]) == gb) { fb += std::abs(r[cfy]); ++nb; }
    }
  if (!ns || !nb) throw sph::InputError({dir + "/FORCE.DAT", 0, "time"}, "no gauge rows after --from");
  fs /= ns * width;
  fb /= nb * width;
  const double side_ref = 0.5 * par.density * g * H * H, bed_ref = mass * g / width;
  const double es = std::abs(fs - side_ref) / side_ref, eb = std::abs(fb - bed_ref) / bed_ref;
  std::printf("# water at rest, depth H = %g m, mean gauge forces from t = %g s [N/m]\n", H, t0);
  std::printf("# columns: measure sph reference relative_error\n");
  std::printf("side_wall_force %.5g %.5g %.4f\n", fs, side_ref, es);
  std::printf("bed_force %.5g %.5g %.4f\n", fb, bed_ref, eb);
  if (bound > 0 && !(std::max(es, eb) <= bound)) {
    std::fprintf(stderr, "validate: error above the bound %g\n", bound);
    return 3;
  }
  return 0;
}

// The column's face and the three columns inside it (the particles between 0.2 H and 0.8 H,
// away from the two corners): their mean x displacement over the inviscid a_x t^2 / 2
// (analysis/released_column.h), frame by frame up to --until. The column is read from the
// first frame: a = largest x + dx/2, H = largest y + dx/2. The material rows keep their order
// from frame to frame (no outflow), so the k-th row is the same particle in every frame.
int dambreak_start(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double dx = par.spacing;
  const double g = norm(par.gravity<3>());
  const double until = cli.get_double("--until", 0.05);
  cli.finish();
  sph::io::ColumnTable move(dir + "/MOVE.MGF");
  const auto frames = material_frames(move);
  const Frame& f0 = frames.front();
  double xmax = -1e300, ymax = -1e300;
  for (const Vec2& x : f0.x) {
    xmax = std::max(xmax, x.x);
    ymax = std::max(ymax, x.y);
  }
  const double a = xmax + 0.5 * dx, H = ymax + 0.5 * dx;
  constexpr int kColumns = 4;
  std::vector<int> column(f0.x.size(), -1);
  std::vector<double> ax(f0.x.size(), 0.0);
  for (std::size_t i = 0; i < f0.x.size(); ++i) {
    const int c = static_cast<int>(std::lround((xmax - f0.x[i].x) / dx));
    const double y = f0.x[i].y;
    if (c < 0 || c >= kColumns || y < 0.2 * H || y > 0.8 * H) continue;
    column[i] = c;
    // The face row stands for the face x = a; the rows inside at their own x.
    ax[i] = sph::analysis::released_column_acceleration_x(c == 0 ? a : f0.x[i].x, y, a, H, g);
  }
  std::printf("# released column a = %g m, H = %g m: mean x displacement over the inviscid a_x t^2/2,\n"
              "# the face row and the rows 1, 2, 3 spacings inside (particles at 0.2-0.8 H)\n"
              "# columns: time[s] face[-] inside1[-] inside2[-] inside3[-]\n", a, H);
  for (std::size_t k = 1; k < frames.size() && frames[k].time <= until + 1e-12; ++k) {
    const Frame& f = frames[k];
    if (f.x.size() != f0.x.size())
      throw sph::InputError({dir + "/MOVE.MGF", 0, "frame"},
                            "the material count changes between frames (outflow): rows cannot be followed");
    double moved[kColumns] = {}, theory[kColumns] = {};
    const double t = f.time;
    for (std::size_t i = 0; i < f.x.size(); ++i) {
      if (column[i] < 0) continue;
      moved[column[i]] += f.x[i].x - f0.x[i].x;
      theory[column[i]] += 0.5 * ax[i] * t * t;
    }
    std::printf("%.4g", t);
    for (int c = 0; c < kColumns; ++c) std::printf(" %.3f", theory[c] > 0 ? moved[c] / theory[c] : 0.0);
    std::printf("\n");
  }
  return 0;
}

int body(int argc, char** argv) {
  sph::cli::Parser cli(
      "validate", "martin-moyce|ritter|hydrostatic|dambreak-start|wall-force DIR [options]",
      "Validation measures of a run in DIR (2.dat, MOVE.MGF) against experiment or theory.",
      {{"--series", "", "FILE", "write the compared curves to FILE"},
       {"--max-error", "", "E", "exit status 3 when the error exceeds E"},
       {"--width", "", "A", "martin-moyce: column width a [m] (0.1)"},
       {"--n2", "", "N2", "martin-moyce: height / width (2)"},
       {"--data", "", "DIR", "martin-moyce: folder of the measured curves"},
       {"--h0", "", "H0", "ritter: reservoir depth [m]"},
       {"--dam-x", "", "X", "ritter: dam position [m] (0)"},
       {"--times", "", "T1,T2", "ritter: snapshot times [s] (0.3,0.7,1.0)"},
       {"--window", "", "T", "hydrostatic: the last T seconds of frames are measured (0.5)"},
       {"--until", "", "T", "dambreak-start: the frames up to T [s] (0.05)"},
       {"--from", "", "T", "wall-force: start of the mean [s] (0.5)"},
       {"--side", "", "NAME", "wall-force: gauge of the side wall (right)"},
       {"--bed", "", "NAME", "wall-force: gauge of the bed (bed)"}},
      2);
  if (!cli.parse(argc, argv)) return 0;
  if (cli.positional().size() != 2) {
    cli.problem("expected a case (martin-moyce, ritter, hydrostatic, dambreak-start, wall-force) and a run folder");
    cli.finish();
  }
  const std::string what = cli.positional()[0], dir = cli.positional()[1];
  if (what == "martin-moyce") return martin_moyce(dir, cli);
  if (what == "ritter") return ritter(dir, cli);
  if (what == "hydrostatic") return hydrostatic(dir, cli);
  if (what == "dambreak-start") return dambreak_start(dir, cli);
  if (what == "wall-force") return wall_force(dir, cli);
  cli.problem("unknown case '" + what + "' (martin-moyce, ritter, hydrostatic, dambreak-start, wall-force)");
  cli.finish();
  return 2;
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("validate", body, argc, argv); }
