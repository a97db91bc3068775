// validate_liquefaction: the validation measures of the liquefied-soil scenes (book ch. 6).
//   validate_liquefaction tilted-layer DIR   a viscous layer in a closed box that is tilted or
//       shaken (2.dat TILT, SHAKEA): surface profile, upstream subsidence and the tracked points
//       against the lubrication solution of the same box (analysis/thin_film.h);
//       --hamada: also the book's 6.3 comparison (Tables 6.4, 6.5, Hamada's subsidence).
//   validate_liquefaction submerged DIR   a saturated soil layer at rest under still water
//       (NNB 3): the soil's effective vertical stress against the buoyant weight
//       (1 - n)(rho_s - rho_w) g (H_s - y), the water pressure against rho_w g (H_w - y), and
//       the drift of both phases, over the last frame;
//   validate_liquefaction drag DIR   a free mixture block without gravity whose water starts
//       with a velocity the soil has not (NNB 3): the relative velocity of the interior against
//       the exact exp(-lambda t), lambda = n^2 rho_w g / k (1 / (n rho_w) + 1 / ((1 - n) rho_s))
//       (eqs. 6.6-6.7), judged, and the change of the total momentum (masses from FC.DAT),
//       reported;
//   validate_liquefaction consolidation DIR   a saturated layer that starts without effective
//       stress (EXCESS 1), drained at its top: the settlement of its surface and the excess
//       pore pressure isochrones against Terzaghi's series (analysis/terzaghi.h), with
//       c_v = k / (gamma_w (1 / E_oed + n / K_w)), K_w = rho_w c0^2 (C0 must be given);
//   validate_liquefaction darcy DIR   a saturated soil layer on a fixed floor, periodic along x,
//       with a head gradient i (2.dat HEADGRAD, PERX0, PERX1): the Darcy flux
//       q = n (dx_w - dx_s) / dt, from the mean displacements of the two phases over the second
//       half of the run (--from T to change), against k (i - a / g), judged (a: the water's
//       mean acceleration over that window, from its velocities at the two ends: the column's
//       shear wave still rings), and against k i, reported; and the soil's mean
//       displacement over depth against the seepage force's shear u(y) = gamma_w i (H y - y^2/2)
//       / G, reported;
//   validate_liquefaction fronts DIR   a soil-water flow (NNB 3): the fronts of the soil and of
//       the water (the farthest particle along +x, less the start) over time, and how far the
//       water runs ahead (book 6.2.3: the water runs ahead and seeps out in front);
// DIR holds 2.dat, MOVE.MGF and STEP.DAT of a run. Results go to stdout; --series FILE writes
// the compared surfaces; --max-error E makes the exit status 3 when the main error (the
// profile's RMS against the lubrication surface over the run, relative to the levelled
// subsidence) exceeds E.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>

#include "sph/analysis/terzaghi.h"
#include "sph/analysis/thin_film.h"
#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/io/atomic_file.h"
#include "sph/io/column_table.h"
#include "sph/io/parameters_file.h"
#include "sph/io/state_file.h"

