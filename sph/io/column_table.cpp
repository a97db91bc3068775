#include "sph/io/column_table.h"

#include "sph/core/error.h"
#include "sph/io/column_file.h"

namespace sph::io {

// One parser for the format: the streaming reader of column_file.h checks every line and the frame
// layout; this class keeps the rows in memory, split by frame, for the analysis tools.
ColumnTable::ColumnTable(const std::string& path) : path_(path) {
  std::size_t frames_seen = 0;
  const io::TableLayout t = io::scan_column_file(
      path, [&](const io::TableLayout& table, const double* values, int) {
        if (blocks_.empty() || table.frames.size() != frames_seen) {
          frames_seen = table.frames.size();
          TableBlock b;
          if (!table.frames.empty()) {
            b.step = table.frames.back().step;
            b.time = table.frames.back().time;
          }
          blocks_.push_back(b);
        }
        blocks_.back().rows.emplace_back(values, values + table.columns.size());
      });
  for (const Column& c : t.columns) {
    names_.push_back(c.name);
    units_.push_back(c.unit);
  }
  for (const io::Tag& g : t.tags)
    comments_.push_back(g.keyword + " " + std::to_string(g.id) + " " + g.label);
  // Frames without rows still count (a run stopped before any particle line is impossible,
  // but a file may be cut by hand).
  if (!t.frames.empty() && blocks_.size() < t.frames.size()) {
    blocks_.clear();
    throw InputError({path, 0, "frames"}, "a frame holds no particle rows");
  }
}

int ColumnTable::column(const std::string& name) const {
  const auto b = name.find('[');
  const std::string n = b == std::string::npos ? name : name.substr(0, b);
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == n) return static_cast<int>(k);
  return -1;
}

int ColumnTable::require(const std::string& name) const {
  const int c = column(name);
  if (c < 0) throw InputError({path_, 0, name}, "the file has no column '" + name + "'");
  return c;
}

}  // namespace sph::io
