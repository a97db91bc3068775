// plotmove: pictures and an animation of MOVE.MGF, the counterpart of the "Move" window of
// the book (ch. 3.2 (4), Fig. 3.23). Writes a standalone gnuplot script, then runs it.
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
#include "sph/io/records.h"
#include "sph/plot/gnuplot.h"
#include "sph/plot/move_script.h"
#include "sph/plot/options.h"
#include "sph/plot/paths.h"
#include "sph/plot/staged_outputs.h"

namespace fs = boost::filesystem;
using namespace sph;

namespace {

struct Options {
  std::string file = "MOVE.MGF";
  std::string dir;
  std::string outdir;
  std::string field = "velocity";
  std::string view = "section";  // 3D: x-z section or x-y plan
  long every = 1;
  int width = 1024, height = 768;
  bool gif = true;
  bool script_only = false;
  bool help = false;
};

Options parse(int argc, char** argv) {
  cli::Parser cli(
      "plotmove",
      "[MOVE.MGF] [-C DIR] [-o OUTDIR] [--field velocity|pressure|COLUMN] [--every K]\n"
      "                [--size WxH] [--no-gif] [--script-only]",
      "Draws every frame of MOVE.MGF (default ./MOVE.MGF) as OUTDIR/frame-KKKK.png and the\n"
      "animation OUTDIR/move.gif, with the standalone gnuplot script OUTDIR/plotmove.gp.\n"
      "Axes (equal aspect) and the colour range are fixed over all frames. Boundary particles\n"
      "(pmat 0) are drawn small and grey. Progress goes to stderr.",
      {{"-C", "", "DIR", "work in DIR (file names are taken relative to it)"},
       {"-o", "", "OUTDIR", "output folder (default: 'frames' next to MOVE.MGF)"},
       {"--field", "", "F",
        "colour by 'velocity' (|v|, default), 'pressure' (column p) or any column (rho, epsp, sxx)"},
       {"--every", "", "K", "render frames 0, K, 2K, ... and the last (default 1)"},
       {"--view", "", "V", "3D runs: section (x-z, the default) or plan (x-y)"},
       {"--size", "", "WxH", "picture size in pixels (default 1024x768)"},
       {"--no-gif", "", "", "PNG frames only"},
       {"--script-only", "", "", "write plotmove.gp but do not run gnuplot"}},
      1);
  Options o;
  if (!cli.parse(argc, argv)) {
    o.help = true;
    return o;
  }
  o.dir = cli.get("-C");
  o.outdir = cli.get("-o");
  o.field = cli.get("--field", "velocity");
  if (o.field.empty()) cli.problem("--field needs a column name");
  o.view = cli.get("--view", "section");
  if (o.view != "section" && o.view != "plan") cli.problem("--view: section or plan");
  o.every = cli.get_long("--every", 1);
  if (o.every < 1) cli.problem("--every: expected a whole number >= 1");
  if (cli.has("--size") && !plot::parse_size(cli.get("--size"), o.width, o.height))
    cli.problem("--size '" + cli.get("--size") + "': expected WxH in pixels, e.g. 1024x768");
  o.gif = !cli.has("--no-gif");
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
  // Fail before the long pass over the file when the pictures cannot be made anyway.
  if (!o.script_only) plot::require_gnuplot();
  plot::require_regular_file(o.file);

  const std::string outdir = o.outdir.empty() ? plot::sibling_folder(o.file, "frames") : o.outdir;
  std::cerr << "plotmove: reading " << o.file << "\n";
  const plot::MoveSummary s = plot::summarize_move(o.file, o.field, o.view);
  const plot::PlotRanges r = plot::move_ranges(s);
  std::cerr << "plotmove: " << s.table.frames.size() << " frames, " << s.material
            << " material and " << s.boundary << " boundary particles in frame 0; "
            << s.field.label << " in [" << r.c0 << ", " << r.c1 << "]\n";

  fs::create_directories(outdir);
  plot::MoveScriptOptions mo;
  mo.data = plot::path_from(outdir, o.file);
  mo.provenance = io::provenance("plotmove", argc, argv);
  mo.every = o.every;
  mo.width = o.width;
  mo.height = o.height;
  mo.gif = o.gif;
  const std::string script = (fs::path(outdir) / "plotmove.gp").string();
  {
    io::AtomicFile f(script);
    f.stream() << plot::move_script(s, mo);
    f.commit();
  }
  std::cerr << "plotmove: wrote " << script << "\n";
  if (o.script_only) return 0;

  const std::vector<long> frames = plot::selected_frames(s.table.frames.size(), o.every);
  plot::StagedOutputs staged(outdir, ".plotmove-" + std::to_string(static_cast<long>(::getpid())) + "-");
  std::vector<std::string> keep;
  for (long k : frames) {
    staged.add(plot::frame_file(k));
    keep.push_back(plot::frame_file(k));
  }
  if (o.gif) staged.add("move.gif");
  std::cerr << "plotmove: rendering " << frames.size() << " frames with gnuplot\n";
  plot::run_gnuplot("plotmove.gp", outdir, {"tmp_prefix = " + plot::gp_string(staged.prefix())});
  staged.publish();
  const int stale = plot::remove_stale_numbered(outdir, "frame", ".png", keep);
  if (stale > 0) std::cerr << "plotmove: removed " << stale << " frames of an earlier run\n";
  std::cerr << "plotmove: wrote " << frames.size() << " PNG frames" << (o.gif ? " and move.gif" : "")
            << " in " << outdir << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("plotmove", run, argc, argv); }
