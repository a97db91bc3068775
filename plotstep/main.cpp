// plotstep: time curves of tracked particles from STEP.DAT, and impact forces from FORCE.DAT,
// the counterpart of the "Plot" window of the book (ch. 3.2 (4), Fig. 3.22). Writes a
// standalone gnuplot script, then runs it.
#include <unistd.h>

#include <boost/filesystem.hpp>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/io/atomic_file.h"
#include "sph/io/provenance.h"
#include "sph/io/column_file.h"
#include "sph/plot/curve_script.h"
#include "sph/plot/gnuplot.h"
#include "sph/plot/options.h"
#include "sph/plot/paths.h"
#include "sph/plot/staged_outputs.h"

namespace fs = boost::filesystem;
using namespace sph;

namespace {

struct Options {
  std::string file = "STEP.DAT";
  std::string dir;
  std::string outdir;
  std::string y = "v";
  std::string x = "time";
  std::vector<long> ids;
  std::string force;
  int width = 1024, height = 640;
  bool script_only = false;
  bool help = false;
};

Options parse(int argc, char** argv) {
  cli::Parser cli(
      "plotstep",
      "[STEP.DAT] [-C DIR] [-o OUTDIR] [--y v|vx|vy|ux|uy|p|COLUMN] [--x time|COLUMN]\n"
      "                [--ids 12,40] [--force FORCE.DAT] [--size WxH] [--script-only]",
      "Plots a quantity of tracked particles against time from STEP.DAT (default ./STEP.DAT)\n"
      "as OUTDIR/step-<y>.png, and with --force the forces fx, fy of every gauge against time\n"
      "as OUTDIR/force.png, with the standalone gnuplot script OUTDIR/plotstep.gp. Curves are\n"
      "labelled by the '# track ID LABEL' (and '# gauge K NAME') lines of the files.",
      {{"-C", "", "DIR", "work in DIR (file names are taken relative to it)"},
       {"-o", "", "OUTDIR", "output folder (default: 'plots' next to STEP.DAT)"},
       {"--y", "", "COLUMN", "quantity on the y axis (default v, the speed); any column name"},
       {"--x", "", "COLUMN", "quantity on the x axis (default time; the picture is step-<y>-<x>.png)"},
       {"--ids", "", "LIST", "particle ids to plot, comma-separated (default: all tracked)"},
       {"--force", "", "FILE", "also plot FORCE.DAT"},
       {"--size", "", "WxH", "picture size in pixels (default 1024x640)"},
       {"--script-only", "", "", "write plotstep.gp but do not run gnuplot"}},
      1);
  Options o;
  if (!cli.parse(argc, argv)) {
    o.help = true;
    return o;
  }
  o.dir = cli.get("-C");
  o.outdir = cli.get("-o");
  o.y = cli.get("--y", "v");
  o.x = cli.get("--x", "time");
  if (o.y.empty() || o.x.empty()) cli.problem("--x and --y need a column name");
  if (cli.has("--ids") && !plot::parse_id_list(cli.get("--ids"), o.ids))
    cli.problem("--ids '" + cli.get("--ids") + "': expected comma-separated particle ids, e.g. 12,40");
  o.force = cli.get("--force");
  if (cli.has("--size") && !plot::parse_size(cli.get("--size"), o.width, o.height))
    cli.problem("--size '" + cli.get("--size") + "': expected WxH in pixels, e.g. 1024x640");
  o.script_only = cli.has("--script-only");
  if (!cli.positional().empty()) o.file = cli.positional()[0];
  cli.finish();
  return o;
}

int run(int argc, char** argv) {
  const Options o = parse(argc, argv);
  if (o.help) return 0;
  if (!o.dir.empty() && ::chdir(o.dir.c_str()) != 0)
    throw UsageError("-C " + o.dir + ": " + std::strerror(errno));
  if (!o.script_only) plot::require_gnuplot();
  plot::require_regular_file(o.file);
  if (!o.force.empty()) plot::require_regular_file(o.force);

  const std::string outdir = o.outdir.empty() ? plot::sibling_folder(o.file, "plots") : o.outdir;
  std::vector<plot::CurvePlot> plots;
  const io::ColumnData step = io::read_column_file(o.file);
  plots.push_back(plot::step_plot(step, plot::path_from(outdir, o.file), o.x, o.y, o.ids));
  std::cerr << "plotstep: " << o.file << ": " << step.table.rows << " rows, "
            << plots.back().series.size() << " particles\n";
  if (!o.force.empty()) {
    const io::ColumnData force = io::read_column_file(o.force);
    plots.push_back(plot::force_plot(force, plot::path_from(outdir, o.force)));
    std::cerr << "plotstep: " << o.force << ": " << force.table.rows << " rows, "
              << plots.back().series.size() << " gauges\n";
  }

  fs::create_directories(outdir);
  const std::string script = (fs::path(outdir) / "plotstep.gp").string();
  {
    io::AtomicFile f(script);
    f.stream() << plot::curve_script(plots, io::provenance("plotstep", argc, argv), o.width,
                                     o.height);
    f.commit();
  }
  std::cerr << "plotstep: wrote " << script << "\n";
  if (o.script_only) return 0;

  plot::StagedOutputs staged(outdir, ".plotstep-" + std::to_string(static_cast<long>(::getpid())) + "-");
  for (const plot::CurvePlot& p : plots) staged.add(p.output);
  plot::run_gnuplot("plotstep.gp", outdir, {"tmp_prefix = " + plot::gp_string(staged.prefix())});
  staged.publish();
  for (const plot::CurvePlot& p : plots)
    std::cerr << "plotstep: wrote " << (fs::path(outdir) / p.output).string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("plotstep", run, argc, argv); }
