#pragma once
// The gnuplot script behind plotmove: one PNG per MOVE.MGF frame and an animated GIF, the
// counterpart of the book's "Move" window (ch. 3.2 (4), Fig. 3.23). Axes and the colour
// range are fixed over all frames, so that the pictures of one run can be compared.
#include <cstddef>
#include <string>
#include <vector>

#include "sph/io/column_file.h"

namespace sph::plot {

// The quantity particles are coloured by.
struct MoveField {
  enum class Kind { Speed, Column };
  Kind kind = Kind::Speed;
  std::string name;       // 'velocity', 'pressure' or the column name given
  std::string label;      // for the colour box: '|v| [m/s]'
  std::size_t a = 0, b = 0;  // 0-based columns: vx, vy for Speed; the column for Column
  int c = -1;                // vz for the Speed of a 3D run, -1 in 2D

  double value(const double* row) const;
  // The same value as a gnuplot expression over column(N) (1-based).
  std::string gnuplot_expression() const;
};

// 'velocity' = sqrt(vx^2 + vy^2), 'pressure' = column p, else any column by name. Throws
// InputError naming the file's header line when a needed column is missing.
MoveField resolve_field(const io::TableLayout& table, const std::string& field);

// What the script needs to know about a MOVE.MGF, from one pass over it.
struct MoveSummary {
  io::TableLayout table;
  std::size_t pmat = 0, x = 0, y = 0;  // 0-based columns of the drawn axes
  std::string vertical = "y";          // the column drawn upwards: y (2D, a 3D plan view) or z
  MoveField field;
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;  // every particle of every frame
  bool has_material = false;
  double cmin = 0, cmax = 0;  // field over material particles (pmat != 0) of every frame
  std::size_t max_particles = 0, material = 0, boundary = 0;  // largest frame; frame 0 counts
  double spacing = 0;  // median nearest-neighbour distance of material particles, frame 0
};

// `view` of a 3D MOVE.MGF (one with a z column): "section" draws x-z (every y on top of each
// other), "plan" x-y; a 2D file is drawn x-y whatever the view.
MoveSummary summarize_move(const std::string& path, const std::string& field,
                           const std::string& view = "section");
MoveSummary summarize_move_text(const std::string& name, const std::string& text,
                                const std::string& field, const std::string& view = "section");

// Median nearest-neighbour distance over (a sample of at most `sample` of) the points; 0 for
// fewer than two distinct points. Sizes the drawn particles.
double median_spacing(const std::vector<double>& x, const std::vector<double>& y,
                      std::size_t sample = 1000);

struct PlotRanges {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1, c0 = 0, c1 = 1;
};
// Bounds widened by `margin` times the larger extent; an empty colour range is widened
// (gnuplot refuses to draw with cbmin == cbmax).
PlotRanges move_ranges(const MoveSummary& s, double margin = 0.03);

struct MoveScriptOptions {
  std::string data = "MOVE.MGF";  // the data file as seen from the output folder
  std::string provenance;         // first comment line of the script
  long every = 1;
  int width = 1024, height = 768;
  bool gif = true;
  int gif_delay = 10;             // 1/100 s between GIF frames
  double margin = 0.03;
};

// Frames rendered with --every K: 0, K, 2K, ... and always the last one.
std::vector<long> selected_frames(std::size_t frames, long every);
// 'frame-0042.png': named by the frame number K of MOVE.MGF.
std::string frame_file(long k);

std::string move_script(const MoveSummary& s, const MoveScriptOptions& o);

}  // namespace sph::plot
