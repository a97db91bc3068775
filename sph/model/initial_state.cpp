#include "sph/model/initial_state.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "sph/geometry/gravity_columns.h"
#include "sph/kernels/kernels.h"
#include "sph/neighbors/cell_search.h"
#include "sph/neighbors/pair_list.h"
#include "sph/physics/density_summation.h"
#include "sph/physics/equation_of_state_tait.h"
#include "sph/physics/free_surface.h"
#include "sph/physics/mixture_porosity.h"

namespace sph::model {

namespace {

using geometry::Column;
using geometry::columns_across;
using Columns = geometry::GravityColumns;

// Soil layers: at each member particle, the sum of w_j dx over the members above it in its
// column across gravity, and half of its own (the weight of the column above its centre, with
// w_j a unit weight).
template <int D>
std::vector<double> column_weight_above(const ParticleSetOf<D>& s, Vec<D> g, double dx,
                                        const std::vector<char>& member,
                                        const std::vector<double>& w) {
  const int n = s.size();
  std::vector<double> out(n, 0.0);
  const double gn = norm(g);
  if (gn == 0.0) return out;
  const Vec<D> down = g / gn;
  const Columns cols = columns_across(down, dx);
  std::map<Column, std::vector<std::pair<double, int>>> column;
  for (int i = 0; i < n; ++i)
    if (member[i]) column[cols.of(s.x[i])].push_back({-dot(s.x[i], down), i});
  for (auto& [key, list] : column) {
    std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    double above = 0.0;
    for (const auto& [z, i] : list) {
      out[i] = above + 0.5 * w[i] * dx;
      above += w[i] * dx;
    }
  }
  return out;
}

// The nearest neighbour j of particle i with take(j) (the first at equal distances), and its
// distance; -1 and infinity when there is none.
template <class V, class Take>
std::pair<int, double> nearest_neighbour(const neighbors::PairListOf<V>& pairs, int i, Take take) {
  int best = -1;
  double bestr = 1e300;
  for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k)
    if (take(pairs.j[k]) && pairs.r[k] < bestr) best = pairs.j[k], bestr = pairs.r[k];
  return {best, bestr};
}

}  // namespace

template <int D>
std::vector<double> depth_below_surface(const ParticleSetOf<D>& s, Vec<D> g, double dx) {
  const int n = s.size();
  std::vector<double> depth(n, 0.0);
  const double gn = norm(g);
  if (gn == 0.0) return depth;
  const Vec<D> down = g / gn;
  const Columns cols = columns_across(down, dx);
  // Height above the lowest point along -g, and the column index across gravity.
  std::map<Column, double> top;
  auto column = [&](int i) { return cols.of(s.x[i]); };
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    const double up = -dot(s.x[i], down);
    auto it = top.find(column(i));
    if (it == top.end()) top[column(i)] = up;
    else it->second = std::max(it->second, up);
  }
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    // The surface lies half a spacing above the top particle centre.
    depth[i] = top[column(i)] + 0.5 * dx + dot(s.x[i], down);
  }
  return depth;
}

