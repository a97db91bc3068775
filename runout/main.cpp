// runout: what a hazard analyst reads off a landslide run (book ch. 5, 7) - the front and rear
// of the moving mass against time, runout, Fahrboeschung angle, peak speeds, duration, and
// along the section the largest flow depth, speed and impact pressure, the arrival time and the
// deposit against the pre-failure ground. Tables, a summary on stdout, gnuplot pictures.
#include <boost/filesystem.hpp>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "sph/analysis/runout.h"
#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/core/parse_number.h"
#include "sph/io/atomic_file.h"
#include "sph/io/column_table.h"
#include "sph/io/parameters_file.h"
#include "sph/io/profile_file.h"
#include "sph/io/provenance.h"
#include "sph/io/raster_file.h"
#include "sph/plot/gnuplot.h"

namespace fs = boost::filesystem;
using namespace sph;

namespace {

std::string script(bool section, bool post, const std::string& title) {
  std::string t = plot::gp_string(title);
  std::string s =
      "# runout pictures; rerun with: gnuplot runout.gp (in this folder)\n"
      "set terminal pngcairo size 1024,640 noenhanced\nset grid\nset key top left\n"
      "set output 'runout-travel.png'\nset title " + t + "\n"
      "set xlabel 'time [s]'\nset ylabel 'horizontal travel [m]'\n"
      "plot '../RUNOUT.DAT' using 1:4 with lines lw 2 title 'front', "
      "'' using 1:8 with lines lw 2 title 'rear'\n"
      "set output 'runout-speed.png'\nset ylabel 'speed [m/s]'\n"
      "plot '../RUNOUT.DAT' using 1:5 with lines lw 2 title 'front', "
      "'' using 1:9 with lines lw 2 title 'rear', '' using 1:10 with lines title 'mean', "
      "'' using 1:11 with lines dt 2 title 'largest'\n";
  if (section)
    s += "set output 'section.png'\nset xlabel 'x [m]'\nset ylabel 'z [m]'\nset size ratio -1\n"
         "plot '../SECTION.DAT' using 1:2 with lines lw 2 lc rgb 'black' title 'bed', "
         "'' using 1:3 with lines lw 1 lc rgb 'gray40' dt 2 title 'pre-failure surface', "
         "'' using 1:10 with lines lw 2 lc rgb 'red' title 'deposit surface'" +
         std::string(post ? ", '' using 1:11 with lines lw 2 lc rgb 'blue' dt 3 title 'post-failure (survey)'" : "") +
         "\nset size noratio\n"
         "set output 'hazard.png'\nset multiplot layout 3,1 title " + t + "\n"
         "set xlabel ''\nset ylabel 'max depth [m]'\n"
         "plot '../SECTION.DAT' using 1:5 with lines lw 2 notitle\n"
         "set ylabel 'max speed [m/s]'\nplot '../SECTION.DAT' using 1:6 with lines lw 2 notitle\n"
         "set xlabel 'x [m]'\nset ylabel 'max rho v^2 [kPa]'\n"
         "plot '../SECTION.DAT' using 1:($7/1000) with lines lw 2 notitle\nunset multiplot\n";
  return s;
}

// Plan-view hazard maps of a 3D run: each quantity over a hillshade of the bed.
std::string hazard_script(const std::string& title) {
  std::string s =
      "# hazard maps; rerun with: gnuplot hazard.gp (in this folder)\n"
      "set terminal pngcairo size 1024,900 noenhanced\nset size ratio -1\n"
      "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset palette rgb 33,13,10\n"
      "set datafile missing 'nan'\n";
  const char* maps[][4] = {{"max-depth", "5", "largest flow depth [m]", "1"},
                           {"max-speed", "6", "largest speed [m/s]", "1"},
                           {"max-pressure", "7", "largest rho v^2 [kPa]", "1000"},
                           {"arrival", "8", "arrival time [s]", "1"},
                           {"deposit", "9", "deposit thickness [m]", "1"}};
  for (const auto& m : maps) {
    s += std::string("set output 'map-") + m[0] + ".png'\nset title " +
         sph::plot::gp_string(title + ": " + m[2]) + "\nset cblabel " + sph::plot::gp_string(m[2]) + "\n";
    // Hillshade in grey, then the quantity where it is above zero.
    s += std::string("plot '../HAZARD.DAT' using 1:2:(255*$4):(255*$4):(255*$4) with rgbimage notitle, ") +
         "'' using 1:2:(($" + m[1] + " > 0 && $" + m[1] + " == $" + m[1] + ") ? $" + m[1] + "/" + m[3] +
         " : NaN) with image notitle\n";
  }
  return s;
}

int body(int argc, char** argv) {
  cli::Parser cli(
      "runout", "[-C DIR] [--move FILE] [--terrain FILE] [--bin DX] [--depth volume|surface] [--no-plots]",
      "Reads MOVE.MGF (and TERRAIN.DAT, written by discretize for a terrain scene, and 2.dat\n"
      "for the spacing and density) and writes RUNOUT.DAT (front and rear against time),\n"
      "SECTION.DAT (flow depth, speed, impact pressure, arrival, deposit along the section),\n"
      "RUNOUT.TXT (the summary, also on stdout) and plots/runout-*.png, section.png, hazard.png.\n"
      "A 3D run over a terrain (BED.tif from discretize) also gets the hazard maps MAX_DEPTH.tif,\n"
      "MAX_SPEED.tif, MAX_PRESSURE.tif, ARRIVAL.tif, DEPOSIT.tif (GeoTIFF), HAZARD.DAT and\n"
      "plots/map-*.png over a hillshade.\n"
      "With --post, the deposit is compared with a surveyed post-failure ground: a profile\n"
      "'x z' along the section (2D) or an elevation raster (3D), its thickness above the bed\n"
      "against the final flow depth (RUNOUT.TXT post_*, SECTION.DAT post_surface, POST_DIFF.tif).\n"
      "Maxima are over the frames of MOVE.MGF: set output_every for frames close enough.",
      {{"-C", "", "DIR", "work in DIR (default: the current directory)"},
       {"--move", "", "FILE", "the snapshots (default MOVE.MGF)"},
       {"--terrain", "", "FILE", "the terrain profile (default TERRAIN.DAT when present)"},
       {"--bin", "", "DX", "bin width along the section [m] (default: the spacing of 2.dat)"},
       {"--post", "", "FILE", "a surveyed post-failure ground: profile 'x z' (2D) or raster (3D)"},
       {"--section", "", "X0,Y0,X1,Y1", "3D: SECTION.DAT along this line through the maps (map coordinates)"},
       {"--depth", "", "MEASURE", "flow depth of a cell: volume (the particles' volume over its area, the default) or surface (bed to the top particle)"},
       {"--toe-depth", "", "DEPTH", "the deposit's toe: the farthest deposit thicker than DEPTH [m] (default 1.5 spacings)"},
       {"--post-min", "", "DEPTH", "thinner counts as no deposit in the comparison [m] (default: half the bin)"},
       {"--no-plots", "", "", "tables and summary only"}},
      0);
  if (!cli.parse(argc, argv)) return 0;
  // Numbers of the options, checked before the run's files are read (NaN: the default, which
  // follows the spacing of 2.dat).
  const double post_min_arg = cli.get_double("--post-min", std::numeric_limits<double>::quiet_NaN());
  const double toe_depth_arg = cli.get_double("--toe-depth", std::numeric_limits<double>::quiet_NaN());
  std::vector<double> section_line;
  if (cli.has("--section")) {
    std::stringstream ss(cli.get("--section"));
    for (std::string t; std::getline(ss, t, ',');) {
      double v = 0.0;
      if (!parse_double(t, v)) cli.problem("--section: '" + t + "' is not a number");
      section_line.push_back(v);
    }
    if (section_line.size() != 4) cli.problem("--section takes X0,Y0,X1,Y1");
  }
  const std::string depth_arg = cli.get("--depth", "volume");
  if (depth_arg != "volume" && depth_arg != "surface")
    cli.problem("--depth takes volume or surface, not '" + depth_arg + "'");
  cli.finish();
  const std::string work = cli.get("-C", ".");
  if (work != ".") fs::current_path(work);
  double bin = 0.0, density = 1000.0, spacing = 0.0;
  std::string title = "runout";
  if (fs::exists("2.dat")) {
    const Parameters p = io::read_parameters("2.dat");
    bin = spacing = p.spacing;
    density = p.density;
  }
  if (cli.has("--bin")) bin = std::stod(cli.get("--bin"));
  if (!(bin > 0)) throw UsageError("runout: no 2.dat here; give the bin width with --bin DX");
  if (!(spacing > 0)) spacing = bin;   // without 2.dat, particles one bin apart
  const io::ColumnTable move(cli.get("--move", "MOVE.MGF"));
  const std::string tpath = cli.get("--terrain", "TERRAIN.DAT");
  std::unique_ptr<io::ColumnTable> terrain;
  if (cli.has("--terrain") || fs::exists(tpath)) terrain = std::make_unique<io::ColumnTable>(tpath);
  // Each particle holds its lattice cell, spacing^D.
  analysis::DepthMeasure measure;
  measure.kind = depth_arg == "surface" ? analysis::DepthMeasure::Kind::Surface
                                        : analysis::DepthMeasure::Kind::Volume;
  measure.particle_volume = std::pow(spacing, move.column("z") >= 0 ? 3 : 2);
  analysis::Runout r = analysis::analyse_runout(move, terrain.get(), bin, density, measure);
  const std::string post = cli.get("--post", "");
  const double post_min = std::isnan(post_min_arg) ? 0.5 * bin : post_min_arg;
  if (!post.empty() && !(post_min >= 0)) throw UsageError("runout: --post-min must be a depth >= 0");
  if (!post.empty() && !r.three) {
    if (!terrain) throw UsageError("runout: --post needs the section of a terrain run (TERRAIN.DAT)");
    analysis::fit_section_to_profile(r, io::read_profile(post), post_min);
  }
  const std::string prov = io::provenance("runout", argc, argv);
  // 3D over a terrain: hazard maps on the grid of BED.tif, as GeoTIFF (its CRS and georeference).
  const bool maps = r.three && fs::exists("BED.tif");
  bool section3d = false;
  std::unique_ptr<analysis::HazardMaps> hazard;
  if (cli.has("--section") && !maps) throw UsageError("runout: --section is for a 3D terrain run (BED.tif)");
  if (!post.empty() && r.three && !maps)
    throw UsageError("runout: --post in 3D needs the maps of a terrain run (BED.tif)");
  if (maps) {
    const geometry::Raster bed = io::read_raster("BED.tif");
    hazard = std::make_unique<analysis::HazardMaps>(analysis::hazard_maps(move, bed, density, measure));
    const analysis::HazardMaps& h = *hazard;
    io::write_raster("MAX_DEPTH.tif", h.max_depth);
    io::write_raster("MAX_SPEED.tif", h.max_speed);
    io::write_raster("MAX_PRESSURE.tif", h.max_pressure);
    io::write_raster("ARRIVAL.tif", h.arrival);
    io::write_raster("DEPOSIT.tif", h.deposit);
    analysis::write_hazard_table("HAZARD.DAT", h, prov);
    std::unique_ptr<geometry::Raster> post_map;
    if (!post.empty()) {
      post_map = std::make_unique<geometry::Raster>(io::read_raster(post));
      io::write_raster("POST_DIFF.tif", analysis::fit_maps_to_raster(r, h, *post_map, post_min));
      std::cerr << "runout: POST_DIFF.tif (deposit minus the surveyed thickness)\n";
    }
    if (cli.has("--section")) {
      const std::vector<double>& v = section_line;
      std::unique_ptr<geometry::Raster> surface0;
      if (fs::exists("SURFACE.tif")) surface0 = std::make_unique<geometry::Raster>(io::read_raster("SURFACE.tif"));
      analysis::section_from_maps(r, h, surface0.get(), post_map.get(), {v[0], v[1]}, {v[2], v[3]},
                                  std::abs(bed.cell_x));
      section3d = true;
      std::cerr << "runout: SECTION.DAT along the line (" << v[0] << ", " << v[1] << ") - (" << v[2] << ", " << v[3] << ")\n";
    }
    // The deposit of the summary, from the map: its volume over every cell, its area over the
    // cells holding a particle, its mean depth the one over the other.
    double sum = 0.0, top = 0.0;
    long cells = 0;
    for (std::size_t c = 0; c < h.deposit.z.size(); ++c) {
      const double d = h.deposit.z[c];
      if (!(d > 0)) continue;
      sum += d;
      top = std::max(top, d);
      if (h.deposit_cells.z[c] > 0) ++cells;
    }
    const double cell_area = std::abs(bed.cell_x * bed.cell_y);
    r.deposit_max_depth = top;
    r.deposit_area = cells * cell_area;
    r.deposit_volume = sum * cell_area;
    r.deposit_mean_depth = cells ? r.deposit_volume / r.deposit_area : 0.0;
    std::cerr << "runout: MAX_DEPTH.tif, MAX_SPEED.tif, MAX_PRESSURE.tif, ARRIVAL.tif, DEPOSIT.tif, "
                 "HAZARD.DAT\n";
  }
  const double toe_depth = std::isnan(toe_depth_arg) ? 1.5 * bin : toe_depth_arg;
  if (maps) analysis::deposit_toe(r, hazard.get(), toe_depth);
  else if (terrain) analysis::deposit_toe(r, nullptr, toe_depth);
  analysis::write_runout_table("RUNOUT.DAT", r, prov);
  if (terrain || section3d) analysis::write_section_table("SECTION.DAT", r, prov);
  const std::string summary = analysis::runout_summary(r);
  {
    io::AtomicFile f("RUNOUT.TXT");
    f.stream() << "# " << prov << "\n" << summary;
    f.commit();
  }
  std::cout << summary;
  if (!cli.has("--no-plots")) {
    fs::create_directories("plots");
    {
      io::AtomicFile f("plots/runout.gp");
      f.stream() << script(terrain != nullptr || section3d, r.has_post && (!r.three || section3d), title);
      f.commit();
    }
    plot::run_gnuplot("runout.gp", "plots");
    if (maps) {
      io::AtomicFile f("plots/hazard.gp");
      f.stream() << hazard_script(title);
      f.commit();
      plot::run_gnuplot("hazard.gp", "plots");
      std::cerr << "runout: plots/map-max-depth.png, map-max-speed.png, map-max-pressure.png, "
                   "map-arrival.png, map-deposit.png\n";
    }
    std::cerr << "runout: plots/runout-travel.png, runout-speed.png"
              << (terrain || section3d ? ", section.png, hazard.png" : "") << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cli::guarded_main("runout", body, argc, argv); }