namespace {

using sph::Vec2;
constexpr double kPi = 3.14159265358979323846;

// Exit status 3 when the main error exceeds a given bound (--max-error), 0 otherwise.
int verdict(double error, double bound) {
  if (bound > 0 && !(error <= bound)) {
    std::fprintf(stderr, "validate_liquefaction: error %g above the bound %g\n", error, bound);
    return 3;
  }
  return 0;
}

struct TrackRun {
  int id = 0;
  std::string label;
  Vec2 start;               // initial position [m]
  double ux = 0.0, uy = 0.0;  // last displacement [m]
  double vmax = 0.0;        // largest speed [m/s]
  bool seen = false;        // a row has been read
};

std::vector<TrackRun> read_tracks(const std::string& path) {
  const sph::io::ColumnTable t(path);
  std::map<int, TrackRun> by_id;
  std::vector<int> order;
  for (const std::string& c : t.comments()) {
    std::istringstream is(c);
    std::string word;
    int id;
    std::string label;
    if (is >> word >> id && word == "track") {
      std::getline(is >> std::ws, label);
      by_id[id] = {id, label, {}, 0, 0, 0, false};
      order.push_back(id);
    }
  }
  const int cid = t.require("id"), cx = t.require("x"), cy = t.require("y"),
            cux = t.require("ux"), cuy = t.require("uy"), cv = t.require("v");
  for (const auto& b : t.blocks())
    for (const auto& r : b.rows) {
      auto it = by_id.find(static_cast<int>(r[cid]));
      if (it == by_id.end()) continue;
      TrackRun& k = it->second;
      if (!k.seen) k.start = {r[cx] - r[cux], r[cy] - r[cuy]}, k.seen = true;
      k.ux = r[cux];
      k.uy = r[cuy];
      k.vmax = std::max(k.vmax, r[cv]);
    }
  std::vector<TrackRun> out;
  for (int id : order) out.push_back(by_id[id]);
  return out;
}

// Surface height over each column of width dx from x0: the highest y + dx/2 of the particles
// within a spacing of the column's centre (two columns wide, so that a column the moving
// lattice has left without its top particle for a frame does not read as a hole).
std::vector<double> surface(const std::vector<Vec2>& x, double x0, double dx, int cols, double bed) {
  std::vector<double> h(cols, 0.0);
  for (const Vec2& p : x) {
    const double s = (p.x - x0) / dx - 0.5;   // in column-centre units
    const int c0 = std::max(0, static_cast<int>(std::floor(s)));
    for (int c = c0; c <= std::min(cols - 1, c0 + 1); ++c)
      if (std::abs(s - c) < 1.0) h[c] = std::max(h[c], p.y + 0.5 * dx - bed);
  }
  return h;
}

int tilted_layer(const std::string& dir, sph::cli::Parser& cli) {
  const bool hamada = cli.has("--hamada");
  const double bound = cli.get_double("--max-error", -1);
  cli.finish();
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  if (par.mode != sph::Mode::Bingham || par.cohesion != 0 || par.friction_angle != 0)
    throw sph::InputError({dir + "/2.dat", 0, "COHESION"},
                          "tilted-layer compares a Newtonian layer: NNB 2 with c = 0 and phi = 0");
  if (par.tilt == 0 && par.shake_amplitude == 0 && par.shake_record_t.empty())
    throw sph::InputError({dir + "/2.dat", 0, "TILT"}, "neither a tilt nor a shaking is given");
  const double dx = par.spacing;
  const double g = std::hypot(par.gx, par.gy);
  const sph::io::ColumnTable move(dir + "/MOVE.MGF");
  const int cpm = move.require("pmat"), cx = move.require("x"), cy = move.require("y");
  auto material = [&](const sph::io::TableBlock& b) {
    std::vector<Vec2> x;
    for (const auto& r : b.rows)
      if (r[cpm] != 0) x.push_back({r[cx], r[cy]});
    return x;
  };
  if (move.blocks().size() < 2) throw sph::InputError({move.path(), 0, ""}, "needs at least two frames");
  // The box from the first frame: the layer's extent plus half a spacing.
  const std::vector<Vec2> x0 = material(move.blocks().front());
  double xa = 1e300, xb = -1e300, ya = 1e300, yb = -1e300;
  for (const Vec2& p : x0) {
    xa = std::min(xa, p.x); xb = std::max(xb, p.x);
    ya = std::min(ya, p.y); yb = std::max(yb, p.y);
  }
  xa -= 0.5 * dx; xb += 0.5 * dx; ya -= 0.5 * dx; yb += 0.5 * dx;
  const double L = xb - xa, h0 = yb - ya;

  // The lubrication reference with the body force written out here, not taken from the code
  // under test: gravity g turned by the tilt, less the base acceleration.
  sph::analysis::ThinFilmBox box;
  box.length = L;
  box.depth = h0;
  box.density = par.density;
  box.viscosity = par.viscosity;
  box.cells = std::max(40, static_cast<int>(std::lround(4 * L / dx)));
  const double tilt = par.tilt * kPi / 180.0;
  box.force = [&par, tilt, g](double t, double& fx, double& fz) {
    double th = 0.0;
    if (t >= par.tilt_time)
      th = par.tilt_ramp > 0 ? tilt * std::min(1.0, (t - par.tilt_time) / par.tilt_ramp) : tilt;
    double a = 0.0;
    if (par.shake_amplitude != 0 && t >= par.shake_start && (par.shake_end <= 0 || t < par.shake_end))
      a = par.shake_amplitude * std::sin(2 * kPi * par.shake_frequency * (t - par.shake_start));
    // A recorded base acceleration: linear between its rows, none outside them.
    const std::vector<double>& rt = par.shake_record_t;
    const double tau = t - par.shake_start;
    if (!rt.empty() && tau >= rt.front() && tau <= rt.back()) {
      std::size_t k = 1;
      while (k + 1 < rt.size() && rt[k] < tau) ++k;
      const double f = (tau - rt[k - 1]) / (rt[k] - rt[k - 1]);
      a = par.shake_record_a[k - 1] + f * (par.shake_record_a[k] - par.shake_record_a[k - 1]);
    }
    fx = g * std::sin(th) - a;
    fz = -g * std::cos(th);
  };
  sph::analysis::ThinFilm film(box);

  std::vector<TrackRun> tracks = read_tracks(dir + "/STEP.DAT");
  std::vector<sph::analysis::ThinFilmPoint> pts;
  for (const TrackRun& k : tracks) pts.push_back({k.start.x - xa, k.start.y - ya, 0.0});
  std::vector<double> pt_vmax(pts.size(), 0.0);

  // Levelled subsidence: the upstream end of a level surface in the turned gravity.
  const double levelled = 0.5 * L * std::tan(tilt);
  // The profile error is relative to the levelled subsidence of a tilt, or for a shaking alone
  // to the largest excursion of the reference surface over the run (in the judged window).
  double excursion = 0.0;
  const int cols = static_cast<int>(std::lround(L / dx));
  auto sf = std::unique_ptr<sph::io::AtomicFile>();
  if (cli.has("--series")) {
    sf = std::make_unique<sph::io::AtomicFile>(cli.get("--series"));
    sf->stream() << "# validate_liquefaction tilted-layer " << dir
                 << "\n# columns: time[s] x[m] h_sph[m] h_lubrication[m]\n";
  }
  double rms_max = 0.0, rms_sum = 0.0;
  int frames = 0;
  double up_sph = 0, up_ref = 0, up1_sph = 0, up1_ref = 0, t_last = 0;
  for (const auto& b : move.blocks()) {
    // The lubrication points step with the film; their largest speed between frames is taken
    // at the frames (the flow is slow and smooth: Reynolds number below 0.1).
    film.advance_to(b.time, pts);
    for (std::size_t k = 0; k < pts.size(); ++k) pt_vmax[k] = std::max(pt_vmax[k], pts[k].speed);
    const std::vector<Vec2> xs = material(b);
    const std::vector<double> h = surface(xs, xa, dx, cols, ya);
    double s2 = 0.0;
    int n = 0;
    for (int c = 0; c < cols; ++c) {
      const double xc = (c + 0.5) * dx;
      const double href = film.height(xc);
      if (sf) sf->stream() << b.time << " " << xc + xa << " " << h[c] << " " << href << "\n";
      // Within a layer depth of an end wall the no-slip wall holds the layer (a meniscus the
      // lubrication solution, blind to the end walls, does not have): judged outside.
      if (xc < h0 || xc > L - h0) continue;
      s2 += (h[c] - href) * (h[c] - href);
      excursion = std::max(excursion, std::abs(href - h0));
      ++n;
    }
    if (sf) sf->stream() << "\n";
    const double rms = std::sqrt(s2 / std::max(1, n));
    if (b.time > 0) {
      rms_max = std::max(rms_max, rms);
      rms_sum += rms;
      ++frames;
    }
    up_sph = h0 - h.front();
    up_ref = h0 - film.height(0.5 * dx);
    const int ch = std::min(cols - 1, static_cast<int>(h0 / dx));
    up1_sph = h0 - h[ch];
    up1_ref = h0 - film.height((ch + 0.5) * dx);
    t_last = b.time;
  }
  if (sf) sf->commit();
  const double scale = levelled > 0 ? levelled : std::max(excursion, 1e-3 * h0);
  const double rms_mean = frames ? rms_sum / frames : 0.0;
  std::printf("# tilted-layer %s: box %.4g x %.4g m, rho %.5g, eta %.5g Pa s, tilt %.4g deg, "
              "shaking %.4g m/s2 at %.4g Hz, %d frames to t = %.4g s\n",
              dir.c_str(), L, h0, par.density, par.viscosity, par.tilt, par.shake_amplitude,
              par.shake_frequency, frames, t_last);
  std::printf("# reference: lubrication (thin-film) solution of the same box, %d cells; "
              "levelled upstream subsidence tan(theta) L / 2 = %.4g m; profile errors relative to %.4g m\n", box.cells, levelled, scale);
  std::printf("# columns: measure sph reference relative_error\n");
  std::printf("upstream_subsidence %.5g %.5g %.4f\n", up_sph, up_ref,
              up_ref != 0 ? std::abs(up_sph - up_ref) / std::abs(up_ref) : 0.0);
  std::printf("subsidence_one_depth_in %.5g %.5g %.4f\n", up1_sph, up1_ref,
              up1_ref != 0 ? std::abs(up1_sph - up1_ref) / std::abs(up1_ref) : 0.0);
  std::printf("profile_rms_mean %.5g 0 %.4f\n", rms_mean, rms_mean / scale);
  std::printf("profile_rms_max %.5g 0 %.4f\n", rms_max, rms_max / scale);
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const double ref = pts[k].x + xa - tracks[k].start.x;
    std::printf("displacement_%s %.5g %.5g %.4f\n", tracks[k].label.c_str(), tracks[k].ux, ref,
                ref != 0 ? std::abs(tracks[k].ux - ref) / std::abs(ref) : 0.0);
    std::printf("peak_speed_%s %.5g %.5g %.4f\n", tracks[k].label.c_str(), tracks[k].vmax,
                pt_vmax[k], pt_vmax[k] > 0 ? std::abs(tracks[k].vmax - pt_vmax[k]) / pt_vmax[k] : 0.0);
  }
  if (hamada) {
    // Book 6.3: Table 6.4 (stable horizontal displacements), Table 6.5 (largest speeds), and
    // the upstream subsidence: 3.98 cm from Hamada's formula (6.7-6.8), 3.7 cm from the book's
    // SPH.
    struct Row { const char* label; double disp_test, disp_book, v_test, v_book; };
    const Row rows[] = {{"point1", 0.096, 0.098, 0.052, 0.046},
                        {"point2", 0.025, 0.024, 0.037, 0.029},
                        {"point3", 0.010, 0.010, 0.013, 0.015}};
    std::printf("# book 6.3 (Hamada et al. 1994): columns: measure sph test book_sph error_vs_test\n");
    for (const Row& r : rows)
      for (const TrackRun& k : tracks)
        if (k.label == r.label) {
          std::printf("hamada_displacement_%s %.4g %.4g %.4g %.3f\n", r.label, k.ux, r.disp_test,
                      r.disp_book, std::abs(k.ux - r.disp_test) / r.disp_test);
          std::printf("hamada_peak_speed_%s %.4g %.4g %.4g %.3f\n", r.label, k.vmax, r.v_test,
                      r.v_book, std::abs(k.vmax - r.v_test) / r.v_test);
        }
    // Taken a layer depth in from the upstream wall: at the wall itself the no-slip wall holds
    // a meniscus whose width is a few spacings (2.3 / 1.5 / 0.8 cm of subsidence at 4 / 2 /
    // 1 cm), so that value measures the resolution, not the flow.
    std::printf("hamada_subsidence %.4g %.4g %.4g %.3f\n", up1_sph, 0.0398, 0.037,
                std::abs(up1_sph - 0.0398) / 0.0398);
  }
  const double err = rms_mean / scale;
  return verdict(err, bound);
}