// The soil-water start (book 6.1.4): the water's partial density n rho_w inside the soil (n
// from the soil lattice around each water particle), the soil's (1 - n) rho_s, the water at
// its hydrostatic pressure (and the soil particles at the pore pressure there), and with K0 > 0
// the soil's effective geostatic stress: the dry weight of the soil above, less the buoyancy
// (1 - n) rho_w g of its part below the water surface (saturated soil).
template <int D>
void soil_water_state(ParticleSetOf<D>& s, const Parameters& p, double n0, const neighbors::PairListOf<Vec<D>>& pairs, InitialReport& rep) {
  const int n = s.size();
  const Vec<D> g = p.gravity<D>();
  const double gmag = norm(g);
  const double por = p.porosity;
  auto is_water = [&](int i) { return s.pmat[i] == 1; };
  auto is_soil = [&](int i) { return s.pmat[i] >= 2; };
  // Soil layers (materials with their own porosity): the weights of the columns above are
  // summed particle by particle; a single soil keeps the closed forms below.
  const bool layered = !p.soil_materials.empty();
  auto por_of = [&](int i) { return layered ? p.porosity_of(s.pmat[i]) : por; };
  // Depths below the water surface and below the soil surface, from one-phase copies.
  ParticleSetOf<D> only = s;
  for (int i = 0; i < n; ++i) only.pmat[i] = is_water(i) ? 1 : 0;
  const std::vector<double> dw = depth_below_surface<D>(only, g, p.spacing);
  for (int i = 0; i < n; ++i) only.pmat[i] = is_soil(i) ? 2 : 0;
  const std::vector<double> ds = depth_below_surface<D>(only, g, p.spacing);
  // A soil particle's depth below the water surface: from its nearest water neighbour (the
  // overlapping lattices share positions), 0 where no water lies around it.
  std::vector<double> dws(n, 0.0);
  const Vec<D> down = g / std::max(gmag, 1e-300);
  for (int i = 0; i < n; ++i) {
    if (!is_soil(i)) continue;
    const int j = nearest_neighbour(pairs, i, is_water).first;
    if (j >= 0) dws[i] = std::max(0.0, dw[j] + dot(s.x[i] - s.x[j], down));
  }
  // EXCESS 1: the pore water carries the soil's buoyant weight, (1 - n)(rho_s - rho_w) g times
  // the depth below the soil's surface (the water of the soil's columns, below its surface).
  std::vector<double> excess(n, 0.0);
  std::vector<char> soil_member;
  if (layered) {
    soil_member.assign(n, 0);
    for (int i = 0; i < n; ++i) soil_member[i] = is_soil(i);
  }
  if (p.excess_pore_pressure && layered) {
    // Each layer's buoyant unit weight (1 - n_m)(rho_s - rho_w) g over the column above.
    std::vector<double> w(n, 0.0);
    for (int i = 0; i < n; ++i)
      if (is_soil(i)) w[i] = (1 - por_of(i)) * (p.soil_density - p.density) * gmag;
    excess = column_weight_above<D>(s, g, p.spacing, soil_member, w);
    for (int i = 0; i < n; ++i) {
      if (!is_water(i)) continue;
      // A water particle: its nearest soil neighbour's, carried to its own depth.
      const auto [j, r] = nearest_neighbour(pairs, i, is_soil);
      excess[i] = j >= 0 && r <= 0.5 * p.spacing
                      ? std::max(0.0, excess[j] + w[j] * dot(s.x[i] - s.x[j], down))
                      : 0.0;
    }
  } else if (p.excess_pore_pressure) {
    const double gb = (1 - por) * (p.soil_density - p.density) * gmag;
    for (int i = 0; i < n; ++i) {
      if (is_soil(i)) excess[i] = gb * ds[i];
      if (!is_water(i)) continue;
      // A water particle's depth below the soil surface: that of its nearest soil neighbour.
      const auto [j, r] = nearest_neighbour(pairs, i, is_soil);
      if (j >= 0 && r <= 0.5 * p.spacing)
        excess[i] = gb * std::max(0.0, ds[j] + dot(s.x[i] - s.x[j], down));
    }
  }
  physics::TaitEOS eos{p.density, p.sound_speed, p.tait_gamma};
  if (eos.c0 <= 0) eos.c0 = physics::reference_sound_speed<D>(s, g);
  // Layers with K0: the effective vertical stress is the column's weight above, dry above the
  // water surface and buoyant below.
  std::vector<double> sv_layered;
  if (layered && p.k0 > 0) {
    std::vector<double> w(n, 0.0);
    for (int i = 0; i < n; ++i)
      if (is_soil(i)) w[i] = (1 - por_of(i)) * gmag * (p.soil_density - (dws[i] > 0 ? p.density : 0.0));
    sv_layered = column_weight_above<D>(s, g, p.spacing, soil_member, w);
  }
  const double m_soil = (1 - por) * p.soil_density / n0;
  rep.mass = p.density / n0;   // a water particle outside the soil
  for (int i = 0; i < n; ++i) {
    if (is_soil(i)) {
      const double ni = por_of(i);
      s.m[i] = layered ? (1 - ni) * p.soil_density / n0 : m_soil;
      s.rho[i] = (1 - ni) * p.soil_density;
      s.p[i] = p.density * gmag * dws[i] + excess[i];
      if (p.k0 > 0) {
        const double sv = layered ? -sv_layered[i]
                                  : -gmag * (1 - por) * (p.soil_density * ds[i] - p.density * std::min(dws[i], ds[i]));
        StressFields& st = s.stress;
        if constexpr (D == 2) {
          st.syy[i] = sv;
          st.sxx[i] = st.szz[i] = p.k0 * sv;
        } else {
          st.szz[i] = sv;
          st.sxx[i] = st.syy[i] = p.k0 * sv;
        }
        rep.max_pressure = std::max(rep.max_pressure, std::abs(sv));
      }
    } else if (is_water(i)) {
      // The soil's and the walls' kernel sums around the water particle.
      double support = 0.0, weighted = 0.0, walls = 0.0;
      for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
        const int j = pairs.j[k];
        if (is_soil(j)) {
          support += pairs.W[k] / n0;
          weighted += por_of(j) * pairs.W[k] / n0;
        } else if (s.is_boundary(j)) {
          walls += pairs.W[k] / n0;
        }
      }
      // As the scheme reads it (physics/mixture_porosity.h), the soil at its porosity n.
      const double nloc =
          physics::mixture_porosity(support, layered ? weighted : por * support, walls);
      s.m[i] = p.density * nloc / n0;
      s.p[i] = p.density * gmag * dw[i] + excess[i];
      s.rho[i] = nloc * physics::tait_density(eos, s.p[i]);
      rep.max_pressure = std::max(rep.max_pressure, s.p[i]);
    } else {
      s.m[i] = p.density / n0;
      s.rho[i] = p.density;
    }
  }
}

