#include "sph/output/book_layout.h"

#include <boost/filesystem.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "sph/io/atomic_file.h"
#include "sph/io/column_table.h"

namespace sph::output {

namespace {

// FORTRAN's E format as list-directed output gives it: 1P, seven significant digits.
void put(std::ostream& os, double v) {
  char text[32];
  std::snprintf(text, sizeof text, " %15.7E", v);
  os << text;
}

bool has_data_rows(const std::string& path) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos && line[line.find_first_not_of(" \t\r")] != '#')
      return true;
  return false;
}

}  // namespace

int write_book_layouts(const std::string& folder) {
  const boost::filesystem::path dir = boost::filesystem::path(folder) / "book";
  boost::filesystem::create_directories(dir);
  const io::ColumnTable move((boost::filesystem::path(folder) / "MOVE.MGF").string());
  const int x = move.require("x"), y = move.require("y");
  {
    io::AtomicFile f((dir / "MOVE.MGF").string());
    std::ostream& os = f.stream();
    for (const io::TableBlock& b : move.blocks()) {
      os << b.step << '\n';
      for (const auto& row : b.rows) {
        put(os, row[x]);
        put(os, row[y]);
        os << '\n';
      }
    }
    f.commit();
  }
  const std::string step_path = (boost::filesystem::path(folder) / "STEP.DAT").string();
  io::AtomicFile f((dir / "STEP.DAT").string());
  if (!has_data_rows(step_path)) {  // a run without tracks: an empty table
    f.commit();
    return static_cast<int>(move.blocks().size());
  }
  const io::ColumnTable step(step_path);
  const int cs = step.require("step"), ct = step.require("time"), ci = step.require("id");
  const int ux = step.require("ux"), uy = step.require("uy"), v = step.require("v");
  const int p = step.require("p");
  std::ostream& os = f.stream();
  for (const io::TableBlock& b : step.blocks())
    for (const auto& row : b.rows) {
      char head[48];
      std::snprintf(head, sizeof head, "%8ld", static_cast<long>(row[cs]));
      os << head;
      put(os, row[ct]);
      std::snprintf(head, sizeof head, " %8ld", static_cast<long>(row[ci]));
      os << head;
      put(os, row[v]);
      put(os, std::hypot(row[ux], row[uy]));
      put(os, row[p]);
      os << '\n';
    }
  f.commit();
  return static_cast<int>(move.blocks().size());
}

}  // namespace sph::output
