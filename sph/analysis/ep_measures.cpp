#include "sph/analysis/ep_measures.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "sph/core/error.h"
#include "sph/geometry/velocity_profile.h"
#include "sph/io/column_table.h"
#include "sph/physics/jaumann_rate.h"
#include "sph/physics/modified_cam_clay.h"

namespace sph::analysis {

namespace {
void push_state(StressPath& out, double t, double gamma, const physics::Stress2& s) {
  out.time.push_back(t);
  out.gamma.push_back(gamma);
  out.sxx.push_back(s.xx);
  out.syy.push_back(s.yy);
  out.szz.push_back(s.zz);
  out.sxy.push_back(s.xy);
  out.p.push_back(physics::pressure(s));
  out.q.push_back(physics::von_mises_q(s));
}
}  // namespace

StressPath read_stress_path(const std::string& step_dat, int track_id) {
  io::ColumnTable t(step_dat);
  // A 3D run sheared in the x-z plane (the extruded section): its section plane is the 2D
  // plane, so x-z-y read as x-y-z and sxz / exz as the in-plane shear.
  const bool section3 = t.column("sxz") >= 0;
  const int cid = t.require("id"), ct = t.require("time"), cxx = t.require("sxx"),
            cyy = t.require(section3 ? "szz" : "syy"), czz = t.require(section3 ? "syy" : "szz"),
            cxy = t.require(section3 ? "sxz" : "sxy"), cexy = t.require(section3 ? "exz" : "exy");
  StressPath out;
  for (const auto& b : t.blocks())
    for (const auto& r : b.rows) {
      if (track_id == 0) track_id = static_cast<int>(r[cid]);
      if (static_cast<int>(r[cid]) != track_id) continue;
      push_state(out, r[ct], 2.0 * r[cexy], {r[cxx], r[cyy], r[czz], r[cxy]});
    }
  if (out.time.empty()) throw InputError({step_dat, 0, "id"}, "no rows of the tracked particle");
  return out;
}

StressPath simple_shear_cam_clay(const Parameters& par, double gamma_max, int steps) {
  const physics::CamClay m =
      physics::make_cam_clay(par.mcc_lambda, par.mcc_kappa, par.mcc_M, par.poisson);
  physics::CamClayState st = physics::cam_clay_initial_state(par.mcc_p0, par.mcc_ocr, par.mcc_e0);
  StressPath out;
  push_state(out, 0.0, 0.0, st.stress);
  const double dg = gamma_max / steps;
  physics::VelocityGradient L;
  L.xy = 1.0;   // d v_x / d y; "time" is gamma
  for (int k = 1; k <= steps; ++k) {
    st.stress = physics::jaumann_step(
        st.stress, L, dg, physics::RotationScheme::Strang,
        [&](const physics::Stress2& a, const physics::Strain2& de) {
          physics::CamClayState in = st;
          in.stress = a;
          const physics::CamClayResult r = physics::modified_cam_clay_update(m, in, de);
          st.pc = r.state.pc;
          st.e = r.state.e;
          return r.state.stress;
        });
    push_state(out, k * dg, k * dg, st.stress);
  }
  return out;
}

std::vector<double> mean_crossings(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> out;
  if (y.size() < 2) return out;
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  for (std::size_t k = 1; k < y.size(); ++k) {
    const double a = y[k - 1] - mean, b = y[k] - mean;
    if ((a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0))
      out.push_back(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b));
  }
  return out;
}

double period_from_crossings(const std::vector<double>& c) {
  if (c.size() < 2) return 0.0;
  return 2.0 * (c.back() - c.front()) / static_cast<double>(c.size() - 1);
}

double beam_omega(double young, double rho, double length, double thickness) {
  const double k = geometry::kCantileverKL / length;
  return std::sqrt(young * thickness * thickness * std::pow(k, 4) / (12.0 * rho));
}