int submerged(const std::string& dir, sph::cli::Parser& cli) {
  const double bound = cli.get_double("--max-error", -1);
  cli.finish();
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  if (par.mode != sph::Mode::SoilWater)
    throw sph::InputError({dir + "/2.dat", 0, "NNB"}, "submerged compares a soil-water run (NNB 3)");
  // 2D: y up, the vertical stress syy; 3D: z up, szz, and the side walls across x and y.
  const bool three = par.dimension == 3;
  const double dx = par.spacing, g = std::sqrt(par.gx * par.gx + par.gy * par.gy + par.gz * par.gz),
               n = par.porosity;
  const sph::io::ColumnTable move(dir + "/MOVE.MGF");
  const int cpm = move.require("pmat"), cx = move.require("x"), cy = move.require("y"),
            cvx = move.require("vx"), cvy = move.require("vy"), cp = move.require("p");
  const int cz = three ? move.require("z") : -1, cvz = three ? move.require("vz") : -1;
  const int cup = three ? cz : cy;
  const int csv = move.require(three ? "szz" : "syy");
  const auto& first = move.blocks().front();
  const auto& last = move.blocks().back();
  // Surfaces from the first frame; the side walls from the soil's extent.
  double hw = -1e300, hs = -1e300, bed = 1e300, x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  std::map<int, std::pair<double, double>> layer;   // soil material: its height range
  for (const auto& r : first.rows) {
    const double up = r[cup];
    if (r[cpm] == 1) hw = std::max(hw, up + 0.5 * dx);
    if (r[cpm] >= 2) {
      auto ins = layer.try_emplace(static_cast<int>(r[cpm]), up - 0.5 * dx, up + 0.5 * dx);
      ins.first->second.first = std::min(ins.first->second.first, up - 0.5 * dx);
      ins.first->second.second = std::max(ins.first->second.second, up + 0.5 * dx);
      hs = std::max(hs, up + 0.5 * dx);
      bed = std::min(bed, up - 0.5 * dx);
      x0 = std::min(x0, r[cx]);
      x1 = std::max(x1, r[cx]);
      if (three) {
        y0 = std::min(y0, r[cy]);
        y1 = std::max(y1, r[cy]);
      }
    }
  }
  if (!(hs > bed) || !(hw > bed))
    throw sph::InputError({move.path(), 0, "pmat"}, "needs water (1) and soil (2) particles");
  const double gamma_b = (1 - n) * (par.soil_density - par.density) * g;
  // The buoyant weight of the soil above height y: one soil, or horizontal layers each of
  // its own porosity.
  auto weight_above = [&](double y) {
    if (par.soil_materials.empty()) return gamma_b * (hs - y);
    double w = 0.0;
    for (const auto& [m, range] : layer)
      w += (1 - par.porosity_of(m)) * std::max(0.0, range.second - std::max(range.first, y));
    return w * (par.soil_density - par.density) * g;
  };
  const double s_max = weight_above(bed), p_max = par.density * g * (hw - bed);
  // The soil more than a kernel support from the side walls and from its surface; the water
  // more than a support below its surface.
  const double edge = 2.4 * par.smoothing_length;
  double es2 = 0, ep2 = 0, vmax_s = 0, vmax_w = 0;
  int ns = 0, nw = 0;
  // Across y in 3D: a scene as thin as a few kernels (the side walls' rows) keeps its
  // middle particles.
  const double edge_y = three ? std::min(edge, 0.5 * (y1 - y0) - 0.5 * dx) : 0.0;
  for (const auto& r : last.rows) {
    const double y = r[cup], x = r[cx];
    const double v = std::sqrt(r[cvx] * r[cvx] + r[cvy] * r[cvy] + (three ? r[cvz] * r[cvz] : 0.0));
    if (r[cpm] >= 2) {
      vmax_s = std::max(vmax_s, v);
      if (x < x0 + edge || x > x1 - edge || y > hs - edge) continue;
      if (three && (r[cy] < y0 + edge_y || r[cy] > y1 - edge_y)) continue;
      const double exact = -weight_above(y);
      es2 += (r[csv] - exact) * (r[csv] - exact);
      ++ns;
    } else if (r[cpm] == 1) {
      vmax_w = std::max(vmax_w, v);
      if (y > hw - edge) continue;
      const double exact = par.density * g * (hw - y);
      ep2 += (r[cp] - exact) * (r[cp] - exact);
      ++nw;
    }
  }
  const double es = std::sqrt(es2 / std::max(1, ns)) / s_max;
  const double ep = std::sqrt(ep2 / std::max(1, nw)) / p_max;
  std::printf("# submerged %s at t = %.4g s: soil %.4g m, water %.4g m deep, n %.3g, rho_s %.5g, "
              "rho_w %.5g; buoyant weight (1 - n)(rho_s - rho_w) g = %.5g N/m3\n",
              dir.c_str(), last.time, hs - bed, hw - bed, n, par.soil_density, par.density, gamma_b);
  std::printf("# columns: measure value reference relative_error\n");
  std::printf("effective_stress_rms %.5g %.5g %.4f\n", es * s_max, s_max, es);
  std::printf("water_pressure_rms %.5g %.5g %.4f\n", ep * p_max, p_max, ep);
  std::printf("soil_speed_max %.4g 0 %.4g\n", vmax_s, vmax_s / std::sqrt(g * (hw - bed)));
  std::printf("water_speed_max %.4g 0 %.4g\n", vmax_w, vmax_w / std::sqrt(g * (hw - bed)));
  const double err = std::max(es, ep);
  return verdict(err, bound);
}

