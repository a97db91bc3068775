#pragma once
// The gnuplot script behind plotstep: quantities of tracked particles against time from
// STEP.DAT, and the impact force per gauge from FORCE.DAT, the counterpart of the book's
// "Plot" window (ch. 3.2 (4), Fig. 3.22). Each curve picks its rows by the particle id (or
// gauge) column, so STEP.DAT is plotted as written, with no intermediate files.
#include <cstddef>
#include <string>
#include <vector>

#include "sph/io/column_file.h"

namespace sph::plot {

struct Series {
  long key = 0;       // particle id or gauge number
  std::string label;  // from '# track ID LABEL' / '# gauge K NAME', else 'particle 12'
};

// Series of a table keyed by column `key`: every key value present in the data, those named
// by '# <tag>' lines first in their order, the others in order of appearance. A non-empty
// `wanted` keeps those keys in that order; a wanted key absent from the data throws
// InputError naming the file and the keys present.
std::vector<Series> pick_series(const io::ColumnData& d, std::size_t key, const std::string& tag,
                                const std::string& unnamed_prefix,
                                const std::vector<long>& wanted = {});

struct CurvePanel {
  std::size_t x = 0, y = 0;  // 0-based columns
  std::string xlabel, ylabel;
};

struct CurvePlot {
  std::string data;    // the data file as seen from the output folder
  std::string output;  // 'step-v.png'
  std::string title;
  std::size_t key = 0;           // 0-based column selecting a series' rows
  std::vector<CurvePanel> panels;  // one above the other
  std::vector<Series> series;
};

// step-<y>.png (step-<y>-<x>.png when x is not time): column y against column x for each
// chosen particle. Throws InputError naming the header line for a missing column.
CurvePlot step_plot(const io::ColumnData& step, const std::string& data_from_outdir,
                    const std::string& x, const std::string& y, const std::vector<long>& ids);
// force.png: fx and fy against time for every gauge.
CurvePlot force_plot(const io::ColumnData& force, const std::string& data_from_outdir);

std::string curve_script(const std::vector<CurvePlot>& plots, const std::string& provenance,
                         int width, int height);

}  // namespace sph::plot
