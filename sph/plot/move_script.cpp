#include "sph/plot/move_script.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "sph/plot/gnuplot.h"

namespace sph::plot {

double MoveField::value(const double* row) const {
  if (kind == Kind::Speed)
    return std::sqrt(row[a] * row[a] + row[b] * row[b] + (c >= 0 ? row[c] * row[c] : 0.0));
  return row[a];
}

std::string MoveField::gnuplot_expression() const {
  const std::string ca = "column(" + std::to_string(a + 1) + ")";
  if (kind == Kind::Speed) {
    const std::string cb = "column(" + std::to_string(b + 1) + ")";
    if (c >= 0) return "sqrt(" + ca + "**2 + " + cb + "**2 + column(" + std::to_string(c + 1) + ")**2)";
    return "sqrt(" + ca + "**2 + " + cb + "**2)";
  }
  return ca;
}

MoveField resolve_field(const io::TableLayout& table, const std::string& field) {
  MoveField f;
  f.name = field;
  if (field == "velocity") {
    f.kind = MoveField::Kind::Speed;
    f.a = table.require("vx");
    f.b = table.require("vy");
    f.c = table.find("vz");
    const std::string& unit = table.columns[f.a].unit;
    f.label = "|v|" + (unit.empty() ? std::string() : " [" + unit + "]");
    return f;
  }
  f.kind = MoveField::Kind::Column;
  f.a = table.require(field == "pressure" ? "p" : field);
  f.label = table.label(f.a);
  return f;
}

double median_spacing(const std::vector<double>& x, const std::vector<double>& y,
                      std::size_t sample) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2 || sample == 0) return 0.0;
  // Brute force over a strided sample: sample * n distances, cheap next to rendering.
  const std::size_t stride = std::max<std::size_t>(1, n / sample);
  std::vector<double> nearest;
  for (std::size_t i = 0; i < n; i += stride) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      const double d2 = dx * dx + dy * dy;
      if (d2 > 0 && d2 < best) best = d2;
    }
    if (std::isfinite(best)) nearest.push_back(std::sqrt(best));
  }
  if (nearest.empty()) return 0.0;
  auto mid = nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2);
  std::nth_element(nearest.begin(), mid, nearest.end());
  return *mid;
}

namespace {

MoveSummary summarize(const std::string& field, const std::string& view,
                      const std::function<io::TableLayout(const io::RowVisitor&)>& scan) {
  MoveSummary s;
  bool resolved = false;
  bool any = false;
  std::vector<double> x0, y0;
  std::size_t frame0_material = 0, frame0_boundary = 0;
  auto visit = [&](const io::TableLayout& t, const double* v, int line) {
    if (!resolved) {
      if (t.frames.empty())
        throw InputError({t.path, line, ""}, "data row before the first '# frame' marker");
      s.pmat = t.require("pmat");
      s.x = t.require("x");
      s.vertical = t.find("z") >= 0 && view != "plan" ? "z" : "y";
      s.y = t.require(s.vertical);
      s.field = resolve_field(t, field);
      resolved = true;
    }
    const double x = v[s.x], y = v[s.y];
    if (!any) {
      s.xmin = s.xmax = x;
      s.ymin = s.ymax = y;
      any = true;
    }
    s.xmin = std::min(s.xmin, x);
    s.xmax = std::max(s.xmax, x);
    s.ymin = std::min(s.ymin, y);
    s.ymax = std::max(s.ymax, y);
    const bool material = v[s.pmat] != 0.0;
    const bool first = t.frames.size() == 1;
    if (material) {
      const double c = s.field.value(v);
      if (!s.has_material) s.cmin = s.cmax = c;
      s.has_material = true;
      s.cmin = std::min(s.cmin, c);
      s.cmax = std::max(s.cmax, c);
      if (first) {
        x0.push_back(x);
        y0.push_back(y);
      }
    }
    if (first) ++(material ? frame0_material : frame0_boundary);
  };
  s.table = scan(visit);
  if (s.table.frames.empty())
    throw InputError({s.table.path, 0, ""}, "no '# frame K step N time T' marker: not a MOVE.MGF");
  for (const io::FrameInfo& f : s.table.frames) s.max_particles = std::max(s.max_particles, f.rows);
  s.material = frame0_material;
  s.boundary = frame0_boundary;
  s.spacing = median_spacing(x0, y0);
  return s;
}

}  // namespace