int drag(const std::string& dir, sph::cli::Parser& cli) {
  const double bound = cli.get_double("--max-error", -1);
  cli.finish();
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  if (par.mode != sph::Mode::SoilWater || par.dimension != 2)
    throw sph::InputError({dir + "/2.dat", 0, "NNB"}, "drag compares a 2D soil-water run (NNB 3)");
  sph::io::StateHeader header;
  const sph::ParticleSet fc =
      sph::io::read_state<2>(dir + "/FC.DAT", par.mode, par.particle_count, header, false);
  const double n = par.porosity;
  const double gk = std::hypot(par.gx, par.gy) > 0 ? std::hypot(par.gx, par.gy) : 9.81;
  const double C = n * n * par.density * gk / par.permeability;
  const double lambda = C * (1.0 / (n * par.density) + 1.0 / ((1 - n) * par.soil_density));
  const sph::io::ColumnTable move(dir + "/MOVE.MGF");
  const int cid = move.require("id"), cpm = move.require("pmat"), cx = move.require("x"),
            cy = move.require("y"), cvx = move.require("vx"), cvy = move.require("vy");
  // The interior: farther than a kernel support from the block's edges at the start.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& r : move.blocks().front().rows) {
    x0 = std::min(x0, r[cx]); x1 = std::max(x1, r[cx]);
    y0 = std::min(y0, r[cy]); y1 = std::max(y1, r[cy]);
  }
  const double e = 2.4 * par.smoothing_length;
  double dv0 = 0, err_max = 0, p0x = 0, p0y = 0, dp_max = 0, pscale = 0;
  std::printf("# drag %s: C = n^2 rho_w g / k = %.5g kg/(m3 s), lambda = %.5g 1/s (k %.3g m/s)\n",
              dir.c_str(), C, lambda, par.permeability);
  std::printf("# columns: time[s] dv_sph[m/s] dv_exact[m/s] relative_error momentum_change\n");
  bool first = true;
  for (const auto& b : move.blocks()) {
    double vw = 0, vs = 0, px = 0, py = 0, ps = 0;
    int nw = 0, ns = 0;
    for (const auto& r : b.rows) {
      const int id = static_cast<int>(r[cid]);
      const double m = fc.m[id - 1];
      px += m * r[cvx];
      py += m * r[cvy];
      ps += m * std::hypot(r[cvx], r[cvy]);
      if (r[cx] < x0 + e || r[cx] > x1 - e || r[cy] < y0 + e || r[cy] > y1 - e) continue;
      if (r[cpm] == 1) vw += r[cvx], ++nw;
      if (r[cpm] >= 2) vs += r[cvx], ++ns;
    }
    if (!nw || !ns) throw sph::InputError({move.path(), 0, "pmat"}, "no interior water or soil");
    const double dv = vw / nw - vs / ns;
    if (first) { dv0 = dv; p0x = px; p0y = py; pscale = ps; first = false; }
    const double exact = dv0 * std::exp(-lambda * b.time);
    // Judged while the relative velocity is above 1 % of its start (below, round-off rules).
    const double rel = std::abs(dv - exact) / std::abs(dv0);
    if (std::abs(exact) > 0.01 * std::abs(dv0)) err_max = std::max(err_max, rel);
    const double dp = std::hypot(px - p0x, py - p0y) / std::max(pscale, 1e-300);
    dp_max = std::max(dp_max, dp);
    std::printf("%.5g %.6g %.6g %.5f %.3g\n", b.time, dv, exact, rel, dp);
  }
  std::printf("relative_velocity_error_max %.5f (of the initial relative velocity)\n", err_max);
  std::printf("momentum_change_max %.3g (of the initial sum of m |v|)\n", dp_max);
  // The drag alone keeps momentum to round-off (tests/unit/physics/drag_biot_test.cpp); the
  // change reported here comes from the pressure terms at the block's edges, where the porosity
  // differs between neighbours and the -n grad p split of the mixture is not pairwise
  // antisymmetric (docs/validation-liquefaction.md).
  return verdict(err_max, bound);
}

