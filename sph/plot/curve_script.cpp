#include "sph/plot/curve_script.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sph/plot/gnuplot.h"

namespace sph::plot {

namespace {

// Key values are written as integers; a non-integral one is a malformed file.
long key_of(const io::ColumnData& d, std::size_t row, std::size_t key) {
  const double v = d.at(row, key);
  if (std::floor(v) != v)
    throw InputError({d.table.path, 0, d.table.columns[key].name},
                     "value " + gp_number(v) + " in row " + std::to_string(row + 1) +
                         " of the data is not an integer");
  return static_cast<long>(v);
}

}  // namespace

std::vector<Series> pick_series(const io::ColumnData& d, std::size_t key, const std::string& tag,
                                const std::string& unnamed_prefix,
                                const std::vector<long>& wanted) {
  std::vector<long> present;
  for (std::size_t r = 0; r < d.table.rows; ++r) {
    long k = key_of(d, r, key);
    if (std::find(present.begin(), present.end(), k) == present.end()) present.push_back(k);
  }
  auto label_of = [&](long k) {
    for (const io::Tag& t : d.table.tags)
      if (t.keyword == tag && t.id == k && !t.label.empty()) return t.label;
    return unnamed_prefix + " " + std::to_string(k);
  };
  std::vector<Series> out;
  if (!wanted.empty()) {
    std::string missing;
    for (long k : wanted) {
      if (std::find(present.begin(), present.end(), k) == present.end())
        missing += (missing.empty() ? "" : ", ") + std::to_string(k);
      else
        out.push_back({k, label_of(k)});
    }
    if (!missing.empty()) {
      std::string have;
      for (long k : present) have += (have.empty() ? "" : ",") + std::to_string(k);
      throw InputError({d.table.path, 0, ""}, "no rows for " + unnamed_prefix + " " + missing +
                                                  " (present: " + have + ")");
    }
    return out;
  }
  for (const io::Tag& t : d.table.tags)
    if (t.keyword == tag && std::find(present.begin(), present.end(), t.id) != present.end())
      out.push_back({t.id, label_of(t.id)});
  for (long k : present)
    if (std::none_of(out.begin(), out.end(), [k](const Series& s) { return s.key == k; }))
      out.push_back({k, label_of(k)});
  return out;
}

CurvePlot step_plot(const io::ColumnData& step, const std::string& data_from_outdir,
                    const std::string& x, const std::string& y, const std::vector<long>& ids) {
  const io::TableLayout& t = step.table;
  CurvePlot p;
  p.data = data_from_outdir;
  p.key = t.require("id");
  CurvePanel panel;
  panel.x = t.require(x);
  panel.y = t.require(y);
  panel.xlabel = t.label(panel.x);
  panel.ylabel = t.label(panel.y);
  p.panels.push_back(panel);
  p.output = "step-" + y + (x == "time" ? "" : "-" + x) + ".png";
  p.title = y + " of tracked particles (" + t.path + ")";
  p.series = pick_series(step, p.key, "track", "particle", ids);
  return p;
}

CurvePlot force_plot(const io::ColumnData& force, const std::string& data_from_outdir) {
  const io::TableLayout& t = force.table;
  CurvePlot p;
  p.data = data_from_outdir;
  p.key = t.require("gauge");
  const std::size_t time = t.require("time");
  for (const char* name : {"fx", "fy"}) {
    CurvePanel panel;
    panel.x = time;
    panel.y = t.require(name);
    panel.xlabel = t.label(panel.x);
    panel.ylabel = t.label(panel.y);
    p.panels.push_back(panel);
  }
  p.output = "force.png";
  p.title = "impact force per gauge (" + t.path + ")";
  p.series = pick_series(force, p.key, "gauge", "gauge");
  return p;
}

std::string curve_script(const std::vector<CurvePlot>& plots, const std::string& provenance,
                         int width, int height) {
  std::ostringstream g;
  g << "# " << provenance << "\n"
    << "# Curves against time. Standalone: edit and rerun with  gnuplot plotstep.gp  from this"
       " folder.\n"
    << "# Each curve selects its rows by the id (gauge) column; NaN rows are skipped, so lines\n"
    << "# join the rows of one particle across those of the others.\n\n"
    << "if (!exists(\"tmp_prefix\")) tmp_prefix = \"\"    # plotstep stages outputs under a prefix\n"
    << "width = " << width << "; height = " << height << "\n"
    << "set datafile missing NaN\n"
    << "set terminal pngcairo size width,height noenhanced\n"
    << "set grid\nset key outside right top\n";
  int n = 0;
  for (const CurvePlot& p : plots) {
    const std::string var = "data" + std::to_string(++n);
    g << "\n# " << p.output << "\n"
      << var << " = " << gp_string(p.data) << "\n"
      << "set output tmp_prefix . " << gp_string(p.output) << "\n";
    const bool multi = p.panels.size() > 1;
    if (multi)
      g << "set multiplot layout " << p.panels.size() << ",1 title " << gp_string(p.title) << "\n"
        << "unset title\n";
    else
      g << "set title " << gp_string(p.title) << "\n";
    for (const CurvePanel& panel : p.panels) {
      g << "set xlabel " << gp_string(panel.xlabel) << "\n"
        << "set ylabel " << gp_string(panel.ylabel) << "\n"
        << "plot ";
      for (std::size_t i = 0; i < p.series.size(); ++i) {
        const Series& s = p.series[i];
        if (i) g << ", \\\n     ";
        g << var << " using (column(" << panel.x + 1 << ")):(column(" << p.key + 1
          << ") == " << s.key << " ? column(" << panel.y + 1 << ") : NaN) with lines lw 1.5 title "
          << gp_string(s.label);
      }
      g << "\n";
    }
    if (multi) g << "unset multiplot\n";
    g << "unset output\n"
      << "print " << gp_string("plotstep.gp: " + p.output) << "\n";
  }
  return g.str();
}

}  // namespace sph::plot