double bar_omega(double young, double poisson, double rho, double length, double thickness,
                 double width, bool plane_strain) {
  const double k = 0.5 * 3.14159265358979323846 / length;
  const double c2 = plane_strain ? young / (rho * (1.0 - poisson * poisson)) : young / rho;
  const double nu = plane_strain ? poisson / (1.0 - poisson) : poisson;
  const double r2 = plane_strain ? thickness * thickness / 12.0
                                 : (width * width + thickness * thickness) / 12.0;
  return std::sqrt(c2 * k * k / (1.0 + nu * nu * k * k * r2));
}

double plate_omega(double young, double poisson, double rho, double length, double thickness) {
  const double k = geometry::kCantileverKL / length;
  return std::sqrt(young * thickness * thickness * std::pow(k, 4) /
                   (12.0 * rho * (1.0 - poisson * poisson)));
}

Deposit final_deposit(const std::string& move_mgf, double dx, double x0, int min_layers) {
  io::ColumnTable t(move_mgf);
  const int cpm = t.require("pmat"), cx = t.require("x"), cy = t.require("y");
  if (t.blocks().empty()) throw InputError({move_mgf, 0, ""}, "no frames");
  const auto& rows = t.blocks().back().rows;
  std::map<long, double> top;
  std::map<long, int> count;
  Deposit d;
  double ymin = 1e300;
  for (const auto& r : rows)
    if (r[cpm] != 0) ymin = std::min(ymin, r[cy]);
  for (const auto& r : rows) {
    if (r[cpm] == 0) continue;
    const long b = static_cast<long>(std::floor((r[cx] - x0) / dx));
    const double h = r[cy] - ymin + dx;   // bottom row centre is dx/2 above the floor
    auto it = top.find(b);
    if (it == top.end() || h > it->second) top[b] = h;
    ++count[b];
    d.front = std::max(d.front, r[cx]);
  }
  for (const auto& [b, h] : top) {
    d.x.push_back(x0 + (b + 0.5) * dx);
    d.height.push_back(h);
    if (count[b] >= min_layers && h >= (min_layers - 0.5) * dx) d.toe = x0 + (b + 1) * dx;
  }
  if (!d.height.empty()) d.height_at_wall = d.height.front();
  return d;
}

Deposit final_deposit_radial(const std::string& move_mgf, double dx, int min_layers) {
  io::ColumnTable t(move_mgf);
  const int cpm = t.require("pmat"), cx = t.require("x"), cy = t.require("y"),
            cz = t.require("z");
  if (t.blocks().empty()) throw InputError({move_mgf, 0, ""}, "no frames");
  const auto& rows = t.blocks().back().rows;
  double zmin = 1e300;
  for (const auto& r : rows)
    if (r[cpm] != 0) zmin = std::min(zmin, r[cz]);
  std::map<std::pair<long, long>, double> top;   // plan cell -> thickness
  Deposit d;
  for (const auto& r : rows) {
    if (r[cpm] == 0) continue;
    const std::pair<long, long> c{static_cast<long>(std::floor(r[cx] / dx)),
                                  static_cast<long>(std::floor(r[cy] / dx))};
    const double h = r[cz] - zmin + dx;
    auto it = top.find(c);
    if (it == top.end() || h > it->second) top[c] = h;
    d.front = std::max(d.front, std::hypot(r[cx], r[cy]));
  }
  auto ring = [&](long i, long j) {
    return static_cast<long>(std::floor(std::hypot((i + 0.5) * dx, (j + 0.5) * dx) / dx));
  };
  const long reach = static_cast<long>(std::ceil(d.front / dx)) + 1;
  std::map<long, double> sum;
  std::map<long, int> cells;
  for (long i = -reach; i < reach; ++i)
    for (long j = -reach; j < reach; ++j) {
      const long b = ring(i, j);
      ++cells[b];
      const auto it = top.find({i, j});
      sum[b] += it == top.end() ? 0.0 : it->second;
    }
  for (const auto& [b, n] : cells) {
    const double h = sum[b] / n;
    d.x.push_back((b + 0.5) * dx);
    d.height.push_back(h);
    if (h >= (min_layers - 0.5) * dx) d.toe = (b + 1) * dx;
  }
  if (!d.height.empty()) d.height_at_wall = d.height.front();
  return d;
}

}  // namespace sph::analysis
