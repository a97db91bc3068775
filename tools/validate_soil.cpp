// validate_soil: the validation measures of the Bingham soil scenes (NNB = 2).
//   validate_soil rest DIR          kinetic energy history, displacement, spread: does it stop?
//   validate_soil yield-slump DIR   final deposit against h^2 = 2 tau_y (L - x) / (rho g)
//   validate_soil poiseuille DIR    velocity profile against the Bingham plane Poiseuille flow
//   validate_soil impact DIR        peak force on a gauge, per metre and over the flume width
//                                   (--smooth T: also the peak of its running mean over T s)
//   validate_soil slide DIR         a block on a Coulomb bed (WALLPHI): its acceleration from
//                                   t = --from T on against g_x - |g_y| tan(delta), or at rest
//   validate_soil heap DIR          a cohesionless heap (c = 0) against its friction angle: one
//                                   below phi stands (its profile unchanged, no creep), one
//                                   above it slumps to phi or flatter
// DIR holds 2.dat and MOVE.MGF (FORCE.DAT for impact) of a run. Results go to stdout;
// --series FILE writes the compared curves; --max-error E makes the exit status 3 when the
// main error exceeds E.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "sph/analysis/bingham.h"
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
  std::vector<int> id;
  std::vector<Vec2> x, v;
};

std::vector<Frame> material_frames(const sph::io::ColumnTable& t) {
  const int cid = t.require("id"), cpm = t.require("pmat"), cx = t.require("x"),
            cy = t.require("y"), cvx = t.require("vx"), cvy = t.require("vy");
  std::vector<Frame> out;
  for (const auto& b : t.blocks()) {
    Frame f{b.time, {}, {}, {}};
    for (const auto& r : b.rows) {
      if (r[cpm] == 0) continue;
      f.id.push_back(static_cast<int>(r[cid]));
      f.x.push_back({r[cx], r[cy]});
      f.v.push_back({r[cvx], r[cvy]});
    }
    out.push_back(std::move(f));
  }
  if (out.empty() || out.front().x.empty())
    throw sph::InputError({t.path(), 0, ""}, "no material particles in any frame");
  return out;
}

std::unique_ptr<sph::io::AtomicFile> series_file(sph::cli::Parser& cli, const std::string& head) {
  if (!cli.has("--series")) return nullptr;
  auto f = std::make_unique<sph::io::AtomicFile>(cli.get("--series"));
  f->stream() << head;
  return f;
}

int verdict(double error, double bound) {
  if (bound > 0 && !(error <= bound)) {
    std::fprintf(stderr, "validate_soil: error %g above the bound %g\n", error, bound);
    return 3;
  }
  return 0;
}

// Kinetic energy per unit mass (the particles of one material have equal mass) [J/kg].
double specific_kinetic_energy(const Frame& f) {
  double e = 0.0;
  for (const Vec2& v : f.v) e += 0.5 * dot(v, v);
  return e / static_cast<double>(f.v.size());
}

