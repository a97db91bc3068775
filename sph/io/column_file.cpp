#include "sph/io/column_file.h"

#include <fstream>
#include <sstream>

#include "sph/io/records.h"

namespace sph::io {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    std::size_t j = i;
    while (j < s.size() && !is_space(s[j])) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

class Parser {
 public:
  Parser(const std::string& name, const RowVisitor& visit) : visit_(visit) { t_.path = name; }

  void line(std::string text, int number) {
    line_ = number;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (trim(text).empty()) {
      // gnuplot starts a new data set after two blank lines; only counts once data was seen.
      if (++blank_run_ >= 2 && t_.rows > 0) separator_ = true;
      return;
    }
    blank_run_ = 0;
    auto hash = text.find('#');
    std::string body = text.substr(0, hash);
    if (trim(body).empty()) {
      comment(text.substr(hash + 1));
      return;
    }
    data(split(body));
  }

  TableLayout finish() {
    if (t_.header_line == 0) fail(0, "", "no '# columns:' header line");
    if (!t_.frames.empty()) check_frame_not_empty();
    if (t_.rows == 0) fail(0, "", "no data rows");
    return std::move(t_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& field, const std::string& msg) const {
    throw InputError({t_.path, line, field}, msg);
  }

  void comment(const std::string& text) {
    auto tok = split(text);
    if (line_ == 1 && (tok.empty() || tok[0] != "columns:")) t_.provenance = trim(text);
    if (tok.empty()) return;
    if (tok[0] == "columns:") {
      header(tok);
    } else if (tok[0] == "frame") {
      frame(tok);
    } else if (tok[0] == "track" || tok[0] == "gauge") {
      tag(tok);
    }
  }

  void header(const std::vector<std::string>& tok) {
    if (t_.header_line != 0)
      fail(line_, "", "second '# columns:' line (the first is line " +
                          std::to_string(t_.header_line) + ")");
    if (tok.size() < 2) fail(line_, "", "'# columns:' names no column");
    t_.header_line = line_;
    for (std::size_t i = 1; i < tok.size(); ++i) {
      const std::string& s = tok[i];
      Column c;
      auto open = s.find('[');
      if (open == std::string::npos) {
        if (s.find(']') != std::string::npos) fail(line_, s, "']' without '['");
        c.name = s;
      } else {
        if (s.back() != ']' || s.find(']') != s.size() - 1)
          fail(line_, s, "expected name[unit], e.g. x[m]");
        c.name = s.substr(0, open);
        c.unit = s.substr(open + 1, s.size() - open - 2);
        if (c.unit.find('[') != std::string::npos) fail(line_, s, "expected name[unit], e.g. x[m]");
      }
      if (c.name.empty()) fail(line_, s, "column without a name");
      if (t_.find(c.name) >= 0) fail(line_, s, "column '" + c.name + "' named twice");
      t_.columns.push_back(c);
    }
  }

  long integer(const std::string& s, const std::string& field) const {
    long v;
    if (!parse_long(s, v)) fail(line_, field, "'" + s + "' is not an integer");
    return v;
  }

  void frame(const std::vector<std::string>& tok) {
    if (tok.size() != 6 || tok[2] != "step" || tok[4] != "time")
      fail(line_, "", "expected '# frame K step N time T'");
    FrameInfo f;
    f.line = line_;
    f.number = integer(tok[1], "frame");
    f.step = integer(tok[3], "step");
    if (!parse_double(tok[5], f.time))
      fail(line_, "time", "'" + tok[5] + "' is not a finite number");
    const long expected = static_cast<long>(t_.frames.size());
    if (f.number != expected)
      fail(line_, "frame",
           "frames must be numbered 0, 1, 2, ... in order: expected " + std::to_string(expected) +
               ", found " + tok[1]);
    if (t_.frames.empty()) {
      if (t_.rows > 0)
        fail(line_, "frame", std::to_string(t_.rows) + " data rows precede the first frame");
    } else {
      check_frame_not_empty();
      if (!separator_)
        fail(line_, "frame",
             "frame " + tok[1] +
                 " does not follow two blank lines, so gnuplot's 'index' would not find it");
    }
    separator_ = false;
    t_.frames.push_back(f);
  }

  void check_frame_not_empty() const {
    const FrameInfo& f = t_.frames.back();
    if (f.rows == 0)
      fail(f.line, "frame", "frame " + std::to_string(f.number) + " has no particle rows");
  }

  void tag(const std::vector<std::string>& tok) {
    if (tok.size() < 2) fail(line_, tok[0], "expected '# " + tok[0] + " ID LABEL'");
    Tag g;
    g.keyword = tok[0];
    g.line = line_;
    g.id = integer(tok[1], tok[0]);
    for (std::size_t i = 2; i < tok.size(); ++i) g.label += (i > 2 ? " " : "") + tok[i];
    for (const Tag& other : t_.tags)
      if (other.keyword == g.keyword && other.id == g.id)
        fail(line_, tok[0], g.keyword + " " + tok[1] + " already named on line " +
                                std::to_string(other.line));
    t_.tags.push_back(g);
  }

  void data(const std::vector<std::string>& tok) {
    if (t_.header_line == 0) fail(line_, "", "data row before the '# columns:' header");
    if (separator_ && !t_.frames.empty())
      fail(line_, "",
           "two blank lines inside frame " + std::to_string(t_.frames.back().number) +
               " would split it into two gnuplot data sets");
    separator_ = false;
    const std::size_t n = t_.columns.size();
    if (tok.size() != n) {
      std::ostringstream os;
      os << "expected " << n << " fields (" << t_.column_list() << "), found " << tok.size();
      fail(line_, tok.size() < n ? t_.columns[tok.size()].name : "", os.str());
    }
    values_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      if (!parse_double(tok[i], values_[i]))
        fail(line_, t_.columns[i].name, "'" + tok[i] + "' is not a finite number");
    ++t_.rows;
    if (!t_.frames.empty()) ++t_.frames.back().rows;
    if (visit_) visit_(t_, values_.data(), line_);
  }

  const RowVisitor& visit_;
  TableLayout t_;
  std::vector<double> values_;
  int line_ = 0;
  int blank_run_ = 0;
  bool separator_ = false;  // two blank lines seen since the last data row
};

}  // namespace

int TableLayout::find(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == name) return static_cast<int>(i);
  return -1;
}