MoveSummary summarize_move(const std::string& path, const std::string& field,
                           const std::string& view) {
  return summarize(field, view, [&](const io::RowVisitor& v) { return io::scan_column_file(path, v); });
}

MoveSummary summarize_move_text(const std::string& name, const std::string& text,
                                const std::string& field, const std::string& view) {
  return summarize(field, view, [&](const io::RowVisitor& v) { return io::scan_column_text(name, text, v); });
}

PlotRanges move_ranges(const MoveSummary& s, double margin) {
  PlotRanges r;
  const double extent = std::max(s.xmax - s.xmin, s.ymax - s.ymin);
  // A single particle (no extent): a 1 m window around it.
  const double pad = extent > 0 ? margin * extent : 0.5;
  r.x0 = s.xmin - pad;
  r.x1 = s.xmax + pad;
  r.y0 = s.ymin - pad;
  r.y1 = s.ymax + pad;
  if (s.has_material) {
    r.c0 = s.cmin;
    r.c1 = s.cmax;
  }
  if (!(r.c1 > r.c0)) {
    const double c = r.c0;
    const double d = c == 0 ? 0.5 : 0.05 * std::fabs(c);
    r.c0 = c == 0 ? 0.0 : c - d;
    r.c1 = c == 0 ? 1.0 : c + d;
  }
  return r;
}

std::vector<long> selected_frames(std::size_t frames, long every) {
  std::vector<long> k;
  if (frames == 0) return k;
  if (every < 1) every = 1;
  const long last = static_cast<long>(frames) - 1;
  for (long i = 0; i <= last; i += every) k.push_back(i);
  if (k.back() != last) k.push_back(last);
  return k;
}

std::string frame_file(long k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame-%04ld.png", k);
  return buf;
}