int rest(const std::string& dir, sph::cli::Parser& cli) {
  const double bound = cli.get_double("--max-error", -1);
  cli.finish();
  const auto frames = material_frames(sph::io::ColumnTable(dir + "/MOVE.MGF"));
  auto sf = series_file(cli, "# validate_soil rest " + dir +
                                 "\n# columns: time[s] ke[J/kg] spread[m] height[m]\n");
  double peak = 0.0;
  std::map<int, Vec2> x0;
  for (std::size_t k = 0; k < frames[0].id.size(); ++k) x0[frames[0].id[k]] = frames[0].x[k];
  for (const Frame& f : frames) {
    const double e = specific_kinetic_energy(f);
    peak = std::max(peak, e);
    if (sf) {
      double lo = 1e300, hi = -1e300, top = -1e300;
      for (const Vec2& p : f.x) lo = std::min(lo, p.x), hi = std::max(hi, p.x), top = std::max(top, p.y);
      sf->stream() << f.time << " " << e << " " << hi - lo << " " << top << "\n";
    }
  }
  if (sf) sf->commit();
  const Frame& last = frames.back();
  double lo = 1e300, hi = -1e300, top = -1e300, disp = 0.0, vmax = 0.0;
  for (std::size_t k = 0; k < last.x.size(); ++k) {
    lo = std::min(lo, last.x[k].x);
    hi = std::max(hi, last.x[k].x);
    top = std::max(top, last.x[k].y);
    vmax = std::max(vmax, norm(last.v[k]));
    auto it = x0.find(last.id[k]);
    if (it != x0.end()) disp = std::max(disp, norm(last.x[k] - it->second));
  }
  // The last quarter of the frames: the largest energy there against the peak.
  double tail = 0.0;
  for (std::size_t k = frames.size() - std::max<std::size_t>(1, frames.size() / 4); k < frames.size(); ++k)
    tail = std::max(tail, specific_kinetic_energy(frames[k]));
  const double ratio = peak > 0 ? specific_kinetic_energy(last) / peak : 0.0;
  const double tail_ratio = peak > 0 ? tail / peak : 0.0;
  std::printf("# kinetic energy per unit mass of the material; positions at the last frame\n");
  std::printf("# columns: measure value\n");
  std::printf("ke_peak %.6g\nke_final %.6g\nke_ratio %.6g\nke_tail_ratio %.6g\n", peak,
              specific_kinetic_energy(last), ratio, tail_ratio);
  std::printf("v_max_final %.6g\ndisplacement_max %.6g\nspread %.6g\nleft %.6g\nright %.6g\nheight %.6g\n",
              vmax, disp, hi - lo, lo, hi, top);
  return verdict(tail_ratio, bound);
}

int yield_slump(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double xc = cli.get_double("--center", 0.0);
  const double bed = cli.get_double("--bed", 0.0);
  const double bound = cli.get_double("--max-error", -1);
  cli.finish();
  const double dx = par.spacing, g = norm(par.gravity<3>());
  const double tau_y = par.cohesion;
  if (!(tau_y > 0) || par.friction_angle != 0)
    throw sph::InputError({dir + "/2.dat", 0, "COHESION"}, "yield-slump needs c > 0 and phi = 0");
  const double k = tau_y / (par.density * g);
  const auto frames = material_frames(sph::io::ColumnTable(dir + "/MOVE.MGF"));
  const Frame& f = frames.back();
  // Right half of the (symmetric) deposit: its area from the particle count, its front.
  std::vector<Vec2> right;
  double front = xc, left_front = xc;
  for (const Vec2& p : f.x) {
    if (p.x >= xc) right.push_back(p);
    front = std::max(front, p.x + 0.5 * dx);
    left_front = std::min(left_front, p.x - 0.5 * dx);
  }
  const double area = 0.5 * static_cast<double>(f.x.size()) * dx * dx;
  const double L_ref = sph::analysis::yield_deposit_front(area, k);
  const double L = 0.5 * ((front - xc) + (xc - left_front));
  const int cols = static_cast<int>(std::ceil(L_ref / dx));
  const auto h = sph::analysis::column_heights(right, xc, dx, cols, bed);
  const double h0 = sph::analysis::yield_deposit_height(0.0, L_ref, k);
  double err = 0.0;
  int n = 0;
  auto sf = series_file(cli, "# validate_soil yield-slump " + dir +
                                 "\n# columns: x[m] h_sph[m] h_static[m]\n");
  for (int c = 0; c < cols; ++c) {
    const double x = (c + 0.5) * dx;
    const double href = sph::analysis::yield_deposit_height(x, L_ref, k);
    if (sf) sf->stream() << x << " " << h[c] << " " << href << "\n";
    if (x > 0.9 * L_ref) continue;  // the front, where the shallow solution is singular
    err += std::abs(h[c] - href);
    ++n;
  }
  if (sf) sf->commit();
  err = n ? err / n / h0 : 0.0;
  std::printf("# static shallow-layer deposit h^2 = 2 k (L - x), k = tau_y/(rho g) = %.5g m, half-area %.5g m2\n",
              k, area);
  std::printf("# columns: measure sph reference relative_error\n");
  std::printf("front_L %.5g %.5g %.4f\n", L, L_ref, std::abs(L - L_ref) / L_ref);
  std::printf("centre_height %.5g %.5g %.4f\n", h.empty() ? 0.0 : h[0], h0,
              h.empty() ? 1.0 : std::abs(h[0] - h0) / h0);
  // The column at x = 0 sits on the symmetry line, where the two halves may part by a seam
  // (a column with a notch); the highest of the first three columns is the robust centre.
  double h3 = 0.0;
  for (int c = 0; c < std::min<int>(3, static_cast<int>(h.size())); ++c) h3 = std::max(h3, h[c]);
  std::printf("centre_height_3col %.5g %.5g %.4f\n", h3, h0, std::abs(h3 - h0) / h0);
  std::printf("profile_mean %d %.4f %.4f\n", n, 0.0, err);
  std::printf("asymmetry %.5g %.5g %.4f\n", front - xc, xc - left_front,
              std::abs((front - xc) - (xc - left_front)) / L_ref);
  // Order of the deposit: the share of its particles whose nearest neighbour lies within
  // 0.8-1.2 dx (a deposit of particle strings, 0.5 dx apart within a string, falls short).
  const std::vector<double> nn = sph::geometry::nearest_neighbour_distances(f.x);
  int regular = 0;
  for (double d : nn)
    if (d >= 0.8 * dx && d <= 1.2 * dx) ++regular;
  const double share = nn.empty() ? 0.0 : static_cast<double>(regular) / nn.size();
  std::printf("regular_spacing %.4f 0.95 %.4f\n", share, std::max(0.0, 0.95 - share) / 0.95);
  return verdict(std::max(err, std::abs(L - L_ref) / L_ref), bound);
}