int consolidation(const std::string& dir, sph::cli::Parser& cli) {
  const double bound = cli.get_double("--max-error", -1);
  cli.finish();
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  if (par.mode != sph::Mode::SoilWater || !par.excess_pore_pressure)
    throw sph::InputError({dir + "/2.dat", 0, "EXCESS"},
                          "consolidation compares a soil-water run started with EXCESS 1");
  if (!(par.sound_speed > 0))
    throw sph::InputError({dir + "/2.dat", 0, "C0"}, "give the water's sound speed: K_w = rho c0^2 enters c_v");
  // 2D: y up; 3D: z up, and the judged region the middle half across y as well as x.
  const bool three = par.dimension == 3;
  const double dx = par.spacing, n = par.porosity,
               g = std::sqrt(par.gx * par.gx + par.gy * par.gy + par.gz * par.gz);
  const double nu = par.poisson;
  const double e_oed = par.young * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  const double gamma_w = par.density * g;
  const double k_w = par.density * par.sound_speed * par.sound_speed;
  const double cv = sph::analysis::consolidation_coefficient(par.permeability, gamma_w, e_oed, n, k_w);
  const double gamma_b = (1 - n) * (par.soil_density - par.density) * g;
  const sph::io::ColumnTable move(dir + "/MOVE.MGF");
  // The excess pore pressure is the run's own output (physics/excess_pore_pressure.h).
  const int cid = move.require("id"), cpm = move.require("pmat"), cx = move.require("x"),
            cy = move.require("y"), cpex = move.require("pex");
  const int cup = three ? move.require("z") : cy;
  // The layer from the first frame; the judged region is the middle half of its width (and,
  // in 3D, of its depth across y).
  std::map<int, double> y0;
  double top = -1e300, bed = 1e300, xa = 1e300, xb = -1e300, ya = 1e300, yb = -1e300;
  for (const auto& r : move.blocks().front().rows) {
    if (r[cpm] < 2) continue;
    y0[static_cast<int>(r[cid])] = r[cup];
    top = std::max(top, r[cup] + 0.5 * dx);
    bed = std::min(bed, r[cup] - 0.5 * dx);
    xa = std::min(xa, r[cx]);
    xb = std::max(xb, r[cx]);
    ya = std::min(ya, r[cy]);
    yb = std::max(yb, r[cy]);
  }
  const double H = top - bed, xm0 = xa + 0.25 * (xb - xa), xm1 = xb - 0.25 * (xb - xa);
  const double ym0 = ya + 0.25 * (yb - ya), ym1 = yb - 0.25 * (yb - ya);
  const double s_final = gamma_b * H * H / (2 * e_oed);
  std::printf("# consolidation %s: H %.4g m, E_oed %.5g Pa, K_w %.5g Pa, c_v %.5g m2/s, "
              "final settlement %.5g m\n", dir.c_str(), H, e_oed, k_w, cv, s_final);
  std::printf("# columns: time[s] T_v settlement_sph[m] settlement_terzaghi[m] error/final "
              "isochrone_rms/(gamma' H)\n");
  double err_s = 0, err_u = 0;
  for (const auto& b : move.blocks()) {
    const double T = cv * b.time / (H * H);
    double settle = 0.0, u2 = 0.0;
    int ntop = 0, nu2 = 0;
    for (const auto& r : b.rows) {
      if (r[cpm] < 2 || r[cx] < xm0 || r[cx] > xm1) continue;
      if (three && (r[cy] < ym0 || r[cy] > ym1)) continue;
      const auto it = y0.find(static_cast<int>(r[cid]));
      if (it == y0.end()) continue;
      if (it->second > top - dx) settle += it->second - r[cup], ++ntop;
      const double z = (top - it->second) / H;   // initial depth below the surface, over H
      const double u = r[cpex];
      const double ref = gamma_b * H * sph::analysis::terzaghi_excess_self_weight(z, T);
      u2 += (u - ref) * (u - ref);
      ++nu2;
    }
    settle = ntop ? settle / ntop : 0.0;
    const double sref = s_final * sph::analysis::terzaghi_degree_self_weight(T);
    const double es = std::abs(settle - sref) / s_final;
    const double eu = std::sqrt(u2 / std::max(1, nu2)) / (gamma_b * H);
    std::printf("%.4g %.4f %.5g %.5g %.4f %.4f\n", b.time, T, settle, sref, es, eu);
    if (T >= 0.05 && T <= 1.0) {
      err_s = std::max(err_s, es);
      err_u = std::max(err_u, eu);
    }
  }
  std::printf("settlement_error_max %.4f (of the final settlement, 0.05 <= T_v <= 1)\n", err_s);
  std::printf("isochrone_error_max %.4f (RMS over the layer, of gamma' H, 0.05 <= T_v <= 1)\n", err_u);
  const double err = std::max(err_s, err_u);
  return verdict(err, bound);
}

