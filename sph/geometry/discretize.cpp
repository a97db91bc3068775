#include "sph/geometry/discretize.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "sph/core/error.h"
#include "sph/geometry/boundary_layers.h"
#include "sph/geometry/polygon.h"
#include "sph/geometry/velocity_profile.h"
#include "sph/neighbors/cell_search.h"

namespace sph::geometry {

namespace {
// The distance from p to the nearest edge of a closed contour.
double distance_to_edge(const Polygon& poly, Vec2 p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < poly.size(); ++k)
    d = std::min(d, distance_to_segment(p, poly[k], poly[(k + 1) % poly.size()]));
  return d;
}

std::string point_text(Vec2 p) {
  std::ostringstream os;
  os << "(" << p.x << ", " << p.y << ")";
  return os.str();
}
}  // namespace

Track track_by_id(const std::string& scene_path, const TrackSpec& ts, int n) {
  if (ts.id < 1 || ts.id > n)
    throw sph::InputError({scene_path, ts.line, "track id"},
                          "particle " + std::to_string(ts.id) + " does not exist (N = " +
                              std::to_string(n) + ")");
  return {ts.id, ts.label};
}

Discretization discretize(const Scene& sc) {
  Discretization out;
  const double dx = sc.params.spacing;
  if (!(dx > 0)) throw sph::InputError({sc.path, 0, "spacing"}, "must be positive");

  struct Item { Vec2 x, v, normal; int pmat, pnbf, layer, gauge, source_line; };
  std::vector<Item> material, boundary;

  // Materials: contours must not overlap. Contours that share an edge meet without a common
  // lattice point; a lattice point inside two contours (farther than round-off from the edge
  // of the earlier one) is an overlap, refused with both lines. In the soil-water mode
  // (book 6.2.3: "water and soil particles could occupy the same positions") material 1 is
  // the water and materials 2, 3, ... the soil (layers, each with its own permeability), and
  // a water contour may overlap a soil one.
  const bool phases = sc.params.mode == Mode::SoilWater;
  for (const MaterialSpec& m : sc.materials) {
    for (const auto& [given, key] : {std::pair{m.porosity > 0, "porosity"},
                                     std::pair{m.permeability > 0, "permeability"}})
      if (given && (!phases || m.id < 2))
        throw sph::InputError({sc.path, m.line, key},
                              std::string(phases ? "a " : "a material's ") + key +
                                  (phases ? " belongs to a soil material (2, 3, ...), not to the water"
                                          : " is for the soil-water mode"));
    int count = 0;
    for (const Vec2& p : fill_lattice(m.contour, dx)) {
      for (const MaterialSpec& earlier : sc.materials) {
        if (&earlier == &m) break;
        if (phases && (earlier.id == 1) != (m.id == 1)) continue;   // water in the soil's pores
        if (contains(earlier.contour, p) && distance_to_edge(earlier.contour, p) > 1e-9 * dx)
          throw sph::InputError(
              {sc.path, m.line, "material"},
              "contour overlaps the material contour of line " + std::to_string(earlier.line) +
                  " (the lattice point " + point_text(p) +
                  " lies inside both); give each region once, or split the contours along "
                  "their common edge");
      }
      Vec2 v = m.velocity;
      if (m.profile == "cantilever")
        v.y += cantilever_mode1_velocity(p.x - m.profile_args[0], m.profile_args[1],
                                         m.profile_args[2], m.profile_args[3]);
      else if (m.profile == "axial")
        v.x += bar_mode1_velocity(p.x - m.profile_args[0], m.profile_args[1], m.profile_args[2]);
      material.push_back({p, v, {}, m.id, kFree, 0, 0, m.line});
      ++count;
    }
    if (count == 0)
      throw sph::InputError({sc.path, m.line, "material"},
                       "contour holds no lattice point at spacing " + std::to_string(dx) +
                           " m (is it smaller than one spacing?)");
    bool merged = false;
    for (auto& mc : out.material_counts)
      if (mc.first == m.id) { mc.second += count; merged = true; }
    if (!merged) out.material_counts.push_back({m.id, count});
  }

  // Boundaries, with gauges numbered in order of first appearance.
  Vec2 centre;
  {
    double area = 0.0;
    for (const MaterialSpec& m : sc.materials) {
      const double a = std::abs(signed_area(m.contour));
      centre += centroid(m.contour) * a;
      area += a;
    }
    if (area > 0) centre = centre / area;
  }
  // An open end of a wall that lies on another wall (a corner or a T-junction between two
  // polylines, e.g. a gauged wall of a tank) gets its rows continued past the end, so that the
  // corner is filled; the duplicates this makes are removed below.
  auto on_other_wall = [&](std::size_t self, Vec2 p) {
    const double tol = 0.01 * dx;
    for (std::size_t o = 0; o < sc.walls.size(); ++o) {
      if (o == self) continue;
      const std::vector<Vec2>& q = sc.walls[o].points;
      const std::size_t segs = sc.walls[o].closed ? q.size() : q.size() - 1;
      for (std::size_t s = 0; s < segs && q.size() > 1; ++s) {
        const Vec2 a = q[s], b = q[(s + 1) % q.size()];
        const double L2 = norm2(b - a);
        const double f = L2 > 0 ? std::clamp(dot(p - a, b - a) / L2, 0.0, 1.0) : 0.0;
        if (norm(p - (a + (b - a) * f)) < tol) return true;
      }
    }
    return false;
  };
  std::map<std::string, int> gauge_index;
  for (std::size_t wi = 0; wi < sc.walls.size(); ++wi) {
    const WallSpec& w = sc.walls[wi];
    int side = w.side;
    if (side == 0) {
      if (sc.materials.empty())
        throw sph::InputError({sc.path, w.line, "side"},
                         "'side auto' needs a material to face; give 'side left' or 'side right'");
      side = side_away_from(w.points, w.closed, centre);
    }
    int g = 0;
    if (!w.gauge.empty()) {
      auto it = gauge_index.find(w.gauge);
      if (it == gauge_index.end()) {
        g = static_cast<int>(gauge_index.size()) + 1;
        gauge_index[w.gauge] = g;
        out.params.gauges.push_back(w.gauge);
      } else {
        g = it->second;
      }
    }
    const bool join0 = !w.closed && !w.points.empty() && on_other_wall(wi, w.points.front());
    const bool join1 = !w.closed && !w.points.empty() && on_other_wall(wi, w.points.back());
    for (const WallParticle& wp :
         boundary_layers(w.points, w.closed, side, w.layers, dx, join0, join1)) {
      const Vec2 v{w.velocity.x + w.gradient[0] * wp.x.x + w.gradient[1] * wp.x.y,
                   w.velocity.y + w.gradient[2] * wp.x.x + w.gradient[3] * wp.x.y};
      boundary.push_back({wp.x, v, wp.normal, 0, w.pnbf, wp.layer, g, w.line});
    }
  }
  // Boundary particles of different polylines closer than half a spacing: keep the first.
  {
    std::vector<Vec2> xs;
    for (const Item& b : boundary) xs.push_back(b.x);
    neighbors::NeighborRows rows;
    neighbors::cell_search(xs, 0.5 * dx, rows);
    std::vector<char> drop(boundary.size(), 0);
    for (std::size_t i = 0; i < boundary.size(); ++i) {
      if (drop[i]) continue;
      for (int k = rows.offset[i]; k < rows.offset[i + 1]; ++k)
        if (static_cast<std::size_t>(rows.index[k]) > i) drop[rows.index[k]] = 1;
    }
    std::vector<Item> kept;
    for (std::size_t i = 0; i < boundary.size(); ++i)
      if (!drop[i]) kept.push_back(boundary[i]);
    boundary.swap(kept);
  }

  // Checks: no material particle on top of a boundary particle, none outside all boundaries.
  if (!boundary.empty() && !material.empty()) {
    std::vector<Vec2> xs;
    for (const Item& m : material) xs.push_back(m.x);
    for (const Item& b : boundary) xs.push_back(b.x);
    neighbors::NeighborRows rows;
    neighbors::cell_search(xs, 0.5 * dx * (1.0 - 1e-9), rows);
    for (std::size_t i = 0; i < material.size(); ++i)
      for (int k = rows.offset[i]; k < rows.offset[i + 1]; ++k) {
        const std::size_t j = rows.index[k];
        if (j >= material.size()) {
          const Item& b = boundary[j - material.size()];
          throw sph::InputError({sc.path, material[i].source_line, "material"},
                           "particle at " + point_text(material[i].x) +
                               " overlaps the boundary of line " + std::to_string(b.source_line) +
                               " (the contour crosses a wall?)");
        }
      }
    double bx0 = boundary[0].x.x, bx1 = bx0, by0 = boundary[0].x.y, by1 = by0;
    for (const Item& b : boundary) {
      bx0 = std::min(bx0, b.x.x); bx1 = std::max(bx1, b.x.x);
      by0 = std::min(by0, b.x.y); by1 = std::max(by1, b.x.y);
    }
    // A fluid must be held by walls; a solid holds together and may reach past them (a
    // clamped plate), so the check is for the hydrodynamic modes. A periodic x needs no walls
    // at its ends.
    const bool periodic = sc.params.periodic_x1 > sc.params.periodic_x0;
    for (const Item& m : material)
      if (mode_has_pressure(sc.params.mode) &&
          ((!periodic && (m.x.x < bx0 || m.x.x > bx1)) || m.x.y < by0))
        throw sph::InputError({sc.path, m.source_line, "material"},
                         "particle at " + point_text(m.x) + " lies outside every boundary");
  }

  // Number: material first (top to bottom, left to right as filled), then the boundary.
  ParticleSet& s = out.particles;
  const int n = static_cast<int>(material.size() + boundary.size());
  s.resize_geometry(n);
  int i = 0;
  for (const auto* list : {&material, &boundary})
    for (const Item& it : *list) {
      s.id[i] = i + 1;
      s.x[i] = it.x;
      s.v[i] = it.v;
      s.normal[i] = it.normal;
      s.pmat[i] = it.pmat;
      s.pnbf[i] = it.pnbf;
      s.layer[i] = it.layer;
      s.gauge[i] = it.gauge;
      ++i;
    }
  out.boundary_count = static_cast<int>(boundary.size());

  Parameters& p = out.params;
  const std::vector<std::string> gauges = p.gauges;
  p = sc.params;
  p.gauges = gauges;
  p.particle_count = n;
  // Soil layers with a porosity or a permeability of their own (2.dat rows 'M SOIL n k').
  p.soil_materials.clear();
  for (const MaterialSpec& m : sc.materials) {
    if (!(m.porosity > 0) && !(m.permeability > 0)) continue;
    const Parameters::SoilMaterial e{m.id, m.porosity > 0 ? m.porosity : p.porosity,
                                     m.permeability > 0 ? m.permeability : p.permeability};
    bool known = false;
    for (const Parameters::SoilMaterial& k : p.soil_materials)
      if (k.material == m.id) {
        if (k.porosity != e.porosity || k.permeability != e.permeability)
          throw sph::InputError({sc.path, m.line, m.porosity > 0 ? "porosity" : "permeability"},
                                "material " + std::to_string(m.id) +
                                    " has other soil values on an earlier line");
        known = true;
      }
    if (!known) p.soil_materials.push_back(e);
  }
  p.tracks.clear();
  for (const TrackSpec& t : sc.tracks) {
    if (t.by_id) {
      p.tracks.push_back(track_by_id(sc.path, t, n));
      continue;
    }
    if (material.empty())
      throw sph::InputError({sc.path, t.line, "track"}, "there is no material particle to track");
    int best = -1;
    double bd = 1e300;
    for (int k = 0; k < static_cast<int>(material.size()); ++k) {
      if (t.material > 0 && material[k].pmat != t.material) continue;
      const double d = norm2(material[k].x - t.at);
      if (d < bd) { bd = d; best = k; }
    }
    if (best < 0)
      throw sph::InputError({sc.path, t.line, "track material"},
                            "no particle of material " + std::to_string(t.material));
    p.tracks.push_back({best + 1, t.label});
  }
  return out;
}

}  // namespace sph::geometry