int heap(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double xc = cli.get_double("--center", 0.0);
  const double bed = cli.get_double("--bed", 0.0);
  const double bound = cli.get_double("--max-error", -1);
  cli.finish();
  if (par.cohesion != 0 || !(par.friction_angle > 0))
    throw sph::InputError({dir + "/2.dat", 0, "COHESION"}, "heap needs c = 0 and phi > 0");
  const double dx = par.spacing, deg = 180.0 / 3.14159265358979323846;
  const auto frames = material_frames(sph::io::ColumnTable(dir + "/MOVE.MGF"));
  if (frames.size() < 3) throw sph::InputError({dir + "/MOVE.MGF", 0, "frame"}, "fewer than 3 frames");
  const Frame& first = frames.front();
  const Frame& mid = frames[frames.size() / 2];
  const Frame& last = frames.back();
  // Toe: the outer edge of the farther side; height: the highest column.
  auto toe = [&](const Frame& f) {
    double t = 0.0;
    for (const Vec2& p : f.x) t = std::max(t, std::abs(p.x - xc) + 0.5 * dx);
    return t;
  };
  const double toe0 = toe(first), toe1 = toe(last);
  const int cols = static_cast<int>(std::ceil(std::max(toe0, toe1) / dx));
  // The heap folded about its centre line (the higher of the two sides in each column).
  const auto h0 = sph::analysis::folded_column_heights(first.x, xc, dx, cols, bed);
  const auto hm = sph::analysis::folded_column_heights(mid.x, xc, dx, cols, bed);
  const auto h1 = sph::analysis::folded_column_heights(last.x, xc, dx, cols, bed);
  const double top0 = *std::max_element(h0.begin(), h0.end());
  const double top1 = *std::max_element(h1.begin(), h1.end());
  // Profile changes over the initial footprint, as a share of the initial height.
  double change = 0.0, creep = 0.0;
  int n = 0;
  for (int c = 0; c < cols; ++c) {
    if (!(h0[c] > 0)) continue;
    change += std::abs(h1[c] - h0[c]);
    creep += std::abs(h1[c] - hm[c]);
    ++n;
  }
  change = n ? change / n / top0 : 0.0;
  creep = n ? creep / n / top0 : 0.0;
  const double slope0 = std::atan(top0 / toe0) * deg, slope1 = std::atan(top1 / toe1) * deg;
  const double phi = par.friction_angle;
  auto sf = series_file(cli, "# validate_soil heap " + dir +
                                 "\n# columns: x[m] h_initial[m] h_mid[m] h_final[m]\n");
  if (sf) {
    for (int c = 0; c < cols; ++c)
      sf->stream() << xc + (c + 0.5) * dx << " " << h0[c] << " " << hm[c] << " " << h1[c] << "\n";
    sf->commit();
  }
  const bool below = slope0 < phi;
  std::printf("# cohesionless heap, phi = %g deg, mean initial slope %.4g deg: %s\n", phi, slope0,
              below ? "below phi, it must stand" : "above phi, it must slump to phi or flatter");
  std::printf("# profile changes over the initial footprint, mean |dh| / initial height; the creep "
              "from the middle frame (t = %g s) to the last (t = %g s)\n", mid.time, last.time);
  std::printf("# columns: measure value\n");
  std::printf("profile_change %.5f\ncreep_second_half %.5f\n", change, creep);
  std::printf("height_initial %.6g\nheight_final %.6g\ntoe_initial %.6g\ntoe_final %.6g\n", top0,
              top1, toe0, toe1);
  std::printf("toe_shift_dx %.3f\nslope_initial_deg %.4g\nslope_final_deg %.4g\nphi_deg %.4g\n",
              (toe1 - toe0) / dx, slope0, slope1, phi);
  // Above phi the deposit may end flatter (it runs out by its momentum), never steeper.
  const double err = below ? change : std::max(0.0, slope1 - phi) / phi;
  std::printf("relative_error %.5f\n", err);
  return verdict(err, bound);
}