int darcy(const std::string& dir, sph::cli::Parser& cli) {
  const double bound = cli.get_double("--max-error", -1);
  double from = cli.get_double("--from", -1);
  cli.finish();
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double length = par.periodic_x1 - par.periodic_x0;
  if (par.mode != sph::Mode::SoilWater || par.dimension != 2 || !(length > 0) ||
      par.head_gradient == 0)
    throw sph::InputError({dir + "/2.dat", 0, "HEADGRAD"},
                          "darcy compares a 2D soil-water run, periodic along x (PERX0, PERX1), "
                          "with a head gradient (HEADGRAD)");
  const double n = par.porosity, i = par.head_gradient, dx = par.spacing;
  const double gk = std::hypot(par.gx, par.gy) > 0 ? std::hypot(par.gx, par.gy) : 9.81;
  const double G = par.young / (2 * (1 + par.poisson));
  const double f = par.density * gk * i;   // the seepage force per unit volume
  const sph::io::ColumnTable move(dir + "/MOVE.MGF");
  const int cid = move.require("id"), cpm = move.require("pmat"), cx = move.require("x"),
            cy = move.require("y"), cvx = move.require("vx");
  const auto& frames = move.blocks();
  if (frames.size() < 3) throw sph::InputError({move.path(), 0, "frame"}, "needs at least three frames");
  const double t_end = frames.back().time;
  if (from < 0) from = 0.5 * t_end;
  // Unwrapped x of every particle, frame after frame (a frame's step is far below L / 2).
  std::map<int, double> last_x, unwrapped, x_start;
  std::map<int, int> phase;
  double bed = 1e300, top = -1e300;
  // Soil layers (materials 2, 3, ...): each one's height range, for its own flux.
  std::map<int, std::pair<double, double>> layer;
  for (const auto& r : frames.front().rows) {
    const int id = static_cast<int>(r[cid]);
    if (r[cpm] < 1) continue;
    phase[id] = static_cast<int>(r[cpm]);
    last_x[id] = unwrapped[id] = x_start[id] = r[cx];
    if (r[cpm] >= 2) {
      bed = std::min(bed, r[cy] - 0.5 * dx), top = std::max(top, r[cy] + 0.5 * dx);
      auto ins = layer.try_emplace(static_cast<int>(r[cpm]), r[cy] - 0.5 * dx, r[cy] + 0.5 * dx);
      ins.first->second.first = std::min(ins.first->second.first, r[cy] - 0.5 * dx);
      ins.first->second.second = std::max(ins.first->second.second, r[cy] + 0.5 * dx);
    }
  }
  const double H = top - bed;
  // Layers side by side along the flow: the column's flux is the thickness-weighted mean k.
  double k_mean = par.permeability;
  if (!par.soil_materials.empty()) {
    double kh = 0.0;
    for (const auto& [m, range] : layer) kh += par.permeability_of(m) * (range.second - range.first);
    k_mean = kh / H;
  }
  const double q_exact = k_mean * i;
  const int rows = std::max(1, static_cast<int>(std::lround(H / dx)));
  std::map<int, double> y0;
  for (const auto& r : frames.front().rows) y0[static_cast<int>(r[cid])] = r[cy];
  // The soil's displacement per row, averaged over the window (trapezoids in time).
  std::vector<double> u_row(rows, 0.0), w_row(rows, 0.0);
  double t_prev = frames.front().time;
  std::vector<double> row_prev(rows, 0.0);
  std::vector<double> flux_from_w, flux_from_s, flux_to_w, flux_to_s;
  double vw_from = 0;
  double xw_from = 0, xs_from = 0, xwi_from = 0, xsi_from = 0, t_from = -1;
  // The interior: farther than a kernel support from the floor and from the surface.
  const double edge = 2.4 * par.smoothing_length;
  double window = 0.0;
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const auto& b = frames[k];
    double sw = 0, ss = 0, swi = 0, ssi = 0, vw = 0;
    int nw = 0, ns = 0, nwi = 0, nsi = 0;
    std::vector<double> row_sum(rows, 0.0), roww_sum(rows, 0.0);
    std::vector<int> row_n(rows, 0), roww_n(rows, 0);
    for (const auto& r : b.rows) {
      const int id = static_cast<int>(r[cid]);
      auto it = phase.find(id);
      if (it == phase.end()) continue;
      double d = r[cx] - last_x[id];
      if (d > 0.5 * length) d -= length;
      if (d < -0.5 * length) d += length;
      unwrapped[id] += d;
      last_x[id] = r[cx];
      const double u = unwrapped[id] - x_start[id];
      const bool inner = y0[id] > bed + edge && y0[id] < top - edge;
      const int row = std::clamp(static_cast<int>((y0[id] - bed) / dx), 0, rows - 1);
      if (it->second == 1) {
        sw += u, ++nw;
        vw += r[cvx];
        if (inner) swi += u, ++nwi;
        roww_sum[row] += u;
        ++roww_n[row];
      } else {
        if (inner) ssi += u, ++nsi;
        ss += u, ++ns;
        row_sum[row] += u;
        ++row_n[row];
      }
    }
    if (!nw || !ns) throw sph::InputError({move.path(), 0, "pmat"}, "needs water (1) and soil (2) particles");
    std::vector<double> row_mean(rows, 0.0), roww_mean(rows, 0.0);
    for (int j = 0; j < rows; ++j) row_mean[j] = row_n[j] ? row_sum[j] / row_n[j] : 0.0;
    for (int j = 0; j < rows; ++j) roww_mean[j] = roww_n[j] ? roww_sum[j] / roww_n[j] : 0.0;
    if (b.time >= from - 1e-12) {
      if (t_from < 0) {
        flux_from_w = roww_mean;
        flux_from_s = row_mean;
        t_from = b.time, xw_from = sw / nw, xs_from = ss / ns, vw_from = vw / nw;
        xwi_from = swi / std::max(1, nwi), xsi_from = ssi / std::max(1, nsi);
      } else {
        const double dt = b.time - t_prev;
        for (int j = 0; j < rows; ++j) u_row[j] += 0.5 * dt * (row_mean[j] + row_prev[j]);
        window += dt;
      }
    }
    row_prev = row_mean;
    flux_to_w = roww_mean;
    flux_to_s = row_mean;
    t_prev = b.time;
    if (k + 1 == frames.size()) {
      if (!(t_from >= 0) || !(b.time > t_from))
        throw sph::InputError({move.path(), 0, "time"}, "the window from --from holds no two frames");
      const double q = n * ((sw / nw - xw_from) - (ss / ns - xs_from)) / (b.time - t_from);
      // The water's momentum balance, n rho_w dv_w/dt = n rho_w g i - R, makes the window's
      // mean flux k (i - <dv_w/dt> / g): the column still rings (its shear wave), and the
      // window's mean acceleration is the change of the water's mean velocity over it.
      const double accel = (vw / nw - vw_from) / (b.time - t_from);
      const double q_ref = k_mean * (i - accel / gk);
      const double err = std::abs(q - q_ref) / q_exact;
      const double qi = n * ((swi / std::max(1, nwi) - xwi_from) - (ssi / std::max(1, nsi) - xsi_from)) /
                        (b.time - t_from);
      std::printf("# the water's mean acceleration over the window %.4g m/s2: the reference flux "
                  "k (i - a / g) = %.6g m/s\n", accel, q_ref);
      std::printf("# darcy %s: k %.4g m/s, i %.4g, n %.3g: Darcy flux k i = %.5g m/s, seepage speed "
                  "k i / n = %.5g m/s; window %.4g .. %.4g s\n",
                  dir.c_str(), k_mean, i, n, q_exact, q_exact / n, t_from, b.time);
      std::printf("# soil %.4g m deep, G %.5g Pa, seepage force gamma_w i = %.5g N/m3: u(H) = %.5g m\n",
                  H, G, f, f * H * H / (2 * G));
      std::printf("# columns: height[m] u_sph[m] u_exact[m] q_sph[m/s]\n");
      const double u_top = f * H * H / (2 * G);
      double e2 = 0;
      std::map<int, std::pair<double, int>> layer_flux;   // material: sum of row fluxes, rows
      for (int j = 0; j < rows; ++j) {
        const double y = (j + 0.5) * dx;
        const double exact = f * (H * y - 0.5 * y * y) / G;
        const double u = u_row[j] / window;
        e2 += (u - exact) * (u - exact);
        const double qr = n * ((flux_to_w[j] - flux_from_w[j]) - (flux_to_s[j] - flux_from_s[j])) /
                          (b.time - t_from);
        std::printf("%.4g %.5g %.5g %.5g\n", y, u, exact, qr);
        // A layer's interior rows: a kernel support from its faces.
        for (const auto& [m, range] : layer)
          if (bed + y > range.first + edge && bed + y < range.second - edge)
            layer_flux[m].first += qr / n * par.porosity_of(m), ++layer_flux[m].second;
      }
      std::printf("# columns: measure value reference relative_error\n");
      std::printf("darcy_flux %.6g %.6g %.5f\n", q, q_ref, err);
      std::printf("darcy_flux_interior %.6g %.6g %.5f\n", qi, q_ref, std::abs(qi - q_ref) / q_exact);
      std::printf("darcy_flux_against_k_i %.6g %.6g %.5f\n", q, q_exact, std::abs(q - q_exact) / q_exact);
      std::printf("soil_shear_rms %.5g %.5g %.5f\n", std::sqrt(e2 / rows), u_top,
                  std::sqrt(e2 / rows) / u_top);
      if (!par.soil_materials.empty())
        for (const auto& [m, acc] : layer_flux) {
          if (acc.second == 0) continue;
          const double km = par.permeability_of(m), qm = acc.first / acc.second;
          const double refm = km * (i - accel / gk);
          std::printf("darcy_flux_material_%d %.6g %.6g %.5f\n", m, qm, refm,
                      std::abs(qm - refm) / (km * i));
        }
      return verdict(err, bound);
    }
  }
  return 2;
}