std::string move_script(const MoveSummary& s, const MoveScriptOptions& o) {
  const PlotRanges r = move_ranges(s, o.margin);
  const std::size_t n = s.table.frames.size();
  // Drawn radius: touching discs for material particles; without a spacing (one particle),
  // a hundredth of the window.
  const double spacing = s.spacing > 0 ? s.spacing : 0.01 * (r.x1 - r.x0);
  std::ostringstream g;
  g << "# " << o.provenance << "\n"
    << "# Particles of " << s.table.path << " coloured by " << s.field.label
    << ": one PNG per frame (frame-KKKK.png, K = MOVE.MGF frame number) and move.gif.\n"
    << "# Standalone: edit and rerun with  gnuplot plotmove.gp  from this folder.\n"
    << "# Axes and colour range are fixed over all " << n
    << " frames (colour range over material particles, pmat != 0).\n\n";
  g << "data = " << gp_string(o.data) << "\n"
    << "nframes = " << n << "\n"
    << "every = " << std::max(1L, o.every) << "    # render frames 0, every, 2*every, ... and the last\n"
    << "width = " << o.width << "; height = " << o.height << "\n"
    << "make_gif = " << (o.gif ? 1 : 0) << "\n"
    << "gif_delay = " << o.gif_delay << "    # 1/100 s between GIF frames\n"
    << "if (!exists(\"tmp_prefix\")) tmp_prefix = \"\"    # plotmove stages outputs under a prefix\n\n";
  g << "# Columns of MOVE.MGF (1-based), from its '# columns:' line\n"
    << "c_pmat = " << s.pmat + 1 << "; c_x = " << s.x + 1 << "; c_y = " << s.y + 1 << "\n"
    << "field_label = " << gp_string(s.field.label) << "\n"
    << "fieldval(dummy) = " << s.field.gnuplot_expression() << "\n\n";
  g << "# Fixed ranges: bounds of all particles of all frames plus " << o.margin * 100
    << "% margin; field min/max\n"
    << "x0 = " << gp_number(r.x0) << "; x1 = " << gp_number(r.x1) << "\n"
    << "y0 = " << gp_number(r.y0) << "; y1 = " << gp_number(r.y1) << "\n"
    << "c0 = " << gp_number(r.c0) << "; c1 = " << gp_number(r.c1) << "\n"
    << "r_mat = " << gp_number(0.5 * spacing) << "    # drawn radius [m]: half the particle spacing\n"
    << "r_bnd = " << gp_number(0.3 * spacing) << "    # boundary particles smaller\n\n";
  g << "# Time and step of each frame (T[K+1], S[K+1] for frame K)\n"
    << "array T[" << n << "]\narray S[" << n << "]\n";
  for (std::size_t k = 0; k < n; ++k) {
    const io::FrameInfo& f = s.table.frames[k];
    g << "T[" << k + 1 << "] = " << gp_number(f.time) << "; S[" << k + 1 << "] = " << f.step
      << (k % 4 == 3 || k + 1 == n ? "\n" : "; ");
  }
  g << "\n"
    << "set datafile missing NaN\n"
    << "set xrange [x0:x1]\nset yrange [y0:y1]\nset size ratio -1    # equal aspect\n"
    << "set cbrange [c0:c1]\nset cblabel field_label\n"
    << "set xlabel \"x [m]\"\nset ylabel \"" << s.vertical << " [m]\"\n"
    << "set style fill solid noborder\n"
    << "set palette defined (0 \"#440154\", 1 \"#3b528b\", 2 \"#21918c\", 3 \"#5ec962\", 4 \"#fde725\")\n\n";
  g << "# One frame: boundary particles (pmat 0) grey and small, material coloured by the field.\n"
    << "# 'index k' selects frame k: MOVE.MGF separates frames by two blank lines.\n"
    << "draw = 'set title sprintf(\"t = %.4g s    frame %d    step %d\", T[k+1], k, S[k+1]); "
       "plot data index k using (column(c_pmat) == 0 ? column(c_x) : NaN):(column(c_y)):(r_bnd) "
       "with circles lc rgb \"gray60\" notitle, "
       "data index k using (column(c_pmat) != 0 ? column(c_x) : NaN):(column(c_y)):(r_mat):(fieldval(0)) "
       "with circles lc palette notitle'\n\n";
  g << "nsel = (nframes - 1) / every + 1 + ((nframes - 1) % every != 0)\n"
    << "frame_of(i) = (i * every < nframes) ? i * every : nframes - 1\n"
    << "report = (nsel > 20) ? nsel / 20 : 1\n\n";
  g << "set terminal pngcairo size width,height noenhanced\n"
    << "do for [i = 0:nsel-1] {\n"
    << "  k = frame_of(i)\n"
    << "  set output sprintf(\"%sframe-%04d.png\", tmp_prefix, k)\n"
    << "  eval draw\n"
    << "  if (i % report == 0 || i == nsel - 1) {\n"
    << "    print sprintf(\"plotmove.gp: png %d of %d (frame %d)\", i + 1, nsel, k)\n"
    << "  }\n"
    << "}\n"
    << "unset output\n\n";
  g << "if (make_gif) {\n"
    << "  set terminal gif animate delay gif_delay loop 0 size width,height noenhanced\n"
    << "  set output tmp_prefix . \"move.gif\"\n"
    << "  do for [i = 0:nsel-1] {\n"
    << "    k = frame_of(i)\n"
    << "    eval draw\n"
    << "  }\n"
    << "  unset output\n"
    << "  print sprintf(\"plotmove.gp: move.gif, %d frames\", nsel)\n"
    << "}\n";
  return g.str();
}

}  // namespace sph::plot