int slide(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double t0 = cli.get_double("--from", 0.1);
  const double bound = cli.get_double("--max-error", -1);
  cli.finish();
  if (!(par.wall_friction > 0))
    throw sph::InputError({dir + "/2.dat", 0, "WALLPHI"}, "slide needs Coulomb walls (WALLPHI > 0)");
  const double tan_delta = std::tan(par.wall_friction * 3.14159265358979323846 / 180.0);
  // The plane is drawn level (x along it): the normal component of gravity is the vertical
  // one, y in 2D and z in 3D.
  const double g_normal = std::abs(par.dimension == 3 ? par.gz : par.gy);
  const double a_ref = sph::analysis::sliding_block_acceleration(par.gx, g_normal, tan_delta);
  const auto frames = material_frames(sph::io::ColumnTable(dir + "/MOVE.MGF"));
  // The block's mean velocity along the plane per frame; least-squares slope from t0 on.
  double st = 0, su = 0, stt = 0, stu = 0, x_from = 0, x_end = 0;
  int c = 0;
  auto sf = series_file(cli, "# validate_soil slide " + dir +
                                 "\n# columns: time[s] u_mean[m/s] u_ref[m/s]\n");
  double u_from = 0.0, t_from = -1.0, u_end = 0.0;
  for (const Frame& f : frames) {
    double u = 0.0, x = 0.0;
    for (std::size_t k = 0; k < f.v.size(); ++k) {
      u += f.v[k].x;
      x += f.x[k].x;
    }
    u /= static_cast<double>(f.v.size());
    x /= static_cast<double>(f.v.size());
    if (f.time < t0) continue;
    if (t_from < 0) { t_from = f.time; u_from = u; x_from = x; }
    if (sf) sf->stream() << f.time << " " << u << " " << u_from + a_ref * (f.time - t_from) << "\n";
    st += f.time; su += u; stt += f.time * f.time; stu += f.time * u;
    ++c;
    u_end = u;
    x_end = x;
  }
  if (sf) sf->commit();
  if (c < 3) throw sph::InputError({dir + "/MOVE.MGF", 0, "frame"}, "fewer than 3 frames after --from");
  const double a = (c * stu - st * su) / (c * stt - st * st);
  std::printf("# block on a Coulomb bed, delta = %g deg: a = g_x - |g_y| tan(delta) = %.5g m/s2 (0: at rest)\n",
              par.wall_friction, a_ref);
  std::printf("# columns: measure value\n");
  std::printf("a_sph %.6g\na_ref %.6g\n", a, a_ref);
  std::printf("u_end %.6g\ndisplacement_after_from %.6g\n", u_end, x_end - x_from);
  double err;
  if (a_ref > 0) {
    err = std::abs(a - a_ref) / a_ref;
    std::printf("relative_error %.5f\n", err);
  } else {
    err = std::abs(u_end) / (std::abs(par.gx) * frames.back().time);  // speed against free sliding
    std::printf("speed_vs_frictionless %.3g\n", err);
  }
  return verdict(err, bound);
}

