#pragma once
// Reader for the '# columns:' tables that dlsph writes (MOVE.MGF, STEP.DAT, FORCE.DAT).
// The header names every column with its unit, 'x[m]'; columns are found by name so that
// tools keep working when a mode adds columns. MOVE.MGF splits its rows into frames, each
// opened by '# frame K step N time T' and separated from the previous one by two blank
// lines, so that gnuplot's 'index K' selects frame K; the reader checks that layout, because
// a script built on 'index' would silently plot the wrong frame otherwise.
//
// The file is streamed: a MOVE.MGF of a long run can hold hundreds of megabytes, and the
// plotting tools only need ranges over it, so rows are handed to a visitor and not kept.
#include <cstddef>
#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "sph/core/error.h"

namespace sph::io {

struct Column {
  std::string name;  // 'x'
  std::string unit;  // 'm'; empty when the header gives none ('id', 'pmat', 'exx')
};

// '# track ID LABEL' (STEP.DAT) or '# gauge K NAME' (FORCE.DAT).
struct Tag {
  std::string keyword;  // 'track' or 'gauge'
  long id = 0;
  std::string label;    // rest of the line, may be empty
  int line = 0;
};

struct FrameInfo {
  long number = 0;  // K of '# frame K'; equals the frame's position and gnuplot's index
  long step = 0;
  double time = 0.0;
  int line = 0;           // line of the '# frame' marker
  std::size_t rows = 0;   // data rows in the frame
};

class TableLayout {
 public:
  std::string path;
  std::string provenance;  // text of line 1 after '#', trimmed; empty if line 1 is not a comment
  int header_line = 0;     // line of '# columns:'
  std::vector<Column> columns;
  std::vector<Tag> tags;
  std::vector<FrameInfo> frames;  // empty for files without '# frame' markers
  std::size_t rows = 0;           // data rows in the whole file

  // 0-based index of the column, or -1.
  int find(const std::string& name) const;
  // 0-based index; throws InputError naming the file, the header line and the column.
  std::size_t require(const std::string& name) const;
  // 'x[m] y[m] ...' for messages.
  std::string column_list() const;
  // 'x [m]' for axis labels ('id' when there is no unit).
  std::string label(std::size_t column) const;
};

// Called once per data row in file order; `values` has table.columns.size() entries and the
// current frame, if the file has frames, is table.frames.back().
using RowVisitor = std::function<void(const TableLayout& table, const double* values, int line)>;

// Throws InputError with file, line and field for every malformed line.
TableLayout scan_column_file(const std::string& path, const RowVisitor& visit = {});
TableLayout scan_column_stream(std::istream& in, const std::string& name,
                               const RowVisitor& visit = {});
TableLayout scan_column_text(const std::string& name, const std::string& text,
                             const RowVisitor& visit = {});

// The whole table in memory, row-major; for small files (STEP.DAT, FORCE.DAT) and tests.
struct ColumnData {
  TableLayout table;
  std::vector<double> values;
  std::size_t width() const { return table.columns.size(); }
  double at(std::size_t row, std::size_t column) const { return values[row * width() + column]; }
};
ColumnData read_column_file(const std::string& path);
ColumnData read_column_text(const std::string& name, const std::string& text);

}  // namespace sph::io