int fronts(const std::string& dir, sph::cli::Parser& cli) {
  cli.finish();
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  if (par.mode != sph::Mode::SoilWater)
    throw sph::InputError({dir + "/2.dat", 0, "NNB"}, "fronts reads a soil-water run (NNB 3)");
  const sph::io::ColumnTable move(dir + "/MOVE.MGF");
  const int cpm = move.require("pmat"), cx = move.require("x");
  std::printf("# fronts %s: farthest particle along +x of each phase [m]\n", dir.c_str());
  std::printf("# columns: time[s] soil_front[m] water_front[m] water_ahead[m]\n");
  double s0 = 0, w0 = 0, s = 0, w = 0;
  bool first = true;
  for (const auto& b : move.blocks()) {
    s = w = -1e300;
    for (const auto& r : b.rows) {
      if (r[cpm] >= 2) s = std::max(s, r[cx]);
      if (r[cpm] == 1) w = std::max(w, r[cx]);
    }
    if (first) { s0 = s; w0 = w; first = false; }
    std::printf("%.4g %.5g %.5g %.4g\n", b.time, s, w, w - s);
  }
  std::printf("soil_runout %.5g\nwater_runout %.5g\nwater_ahead %.4g\n", s - s0, w - w0, w - s);
  return 0;
}