template <int D>
InitialReport initial_state(ParticleSetOf<D>& s, const Parameters& p) {
  const int n = s.size();
  s.allocate_state(p.mode);
  InitialReport rep;
  kernels::Kernel<D> kernel;
  kernels::make_kernel(p.kernel, p.smoothing_length, kernel);
  const double n0 = physics::lattice_number_density(kernel, p.spacing);
  rep.mass = p.density / n0;
  std::fill(s.m.begin(), s.m.end(), rep.mass);

  neighbors::NeighborRows rows;
  neighbors::cell_search(s.x, kernels::support_of(kernel), rows);
  neighbors::PairListOf<Vec<D>> pairs;
  neighbors::build_pairs(s.x, rows, kernel, pairs);
  physics::density_summation(pairs, s.m, s.rho);
  rep.density_min = 1e300;
  rep.density_max = 0.0;
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    rep.density_min = std::min(rep.density_min, s.rho[i]);
    rep.density_max = std::max(rep.density_max, s.rho[i]);
  }
  if (rep.density_max == 0.0) rep.density_min = 0.0;

  if (p.mode == Mode::SoilWater) {
    soil_water_state(s, p, n0, pairs, rep);
    return rep;
  }
  const std::vector<double> depth = depth_below_surface<D>(s, p.gravity<D>(), p.spacing);
  const double gmag = norm(p.gravity<D>());
  if (is_hydrodynamic(p.mode)) {
    physics::flag_free_surface(s.rho, p.density, p.free_surface_beta, s.free_surface);
    for (int i = 0; i < n; ++i) rep.free_surface += !s.is_boundary(i) && s.free_surface[i];
    for (int i = 0; i < n; ++i) {
      s.p[i] = s.is_boundary(i) || s.free_surface[i] ? 0.0 : p.density * gmag * depth[i];
      rep.max_pressure = std::max(rep.max_pressure, s.p[i]);
    }
    // The weakly compressible scheme integrates the density (2.55) and reads the pressure off
    // it (6.2): its initial density is the one of the hydrostatic pressure, not the summation
    // (which is low next to a free surface only because the support is truncated).
    if (p.weakly_compressible()) {
      physics::TaitEOS eos{p.density, p.sound_speed, p.tait_gamma};
      if (eos.c0 <= 0) eos.c0 = physics::reference_sound_speed<D>(s, p.gravity<D>());
      for (int i = 0; i < n; ++i)
        s.rho[i] = s.is_boundary(i) ? p.density : physics::tait_density(eos, s.p[i]);
    }
  } else {
    StressFields& st = s.stress;
    for (int i = 0; i < n; ++i) {
      // Boundary particles carry their own stress in the solid scheme (docs/physics-ep.md):
      // unstressed, except the isotropic p0 of a Cam-Clay start (the law needs p' > 0).
      if (s.is_boundary(i) && !(p.mode == Mode::CamClay && p.k0 <= 0)) {
        if (p.mode == Mode::CamClay) {
          s.stress.pc[i] = p.mcc_ocr * p.mcc_p0;
          s.stress.void_ratio[i] = p.mcc_e0;
          s.stress.sxx[i] = s.stress.syy[i] = s.stress.szz[i] = -1e-3 * p.mcc_p0;
        }
        continue;
      }
      double sv = 0.0, sh = 0.0;
      if (p.k0 > 0) {
        sv = -p.density * gmag * depth[i];
        sh = p.k0 * sv;
      }
      if (p.mode == Mode::CamClay && p.k0 <= 0) sv = sh = -p.mcc_p0;
      // Gravity along y in a 2D scene (y is the vertical of the stress, szz the out-of-plane
      // component); along z in 3D.
      if constexpr (D == 2) {
        st.syy[i] = sv;
        st.sxx[i] = sh;
        st.szz[i] = sh;
      } else {
        st.szz[i] = sv;
        st.sxx[i] = sh;
        st.syy[i] = sh;
      }
      st.sxy[i] = 0.0;
      if (p.mode == Mode::CamClay) {
        const double pm = -(st.sxx[i] + st.syy[i] + st.szz[i]) / 3.0;
        st.pc[i] = p.mcc_ocr * std::max(pm, 1e-3 * p.mcc_p0);
        st.void_ratio[i] = p.mcc_e0;
      }
      rep.max_pressure = std::max(rep.max_pressure, std::abs(sv));
      // The rate form of continuity (CONT 3, eq. 2.55) integrates from the material's own
      // density: the summation of a particle with a truncated support (a free surface) is
      // lower only because of the truncation.
      if (p.continuity == 3 && !s.is_boundary(i)) s.rho[i] = p.density;
    }
  }
  return rep;
}

template InitialReport initial_state(ParticleSetOf<2>&, const Parameters&);
template InitialReport initial_state(ParticleSetOf<3>&, const Parameters&);
template std::vector<double> depth_below_surface<2>(const ParticleSetOf<2>&, Vec2, double);
template std::vector<double> depth_below_surface<3>(const ParticleSetOf<3>&, Vec3, double);

}  // namespace sph::model