int poiseuille(const std::string& dir, sph::cli::Parser& cli) {
  const sph::Parameters par = sph::io::read_parameters(dir + "/2.dat");
  const double y0 = cli.get_double("--y0", 0.0), y1 = cli.get_double("--y1", 0.0);
  const double xa = cli.get_double("--x0", -1e300), xb = cli.get_double("--x1", 1e300);
  const double bound = cli.get_double("--max-error", -1);
  if (!(y1 > y0)) cli.problem("--y0 and --y1: the two wall lines, y0 < y1, are needed");
  cli.finish();
  const double H = 0.5 * (y1 - y0), yc = 0.5 * (y0 + y1);
  const double g = norm(par.gravity<3>());
  const double tau_y = par.cohesion;
  const auto frames = material_frames(sph::io::ColumnTable(dir + "/MOVE.MGF"));
  const Frame& f = frames.back();
  const double umax = sph::analysis::bingham_poiseuille(0.0, H, par.density, g, par.viscosity, tau_y);
  // The window's particles in layers of one spacing across the channel, averaged.
  const double dx = par.spacing;
  const int layers = static_cast<int>(std::round(2 * H / dx));
  std::vector<double> sum(layers, 0.0);
  std::vector<int> cnt(layers, 0);
  for (std::size_t k = 0; k < f.x.size(); ++k) {
    if (f.x[k].x < xa || f.x[k].x > xb) continue;
    const int l = static_cast<int>(std::floor((f.x[k].y - y0) / dx));
    if (l < 0 || l >= layers) continue;
    sum[l] += f.v[k].x;
    ++cnt[l];
  }
  auto sf = series_file(cli, "# validate_soil poiseuille " + dir + " t = " + std::to_string(f.time) +
                                 " s\n# columns: y[m] u_sph[m/s] u_ref[m/s] particles\n");
  double e2 = 0.0, plug_sph = 0.0, plug_ref = 0.0;
  int n = 0, np = 0;
  const double s0 = tau_y / (par.density * g);
  for (int l = 0; l < layers; ++l) {
    if (!cnt[l]) continue;
    const double y = y0 + (l + 0.5) * dx;
    const double u = sum[l] / cnt[l];
    const double uref = sph::analysis::bingham_poiseuille(y - yc, H, par.density, g, par.viscosity, tau_y);
    if (sf) sf->stream() << y << " " << u << " " << uref << " " << cnt[l] << "\n";
    e2 += (u - uref) * (u - uref);
    ++n;
    if (std::abs(y - yc) < s0) { plug_sph += u; plug_ref += uref; ++np; }
  }
  if (sf) sf->commit();
  const double err = n && umax > 0 ? std::sqrt(e2 / n) / umax : 1.0;
  std::printf("# Bingham plane Poiseuille flow, H = %.4g m, plug half-width %.4g m, t = %.4g s\n", H,
              s0, f.time);
  std::printf("# columns: measure value\n");
  std::printf("u_max_ref %.6g\nrms_error %.5f\n", umax, err);
  if (np) std::printf("plug_velocity_sph %.6g\nplug_velocity_ref %.6g\nplug_error %.5f\n", plug_sph / np,
                      plug_ref / np, std::abs(plug_sph - plug_ref) / plug_ref);
  return verdict(err, bound);
}