int body(int argc, char** argv) {
  sph::cli::Parser cli(
      "validate_liquefaction", "tilted-layer|submerged|drag|consolidation|darcy|fronts DIR [options]",
      "Validation measures of a liquefied-soil run in DIR (2.dat, MOVE.MGF, STEP.DAT).",
      {{"--series", "", "FILE", "write the compared surfaces to FILE"},
       {"--max-error", "", "E", "exit status 3 when the main error exceeds E"},
       {"--hamada", "", "", "tilted-layer: also the book's 6.3 comparison (Tables 6.4, 6.5)"},
       {"--from", "", "T", "darcy: the window starts at T s (default: half the run)"}},
      2);
  if (!cli.parse(argc, argv)) return 0;
  if (cli.positional().size() != 2) {
    cli.problem("expected a case (tilted-layer, submerged, drag, consolidation, darcy, fronts) and a run folder");
    cli.finish();
  }
  const std::string what = cli.positional()[0], dir = cli.positional()[1];
  if (what == "tilted-layer") return tilted_layer(dir, cli);
  if (what == "submerged") return submerged(dir, cli);
  if (what == "drag") return drag(dir, cli);
  if (what == "consolidation") return consolidation(dir, cli);
  if (what == "darcy") return darcy(dir, cli);
  if (what == "fronts") return fronts(dir, cli);
  cli.problem("unknown case '" + what + "' (tilted-layer, submerged, drag, consolidation, darcy, fronts)");
  cli.finish();
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  return sph::cli::guarded_main("validate_liquefaction", body, argc, argv);
}
