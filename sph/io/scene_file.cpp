#include "sph/io/scene_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include <boost/filesystem.hpp>

#include "sph/geometry/polygon.h"
#include "sph/geometry/raster.h"
#include "sph/geometry/terrain.h"
#include "sph/io/raster_file.h"
#include "sph/io/acceleration_record.h"
#include "sph/io/records.h"

namespace sph::io {

namespace {

int pnbf_from_word(const std::string& w) {
  if (w == "free") return 0;
  if (w == "x") return 1;
  if (w == "y") return 2;
  if (w == "xy") return 3;
  return -1;
}

// A raster named in a scene is found beside the scene file unless its path is absolute.
std::string beside(const std::string& scene_path, const std::string& name) {
  boost::filesystem::path p(name);
  if (p.is_absolute()) return name;
  return (boost::filesystem::path(scene_path).parent_path() / p).string();
}

// The section line of a terrain read from a raster; its release rasters are sampled on it.
struct Section {
  bool given = false;
  Vec2 from, to;
  double every = 0.0;  // 0: the raster's cell size
  double station = 0.0;  // x of the section's start in the scene
};

Scene parse(const RecordFile& file) {
  Scene sc;
  sc.path = file.path();
  Parameters& p = sc.params;
  std::map<std::string, const ParameterField*> by_scene_key;
  for (const ParameterField& f : parameter_table())
    if (f.scene_key[0] != '\0') by_scene_key[f.scene_key] = &f;
  std::map<std::string, const Record*> given;  // scene key -> the record that gave it
  int shake_record_line = 0;
  bool have_mode = false, have_h = false;
  int ratio_line = 0;
  double slope_deg = 0.0;
  bool have_slope = false, have_gravity = false;
  int gravity_components = 0, gravity_line = 0;
  Section section;
  struct RasterRelease { int id; std::string name, path; int line; bool thickness; };
  // release ID NAME polygon depth D: a zone drawn in map coordinates, D metres deep.
  struct PolygonRelease { int id; std::string name; int line; std::vector<Vec2> polygon; double depth; };
  std::vector<PolygonRelease> polygon_releases;
  std::string terrain_raster;   // the ground raster (the profile is built once the dimension is known)
  bool have_crop = false;
  double crop[4] = {0, 0, 0, 0};
  std::vector<RasterRelease> raster_releases;

  const auto& recs = file.records();
  for (std::size_t k = 0; k < recs.size(); ++k) {
    const Record& r = recs[k];
    const std::string& key = r.tokens[0];
    auto read_points = [&](const std::string& block, std::vector<Vec2>& pts) {
      for (++k; k < recs.size(); ++k) {
        const Record& q = recs[k];
        if (q.tokens[0] == "end") return;
        if (q.tokens.size() != 2) file.fail(q, block, "expected a point 'x y' or 'end'");
        pts.push_back({file.number(q, 0, block + " x"), file.number(q, 1, block + " y")});
      }
      file.fail(r, block, "block is not closed by 'end'");
    };
    if (key == "title") {
      for (std::size_t t = 1; t < r.tokens.size(); ++t) sc.title += (t > 1 ? " " : "") + r.tokens[t];
    } else if (key == "mode") {
      if (have_mode) file.fail(r, "mode", "given twice");
      if (!mode_from_name(file.word(r, 1, "mode"), p.mode))
        file.fail(r, "mode", "unknown mode '" + r.tokens[1] +
                                 "' (water, bingham, elastic, drucker-prager, cam-clay, soil-water)");
      have_mode = true;
    } else if (key == "gravity") {
      file.require_fields(r, 3, "gravity gx gy (2D) or gravity gx gy gz (3D)");
      if (r.tokens.size() > 4) file.fail(r, "gravity", "expected two (2D) or three (3D) components");
      p.gx = file.number(r, 1, "gravity gx");
      p.gy = file.number(r, 2, "gravity gy");
      if (r.tokens.size() == 4) p.gz = file.number(r, 3, "gravity gz");
      gravity_components = static_cast<int>(r.tokens.size()) - 1;
      gravity_line = r.line;
      have_gravity = true;
    } else if (key == "width") {
      if (sc.width_line) file.fail(r, "width", "given twice");
      if (r.tokens.size() != 2) file.fail(r, "width", "expected one value [m]");
      sc.width = file.number(r, 1, "width");
      if (!(sc.width > 0)) file.fail(r, "width", "must be positive");
      sc.width_line = r.line;
    } else if (key == "revolve") {
      if (r.tokens.size() != 1) file.fail(r, "revolve", "takes no value (the section turns about x = 0)");
      sc.revolve = true;
      sc.revolve_line = r.line;
    } else if (key == "side_walls") {
      if (r.tokens.size() != 2 || (r.tokens[1] != "0" && r.tokens[1] != "1" && r.tokens[1] != "roller"))
        file.fail(r, "side_walls",
                  "expected 0 (open ends), 1 (walls at y = 0 and y = width) or roller (walls "
                  "fixing only the velocity across)");
      sc.side_walls = r.tokens[1] != "0";
      sc.side_wall_rollers = r.tokens[1] == "roller";
    } else if (key == "slope") {
      // A flume inclined by `slope` degrees, descending to the right: gravity is rotated
      // into the flume's frame, so walls and contours are drawn as if the flume were level.
      slope_deg = file.number(r, 1, "slope");
      if (slope_deg <= -90 || slope_deg >= 90) file.fail(r, "slope", "must lie in (-90, 90)");
      have_slope = true;
    } else if (key == "smoothing_ratio") {
      sc.smoothing_ratio = file.number(r, 1, "smoothing_ratio");
      ratio_line = r.line;
      if (sc.smoothing_ratio <= 0) file.fail(r, "smoothing_ratio", "must be positive");
    } else if (key == "boundary") {
      WallSpec w;
      w.line = r.line;
      w.name = file.word(r, 1, "boundary name");
      for (std::size_t t = 2; t < r.tokens.size(); ++t) {
        const std::string& opt = r.tokens[t];
        auto arg = [&](const char* what) -> std::size_t {
          if (t + 1 >= r.tokens.size()) file.fail(r, opt, std::string("needs ") + what);
          return ++t;
        };
        if (opt == "layers") {
          long n = file.integer(r, arg("a count"), "layers");
          if (n < 1 || n > 20) file.fail(r, "layers", "must lie in 1..20");
          w.layers = static_cast<int>(n);
        } else if (opt == "side") {
          const std::string& s = file.word(r, arg("left, right or auto"), "side");
          if (s == "left") w.side = 1;
          else if (s == "right") w.side = -1;
          else if (s == "auto") w.side = 0;
          else file.fail(r, "side", "must be left, right or auto");
        } else if (opt == "fixed") {
          w.pnbf = pnbf_from_word(file.word(r, arg("free, x, y or xy"), "fixed"));
          if (w.pnbf < 0) file.fail(r, "fixed", "must be free, x, y or xy");
        } else if (opt == "velocity") {
          w.velocity.x = file.number(r, arg("vx vy"), "velocity vx");
          w.velocity.y = file.number(r, arg("vx vy"), "velocity vy");
        } else if (opt == "velocity_gradient") {
          for (int g = 0; g < 4; ++g)
            w.gradient[g] = file.number(r, arg("four values"), "velocity_gradient");
        } else if (opt == "gauge") {
          w.gauge = file.word(r, arg("a name"), "gauge");
        } else if (opt == "closed") {
          w.closed = true;
        } else {
          file.fail(r, opt, "unknown boundary option (layers, side, fixed, velocity, "
                            "velocity_gradient, gauge, closed)");
        }
      }
      read_points("boundary " + w.name, w.points);
      if (w.points.size() < 2) file.fail(r, "boundary", "needs at least two points");
      sc.walls.push_back(w);
    } else if (key == "material") {
      MaterialSpec m;
      m.line = r.line;
      long id = file.integer(r, 1, "material id");
      if (id < 1) file.fail(r, "material id", "must be a positive integer (0 is the boundary)");
      m.id = static_cast<int>(id);
      for (std::size_t t = 2; t < r.tokens.size(); ++t) {
        if (r.tokens[t] == "velocity_profile") {
          const std::string usage =
              "expected 'velocity_profile cantilever X0 L VF C0' (clamp x [m], length [m], "
              "amplitude factor [-], bar wave speed [m/s]) or 'velocity_profile axial X0 L V0' "
              "(clamp x [m], length [m], free-end speed [m/s])";
          const std::string kind = t + 1 < r.tokens.size() ? r.tokens[t + 1] : "";
          const int args = kind == "cantilever" ? 4 : kind == "axial" ? 3 : 0;
          if (args == 0 || t + 1 + args >= r.tokens.size()) file.fail(r, "velocity_profile", usage);
          m.profile = kind;
          for (int a = 0; a < args; ++a)
            m.profile_args[a] = file.number(r, t + 2 + a, "velocity_profile");
          if (!(m.profile_args[1] > 0)) file.fail(r, "velocity_profile", "length must be positive");
          t += 1 + args;
        } else if (r.tokens[t] == "porosity" && t + 1 < r.tokens.size()) {
          m.porosity = file.number(r, t + 1, "porosity");
          if (!(m.porosity >= 0.02 && m.porosity <= 0.98))
            file.fail(r, "porosity", "must lie in [0.02, 0.98] (the two phases each need a share of the volume)");
          ++t;
        } else if (r.tokens[t] == "permeability" && t + 1 < r.tokens.size()) {
          m.permeability = file.number(r, t + 1, "permeability");
          if (!(m.permeability > 0) || !std::isfinite(m.permeability))
            file.fail(r, "permeability", "must be positive [m/s]");
          ++t;
        } else if (r.tokens[t] == "velocity" && t + 2 < r.tokens.size()) {
          m.velocity = {file.number(r, t + 1, "velocity vx"), file.number(r, t + 2, "velocity vy")};
          t += 2;
        } else {
          m.name += (m.name.empty() ? "" : " ") + r.tokens[t];
        }
      }
      read_points("material " + std::to_string(id), m.contour);
      // A contour closed by repeating its first point (as drawn in most tools) is the same
      // contour: the closing edge is implied.
      if (m.contour.size() > 3 && norm(m.contour.back() - m.contour.front()) <= 1e-12 * (1.0 + norm(m.contour.front())))
        m.contour.pop_back();
      if (m.contour.size() < 3) file.fail(r, "material", "a contour needs at least three points");
      auto cross = geometry::first_self_crossing(m.contour);
      if (cross.first >= 0)
        file.fail(r, "material", "contour crosses itself (edges " + std::to_string(cross.first + 1) +
                                     " and " + std::to_string(cross.second + 1) + ")");
      if (std::abs(geometry::signed_area(m.contour)) <= 0)
        file.fail(r, "material", "contour encloses no area");
      sc.materials.push_back(m);
    } else if (key == "terrain") {
      // terrain NAME [layers N] [gauge G] [raster FILE section X0 Y0 X1 Y1 [every DS] [station S0]]
      // followed, without a raster, by the profile's points 'x z' and 'end'.
      if (sc.has_terrain) file.fail(r, "terrain", "given twice (a scene has one terrain)");
      geometry::TerrainSpec& t = sc.terrain;
      t.line = r.line;
      t.name = file.word(r, 1, "terrain name");
      std::string raster;
      for (std::size_t q = 2; q < r.tokens.size(); ++q) {
        const std::string& opt = r.tokens[q];
        auto arg = [&](const char* what) -> std::size_t {
          if (q + 1 >= r.tokens.size()) file.fail(r, opt, std::string("needs ") + what);
          return ++q;
        };
        if (opt == "layers") {
          const long n = file.integer(r, arg("a count"), "layers");
          if (n < 1 || n > 20) file.fail(r, "layers", "must lie in 1..20");
          t.layers = static_cast<int>(n);
        } else if (opt == "gauge") {
          t.gauge = file.word(r, arg("a name"), "gauge");
        } else if (opt == "raster") {
          raster = file.word(r, arg("a file"), "raster");
        } else if (opt == "section") {
          const double x0 = file.number(r, arg("X0 Y0 X1 Y1"), "section X0");
          const double y0 = file.number(r, arg("X0 Y0 X1 Y1"), "section Y0");
          const double x1 = file.number(r, arg("X0 Y0 X1 Y1"), "section X1");
          const double y1 = file.number(r, arg("X0 Y0 X1 Y1"), "section Y1");
          section.given = true;
          section.from = {x0, y0};
          section.to = {x1, y1};
        } else if (opt == "station") {
          section.station = file.number(r, arg("the x of the section's start [m]"), "station");
        } else if (opt == "crop") {
          for (int c = 0; c < 4; ++c) crop[c] = file.number(r, arg("X0 Y0 X1 Y1"), "crop");
          if (!(crop[2] > crop[0]) || !(crop[3] > crop[1]))
            file.fail(r, "crop", "expected X0 Y0 X1 Y1 with X1 > X0 and Y1 > Y0");
          have_crop = true;
        } else if (opt == "every") {
          section.every = file.number(r, arg("a distance [m]"), "every");
          if (!(section.every > 0)) file.fail(r, "every", "must be positive");
        } else {
          file.fail(r, opt, "unknown terrain option (layers, gauge, raster, section, station, every, crop)");
        }
      }
      if (raster.empty() && section.given)
        file.fail(r, "section", "a section line needs a raster: 'raster FILE section X0 Y0 X1 Y1'");
      if (raster.empty() && have_crop) file.fail(r, "crop", "a region of interest needs a raster");
      if (raster.empty()) {
        read_points("terrain " + t.name, t.profile);
        t.source = file.path() + " line " + std::to_string(r.line);
        geometry::check_profile(t.profile, file.path(), r.line, "terrain " + t.name);
      } else {
        terrain_raster = beside(file.path(), raster);
      }
      sc.has_terrain = true;
    } else if (key == "release") {
      // release ID [NAME...] [raster FILE]: the sliding surface below the terrain, as points
      // 'x z' and 'end', or as a raster sampled along the terrain's section line.
      geometry::ReleaseSpec rel;
      rel.line = r.line;
      const long id = file.integer(r, 1, "release id");
      if (id < 1) file.fail(r, "release id", "must be a positive integer (0 is the boundary)");
      rel.id = static_cast<int>(id);
      std::string raster;
      bool thickness = false, polygon = false;
      double depth = 0.0;
      for (std::size_t q = 2; q < r.tokens.size(); ++q) {
        if (r.tokens[q] == "polygon") {
          polygon = true;
        } else if (r.tokens[q] == "depth") {
          if (q + 1 >= r.tokens.size()) file.fail(r, "depth", "needs the release depth [m]");
          depth = file.number(r, ++q, "depth");
          if (!(depth > 0)) file.fail(r, "depth", "must be positive [m]");
        } else if (r.tokens[q] == "raster" || r.tokens[q] == "thickness") {
          if (!raster.empty()) file.fail(r, r.tokens[q], "give one of 'raster FILE' and 'thickness FILE'");
          thickness = r.tokens[q] == "thickness";
          if (q + 1 >= r.tokens.size()) file.fail(r, r.tokens[q], "needs a file");
          raster = r.tokens[++q];
        } else {
          rel.name += (rel.name.empty() ? "" : " ") + r.tokens[q];
        }
      }
      if (!sc.has_terrain) file.fail(r, "release", "needs a terrain given before it");
      if (polygon) {
        if (!raster.empty()) file.fail(r, "polygon", "give one of 'polygon', 'raster FILE' and 'thickness FILE'");
        if (!(depth > 0)) file.fail(r, "polygon", "needs its depth: 'release ID NAME polygon depth D'");
        PolygonRelease pr{rel.id, rel.name, r.line, {}, depth};
        read_points("release " + std::to_string(id) + " polygon", pr.polygon);
        if (pr.polygon.size() > 3 &&
            norm(pr.polygon.back() - pr.polygon.front()) <= 1e-9 * (1.0 + norm(pr.polygon.front())))
          pr.polygon.pop_back();
        if (pr.polygon.size() < 3) file.fail(r, "polygon", "needs at least three points 'X Y'");
        const auto cross = geometry::first_self_crossing(pr.polygon);
        if (cross.first >= 0)
          file.fail(r, "polygon", "crosses itself (edges " + std::to_string(cross.first + 1) + " and " +
                                      std::to_string(cross.second + 1) + ")");
        polygon_releases.push_back(pr);
      } else if (raster.empty()) {
        read_points("release " + std::to_string(id), rel.surface);
        sc.releases.push_back(rel);
      } else {
        if (terrain_raster.empty())
          file.fail(r, raster, "a release raster needs a terrain read from a raster");
        raster_releases.push_back({rel.id, rel.name, beside(file.path(), raster), r.line, thickness});
      }
    } else if (key == "shake_record") {
      // shake_record FILE [scale S]: a recorded base acceleration along x, beside the scene.
      if (!p.shake_record_t.empty()) file.fail(r, "shake_record", "given twice");
      if (r.tokens.size() != 2 && !(r.tokens.size() == 4 && r.tokens[2] == "scale"))
        file.fail(r, "shake_record", "expected 'shake_record FILE [scale S]' (S = 9.81 for a record in g)");
      const double scale = r.tokens.size() == 4 ? file.number(r, 3, "shake_record scale") : 1.0;
      if (!(scale != 0)) file.fail(r, "shake_record scale", "must not be 0");
      const AccelerationRecord rec = read_acceleration_record(beside(file.path(), r.tokens[1]), scale);
      p.shake_record_t = rec.t;
      p.shake_record_a = rec.a;
      shake_record_line = r.line;
    } else if (key == "track") {
      // track LABEL x y [material M]  (the material particle nearest the point, of material M
      // where phases overlap)  |  track LABEL id N
      TrackSpec t;
      t.line = r.line;
      const bool with_material = r.tokens.size() == 6 && r.tokens[4] == "material";
      if (r.tokens.size() != 4 && !with_material)
        file.fail(r, "track", "expected 'track LABEL x y [material M]' or 'track LABEL id N'");
      if (with_material) {
        t.material = static_cast<int>(file.integer(r, 5, "track material"));
        if (t.material < 1) file.fail(r, "track material", "material ids start at 1");
      }
      t.label = r.tokens[1];
      if (r.tokens[2] == "id") {
        t.by_id = true;
        t.id = static_cast<int>(file.integer(r, 3, "track id"));
        if (t.id < 1) file.fail(r, "track id", "particle ids start at 1");
      } else {
        t.at = {file.number(r, 2, "track x"), file.number(r, 3, "track y")};
      }
      sc.tracks.push_back(t);
    } else {
      auto it = by_scene_key.find(key);
      if (it == by_scene_key.end()) file.fail(r, key, "unknown scene keyword");
      const ParameterField& f = *it->second;
      if (!given.emplace(key, &r).second) file.fail(r, key, "given twice");
      if (r.tokens.size() != 2) file.fail(r, key, "expected one value");
      switch (f.kind) {
        case FieldKind::Real: *f.real(p) = file.number(r, 1, key); break;
        case FieldKind::Integer: *f.integer(p) = file.integer(r, 1, key); break;
        case FieldKind::Text: *f.text(p) = r.tokens[1]; break;
      }
      if (key == "smoothing_length") have_h = true;
    }
  }
  // The 3D terrain of the scene's terrain line over the height field `ground`.
  auto start_terrain3 = [&](geometry::Raster ground) -> geometry::Terrain3Spec& {
    geometry::Terrain3Spec& t3 = sc.terrain3;
    t3.name = sc.terrain.name;
    t3.layers = sc.terrain.layers;
    t3.line = sc.terrain.line;
    t3.ground = std::move(ground);
    sc.has_terrain3 = true;
    return t3;
  };
  // The terrain from a raster: a section line through it (2D) or its area (3D).
  if (!terrain_raster.empty()) {
    geometry::TerrainSpec& t = sc.terrain;
    const geometry::Raster dem = read_raster(terrain_raster);
    if (p.dimension == 3) {
      if (section.given)
        throw InputError({file.path(), t.line, "section"},
                         "a 3D terrain takes the raster's area ('crop X0 Y0 X1 Y1' to cut it), "
                         "not a section line");
      geometry::Terrain3Spec& t3 = start_terrain3(dem);
      t3.has_crop = have_crop;
      for (int c = 0; c < 4; ++c) t3.crop[c] = crop[c];
      t3.source = terrain_raster;
    } else {
      if (!section.given)
        throw InputError({file.path(), t.line, "section"},
                         "a 2D terrain from a raster needs its section line: 'section X0 Y0 X1 Y1'");
      if (section.every <= 0) section.every = std::min(dem.cell_x, std::abs(dem.cell_y));
      t.profile = geometry::section_profile(dem, section.from, section.to, section.every);
      for (Vec2& q : t.profile) q.x += section.station;
      std::ostringstream os;
      os << terrain_raster << " section " << section.from.x << " " << section.from.y << " "
         << section.to.x << " " << section.to.y << " every " << section.every << " station "
         << section.station;
      t.source = os.str();
      geometry::check_profile(t.profile, file.path(), t.line, "terrain " + t.name);
    }
  }
  // A 3D terrain from profile points: the profile (x, z) extruded across y from 0 to the
  // scene's width, in cells of the spacing, and each release given as a sliding surface (points)
  // the bed under it extruded alike (geometry::extruded_raster, the rasters tools/terrain_raster
  // writes): a 3D test terrain that needs no data file.
  if (p.dimension == 3 && sc.has_terrain && terrain_raster.empty()) {
    const geometry::TerrainSpec& t = sc.terrain;
    if (sc.width_line == 0)
      throw InputError({file.path(), t.line, "width"},
                       "a 3D terrain given by its profile is extruded across y from 0 to the "
                       "scene's width: give 'width W'");
    geometry::Terrain3Spec& t3 = start_terrain3(geometry::extruded_raster(t.profile, p.spacing, sc.width));
    t3.ground.path = file.path() + " line " + std::to_string(t.line) + " (terrain " + t.name + ")";
    t3.extruded = true;
    std::ostringstream os;
    os << t.source << ", extruded over y 0 .. " << sc.width << " m";
    t3.source = os.str();
    const double snap = 0.5 * p.spacing;
    for (const geometry::ReleaseSpec& rel : sc.releases) {
      geometry::Release3 r3;
      r3.id = rel.id;
      r3.name = rel.name;
      r3.line = rel.line;
      r3.slip = geometry::extruded_raster(geometry::bed_profile(t, {rel}, snap, file.path()),
                                          p.spacing, sc.width);
      r3.slip.path = file.path() + " line " + std::to_string(rel.line) + " (release " +
                     std::to_string(rel.id) + ")";
      t3.releases.push_back(r3);
    }
    sc.releases.clear();
  }
  for (const PolygonRelease& pr : polygon_releases) {
    if (!sc.has_terrain3 && terrain_raster.empty())
      throw InputError({file.path(), pr.line, "polygon"},
                       "a release polygon is drawn in map coordinates: in 2D it needs a terrain "
                       "read from a raster (its section line crosses the polygon)");
    if (sc.has_terrain3) {
      geometry::Release3 r3;
      r3.id = pr.id;
      r3.name = pr.name;
      r3.line = pr.line;
      r3.polygon = pr.polygon;
      r3.depth = pr.depth;
      sc.terrain3.releases.push_back(r3);
      continue;
    }
    // 2D: the section line through the polygon; the sliding surface lies `depth` below the
    // profile where the line is inside it, with a scarp (a step within 1e-6 of the sampling
    // interval) where the line crosses the polygon's edges.
    const Vec2 dir = section.to - section.from;
    const double length = norm(dir);
    std::vector<double> along;
    for (double d = 0.0; d < length; d += section.every) along.push_back(d);
    along.push_back(length);
    const double eps = 1e-6 * section.every;
    for (std::size_t e = 0; e < pr.polygon.size(); ++e) {
      const Vec2 a = pr.polygon[e], b = pr.polygon[(e + 1) % pr.polygon.size()];
      const Vec2 ab = b - a;
      const double den = dir.x * ab.y - dir.y * ab.x;
      if (std::abs(den) < 1e-300) continue;  // an edge along the line
      const Vec2 fa = a - section.from;
      const double t = (fa.x * ab.y - fa.y * ab.x) / den, u = (fa.x * dir.y - fa.y * dir.x) / den;
      if (t <= 0.0 || t >= 1.0 || u < 0.0 || u > 1.0) continue;
      along.push_back(t * length - eps);
      along.push_back(t * length + eps);
    }
    std::sort(along.begin(), along.end());
    std::vector<Vec2> samples;
    bool any = false;
    for (double d : along) {
      const Vec2 at = section.from + dir * (length > 0 ? d / length : 0.0);
      const double station = d + section.station;
      const bool inside = geometry::contains(pr.polygon, at);
      any = any || inside;
      samples.push_back({station, geometry::profile_elevation(sc.terrain.profile, station) -
                                      (inside ? pr.depth : 0.0)});
    }
    if (!any)
      throw InputError({file.path(), pr.line, "polygon"},
                       "the release polygon does not meet the section line");
    const double tol = 1e-3 * std::max(p.spacing, 1e-6);
    for (const geometry::ReleaseSpec& rel : geometry::releases_below(
             sc.terrain.profile, samples, tol, pr.id, pr.name, pr.line, file.path()))
      sc.releases.push_back(rel);
  }
  for (const RasterRelease& rr : raster_releases) {
    const geometry::Raster rast = read_raster(rr.path);
    if (sc.has_terrain3) {
      geometry::Release3 r3;
      r3.id = rr.id;
      r3.name = rr.name;
      r3.line = rr.line;
      (rr.thickness ? r3.thickness : r3.slip) = rast;
      sc.terrain3.releases.push_back(r3);
      continue;
    }
    std::vector<Vec2> samples =
        geometry::section_samples(rast, section.from, section.to, section.every);
    for (Vec2& q : samples) {
      q.x += section.station;
      // A thickness raster: the sliding surface lies that far below the terrain.
      if (rr.thickness) q.y = geometry::profile_elevation(sc.terrain.profile, q.x) - q.y;
    }
    const double tol = 1e-3 * std::max(p.spacing, 1e-6);
    for (const geometry::ReleaseSpec& rel : geometry::releases_below(
             sc.terrain.profile, samples, tol, rr.id, rr.name, rr.line, file.path()))
      sc.releases.push_back(rel);
  }
  std::sort(sc.terrain3.releases.begin(), sc.terrain3.releases.end(),
            [](const geometry::Release3& a, const geometry::Release3& b) { return a.line < b.line; });
  if (sc.has_terrain3 && sc.terrain3.releases.empty())
    throw InputError({file.path(), sc.terrain3.line, "release"},
                     "a 3D terrain needs its release: 'release ID NAME raster FILE' (sliding "
                     "surface), 'release ID NAME thickness FILE' or 'release ID NAME polygon "
                     "depth D' with its map points");
  const Where whole{file.path(), 0, ""};
  if (!have_mode) throw InputError({file.path(), 0, "mode"}, "missing (water, bingham, elastic, "
                                                            "drucker-prager, cam-clay, soil-water)");
  for (const ParameterField& f : parameter_table())
    if (field_applies(f, p.mode) && f.required_in_scene && f.scene_key[0] && !given.count(f.scene_key))
      throw InputError({file.path(), 0, f.scene_key}, std::string("missing (") + f.description +
                                                          " [" + f.unit + "])");
  for (const auto& g : given) {
    const ParameterField& f = *by_scene_key[g.first];
    if (!field_applies(f, p.mode))
      file.fail(*g.second, g.first, std::string("does not apply to mode ") + mode_name(p.mode));
  }
  if (p.dimension != 2 && p.dimension != 3)
    throw InputError({file.path(), given.count("dimension") ? given["dimension"]->line : 0, "dimension"},
                     "must be 2 or 3, found " + std::to_string(p.dimension));
  if (p.dimension == 3) {
    if (gravity_components == 2)
      throw InputError({file.path(), gravity_line, "gravity"},
                       "a 3D scene gives three components 'gravity gx gy gz' (z is up)");
    if (!have_gravity) {
      p.gy = 0.0;
      p.gz = -9.8;
    }
    if (!given.count("kernel")) p.kernel = geometry::kDefaultKernel3;
    if (have_slope)
      throw InputError({file.path(), 0, "slope"}, "is a 2D key; in 3D give the gravity vector");
    if (sc.width_line == 0 && !sc.has_terrain3 && !sc.revolve)
      throw InputError({file.path(), 0, "width"},
                       "missing: a 3D scene extrudes its x-z section across y from 0 to 'width W' "
                       "(or turns it about x = 0 with 'revolve')");
    if (sc.revolve && sc.width_line)
      throw InputError({file.path(), sc.width_line, "width"},
                       "a revolved section has no width (give 'revolve' or 'width', not both)");
    if (sc.revolve && sc.has_terrain3)
      throw InputError({file.path(), sc.revolve_line, "revolve"}, "a 3D terrain cannot be revolved");
  } else {
    if (gravity_components == 3)
      throw InputError({file.path(), gravity_line, "gravity"},
                       "three components need 'dimension 3'; a 2D scene gives 'gravity gx gy'");
    if (sc.width_line)
      throw InputError({file.path(), sc.width_line, "width"}, "is a 3D key (needs 'dimension 3')");
    if (sc.revolve)
      throw InputError({file.path(), sc.revolve_line, "revolve"}, "is a 3D key (needs 'dimension 3')");
  }
  // 3D water takes the weakly compressible scheme unless the scene names one: it is the one
  // validated in 3D (a tank at rest within 2 %, the channel dam break), while the projection
  // scheme's tank at rest moves at up to 27 % of sqrt(g H) along the box's edges
  // (docs/validation-3d.md). Set before the free-surface default, which depends on it.
  if (p.mode == Mode::Water && p.dimension == 3 && !given.count("scheme"))
    p.scheme = "weakly-compressible";
  // 2D water in the projection scheme and 2D Bingham soil flag their free surface by the
  // position divergence as well as by density (physics/free_surface.h): with the density
  // criterion alone the surface flags flicker and the whole column's pressure jumps
  // (docs/validation.md, "Hydrostatic tank"), and a lone soil particle at a wall can take a
  // pressure that throws it out (docs/validation-bingham.md). 3D keeps the book's criterion
  // unless the scene asks. Resolved here, so that 2.dat states the value the run takes.
  p.free_surface_divr = free_surface_divr_of(p);
  // 2D water also frees a particle alone at a wall, whose density the wall makes
  // (physics/free_surface.h; docs/physics.md, step 4).
  p.free_surface_alone = free_surface_alone_of(p);
  p.free_surface_depth = free_surface_depth_of(p);
  if (have_slope) {
    const double gmag = have_gravity ? std::hypot(p.gx, p.gy) : 9.8;
    const double a = slope_deg * 3.14159265358979323846 / 180.0;
    p.gx = gmag * std::sin(a);
    p.gy = -gmag * std::cos(a);
  }
  if (!have_h) {
    if (p.spacing <= 0) throw InputError({file.path(), 0, "spacing"}, "must be positive");
    const double fallback =
        p.dimension == 3 ? geometry::kDefaultSmoothingRatio3 : geometry::kDefaultSmoothingRatio;
    p.smoothing_length = (sc.smoothing_ratio > 0 ? sc.smoothing_ratio : fallback) * p.spacing;
  }
  if (sc.has_terrain3) {
    if (!sc.walls.empty() || !sc.materials.empty() || (sc.width_line && !sc.terrain3.extruded))
      throw InputError({file.path(), sc.terrain3.line, "terrain"},
                       "a 3D terrain scene takes no boundary or material, and a width only when "
                       "its terrain is a profile to extrude");
  } else if (sc.has_terrain) {
    const double snap = 0.5 * p.spacing;
    sc.bed = geometry::bed_profile(sc.terrain, sc.releases, snap, file.path());
    WallSpec w;
    w.name = sc.terrain.name;
    w.points = sc.bed;
    w.layers = sc.terrain.layers;
    w.side = -1;  // below the profile, which runs to increasing x
    w.gauge = sc.terrain.gauge;
    w.line = sc.terrain.line;
    sc.walls.push_back(w);
    for (const geometry::ReleaseSpec& rel : sc.releases) {
      MaterialSpec m;
      m.id = rel.id;
      m.name = rel.name;
      m.line = rel.line;
      m.release = true;
      m.contour = geometry::release_contour(sc.terrain, rel, snap, file.path());
      sc.materials.push_back(m);
    }
  } else if (!sc.releases.empty()) {
    throw InputError({file.path(), sc.releases.front().line, "release"}, "needs a terrain");
  }
  if (sc.materials.empty() && sc.walls.empty() && !sc.has_terrain3)
    throw InputError(whole, "the scene has neither boundaries nor materials");
  if (given.count("spacing")) sc.spacing_line = given.find("spacing")->second->line;
  // The values are checked here, where they are first read, so that discretize never writes a
  // 2.dat that fc refuses: each problem names the scene line of its key.
  for (const std::string& problem : check_parameters(p)) {
    const std::string key = problem.substr(0, problem.find(':'));
    std::string scene_key;
    for (const ParameterField& f : parameter_table())
      if (key == f.key) scene_key = f.scene_key;
    int line = 0;
    if (key == "H" && !have_h) {
      scene_key = ratio_line ? "smoothing_ratio" : "spacing";
      line = ratio_line;
    }
    const auto it = given.find(scene_key);
    if (it != given.end()) line = it->second->line;
    if (key == "GX" || key == "GY" || key == "GZ") scene_key = "gravity";
    if (key == "NSHAKE" || key == "SHAKE") {
      scene_key = "shake_record";
      line = shake_record_line;
    }
    throw InputError({file.path(), line, scene_key.empty() ? key : scene_key},
                     problem.substr(problem.find(':') + 2));
  }
  return sc;
}

}  // namespace

Scene read_scene(const std::string& path) {
  RecordFile file(path);
  return parse(file);
}

Scene parse_scene(const std::string& name, const std::string& text) {
  RecordFile file(name, text, false);
  return parse(file);
}

}  // namespace sph::io