int impact(const std::string& dir, sph::cli::Parser& cli) {
  const double width = cli.get_double("--width", 1.0);
  const double measured = cli.get_double("--measured", -1);
  const double bound = cli.get_double("--max-error", -1);
  const long gauge = cli.get_long("--gauge", 1);
  const double window = cli.get_double("--smooth", 0.0);
  cli.finish();
  sph::io::ColumnTable t(dir + "/FORCE.DAT");
  const int cg = t.require("gauge"), cfx = t.require("fx"), cfy = t.require("fy"),
            ct = t.require("time");
  double peak = 0.0, tpeak = 0.0;
  std::vector<std::pair<double, double>> fs;
  for (const auto& b : t.blocks())
    for (const auto& r : b.rows) {
      if (static_cast<long>(r[cg]) != gauge) continue;
      const double f = std::hypot(r[cfx], r[cfy]);
      fs.push_back({r[ct], f});
      if (f > peak) { peak = f; tpeak = r[ct]; }
    }
  if (fs.empty()) throw sph::InputError({t.path(), 0, "gauge"}, "no rows of gauge " + std::to_string(gauge));
  double tail = 0.0;
  const std::size_t k0 = fs.size() - std::max<std::size_t>(1, fs.size() / 10);
  for (std::size_t k = k0; k < fs.size(); ++k) tail += fs[k].second;
  tail /= static_cast<double>(fs.size() - k0);
  std::printf("# gauge %ld: force magnitude per metre and over the width %g m\n", gauge, width);
  std::printf("# columns: measure value\n");
  std::printf("peak_per_m %.6g\npeak_time %.6g\npeak_N %.6g\nfinal_N %.6g\n", peak, tpeak, peak * width,
              tail * width);
  // --smooth T: the peak of the running mean over T seconds (centred), a load cell's view of
  // the single-sample pressure spikes of the projection at first contact.
  double speak = 0.0, tspeak = 0.0;
  if (window > 0) {
    for (std::size_t k = 0; k < fs.size(); ++k) {
      double sum = 0.0;
      int n = 0;
      for (std::size_t j = 0; j < fs.size(); ++j)
        if (std::abs(fs[j].first - fs[k].first) <= 0.5 * window) sum += fs[j].second, ++n;
      if (n && sum / n > speak) speak = sum / n, tspeak = fs[k].first;
    }
    std::printf("smooth_window %.6g\npeak_smooth_per_m %.6g\npeak_smooth_time %.6g\npeak_smooth_N %.6g\n",
                window, speak, tspeak, speak * width);
  }
  double err = 0.0;
  if (measured > 0) {
    err = std::abs(peak * width - measured) / measured;
    std::printf("measured_N %.6g\nrelative_error %.4f\n", measured, err);
    if (window > 0)
      std::printf("relative_error_smooth %.4f\n", std::abs(speak * width - measured) / measured);
  }
  return verdict(err, bound);
}

int body(int argc, char** argv) {
  sph::cli::Parser cli(
      "validate_soil", "rest|yield-slump|poiseuille|impact|slide|heap DIR [options]",
      "Validation measures of a Bingham soil run in DIR (2.dat, MOVE.MGF, FORCE.DAT).",
      {{"--series", "", "FILE", "write the compared curves to FILE"},
       {"--max-error", "", "E", "exit status 3 when the main error exceeds E"},
       {"--center", "", "X", "yield-slump, heap: centre of the symmetric deposit [m] (0)"},
       {"--bed", "", "Y", "yield-slump, heap: bed level [m] (0)"},
       {"--y0", "", "Y", "poiseuille: lower wall line [m]"},
       {"--y1", "", "Y", "poiseuille: upper wall line [m]"},
       {"--x0", "", "X", "poiseuille: start of the measuring window [m]"},
       {"--x1", "", "X", "poiseuille: end of the measuring window [m]"},
       {"--width", "", "W", "impact: flume width [m] (1)"},
       {"--measured", "", "F", "impact: measured peak force [N]"},
       {"--gauge", "", "K", "impact: gauge number (1)"},
       {"--smooth", "", "T", "impact: also the peak of the running mean over T seconds"},
       {"--from", "", "T", "slide: start of the fit [s] (0.1)"}},
      2);
  if (!cli.parse(argc, argv)) return 0;
  if (cli.positional().size() != 2) {
    cli.problem("expected a case (rest, yield-slump, poiseuille, impact, slide, heap) and a run folder");
    cli.finish();
  }
  const std::string what = cli.positional()[0], dir = cli.positional()[1];
  if (what == "rest") return rest(dir, cli);
  if (what == "yield-slump") return yield_slump(dir, cli);
  if (what == "poiseuille") return poiseuille(dir, cli);
  if (what == "impact") return impact(dir, cli);
  if (what == "slide") return slide(dir, cli);
  if (what == "heap") return heap(dir, cli);
  cli.problem("unknown case '" + what + "' (rest, yield-slump, poiseuille, impact, slide, heap)");
  cli.finish();
  return 2;
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("validate_soil", body, argc, argv); }