std::size_t TableLayout::require(const std::string& name) const {
  int i = find(name);
  if (i < 0)
    throw InputError({path, header_line, name}, "no such column (columns: " + column_list() + ")");
  return static_cast<std::size_t>(i);
}

std::string TableLayout::column_list() const {
  std::string s;
  for (const Column& c : columns) {
    if (!s.empty()) s += ' ';
    s += c.name;
    if (!c.unit.empty()) s += "[" + c.unit + "]";
  }
  return s;
}

std::string TableLayout::label(std::size_t column) const {
  const Column& c = columns.at(column);
  return c.unit.empty() ? c.name : c.name + " [" + c.unit + "]";
}

TableLayout scan_column_stream(std::istream& in, const std::string& name, const RowVisitor& visit) {
  Parser p(name, visit);
  std::string text;
  int number = 0;
  while (std::getline(in, text)) p.line(text, ++number);
  if (in.bad()) throw InputError({name, number, ""}, "read error");
  return p.finish();
}

TableLayout scan_column_file(const std::string& path, const RowVisitor& visit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, ""}, "cannot open file for reading");
  return scan_column_stream(in, path, visit);
}

TableLayout scan_column_text(const std::string& name, const std::string& text,
                             const RowVisitor& visit) {
  std::istringstream in(text);
  return scan_column_stream(in, name, visit);
}

namespace {
RowVisitor collector(std::vector<double>& values) {
  return [&values](const TableLayout& t, const double* v, int) {
    values.insert(values.end(), v, v + t.columns.size());
  };
}
}  // namespace

ColumnData read_column_file(const std::string& path) {
  ColumnData d;
  d.table = scan_column_file(path, collector(d.values));
  return d;
}

ColumnData read_column_text(const std::string& name, const std::string& text) {
  ColumnData d;
  d.table = scan_column_text(name, text, collector(d.values));
  return d;
}

}  // namespace sph::io
