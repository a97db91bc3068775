// compare: numerical diff of two output tables (STEP.DAT, MOVE.MGF, FORCE.DAT) for the
// regression tests against reference/. Columns must match by name; every value must agree
// within abs + rel * |reference| (per column from a tolerance file: lines 'COLUMN ABS REL',
// '*' for the default). Prints the worst differences; exit status 1 when any is out.
// --report lists the largest absolute difference of every column (how the tolerances of
// reference/ were set: docs/references.md).
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <map>
#include <vector>

#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/io/column_table.h"
#include "sph/io/records.h"

namespace {

struct Tol {
  double abs = 1e-9;
  double rel = 1e-6;
};

int body(int argc, char** argv) {
  sph::cli::Parser cli("compare", "REFERENCE RESULT [--tolerance FILE]",
                       "Compares two output tables column by column within tolerances.",
                       {{"--tolerance", "", "FILE", "per-column tolerances: lines 'COLUMN ABS REL'"},
                        {"--report", "", "", "print the largest difference of every column"}},
                       2);
  if (!cli.parse(argc, argv)) return 0;
  if (cli.positional().size() != 2) cli.problem("expected a reference and a result file");
  cli.finish();
  std::map<std::string, Tol> tol;
  Tol fallback;
  if (cli.has("--tolerance")) {
    sph::io::RecordFile f(cli.get("--tolerance"));
    for (const auto& r : f.records()) {
      f.require_fields(r, 3, "COLUMN ABS REL");
      Tol t{f.number(r, 1, "abs"), f.number(r, 2, "rel")};
      if (r.tokens[0] == "*") fallback = t;
      else tol[r.tokens[0]] = t;
    }
  }
  const sph::io::ColumnTable a(cli.positional()[0]), b(cli.positional()[1]);
  if (a.names() != b.names())
    throw sph::InputError({b.path(), 0, "columns"}, "columns differ from " + a.path());
  if (a.blocks().size() != b.blocks().size())
    throw sph::InputError({b.path(), 0, "frames"},
                          std::to_string(b.blocks().size()) + " blocks, the reference has " +
                              std::to_string(a.blocks().size()));
  std::vector<double> largest(a.names().size(), 0.0);
  long bad = 0, checked = 0;
  double worst = 0.0;
  std::string worst_where;
  for (std::size_t k = 0; k < a.blocks().size(); ++k) {
    const auto& ra = a.blocks()[k].rows;
    const auto& rb = b.blocks()[k].rows;
    if (ra.size() != rb.size())
      throw sph::InputError({b.path(), 0, "rows"}, "block " + std::to_string(k) + " has " +
                                                       std::to_string(rb.size()) + " rows, the reference " +
                                                       std::to_string(ra.size()));
    for (std::size_t r = 0; r < ra.size(); ++r)
      for (std::size_t c = 0; c < a.names().size(); ++c) {
        const auto it = tol.find(a.names()[c]);
        const Tol t = it == tol.end() ? fallback : it->second;
        const double d = std::abs(ra[r][c] - rb[r][c]);
        largest[c] = std::max(largest[c], d);
        const double allowed = t.abs + t.rel * std::abs(ra[r][c]);
        ++checked;
        if (d > allowed) {
          ++bad;
          if (d / allowed > worst) {
            worst = d / allowed;
            char buf[200];
            std::snprintf(buf, sizeof buf, "block %zu row %zu column %s: %.9g vs %.9g", k, r + 1,
                          a.names()[c].c_str(), ra[r][c], rb[r][c]);
            worst_where = buf;
          }
        }
      }
  }
  if (cli.has("--report"))
    for (std::size_t c = 0; c < a.names().size(); ++c)
      std::printf("largest difference %s %.3g\n", a.names()[c].c_str(), largest[c]);
  std::printf("compare %s: %ld values, %ld outside the tolerance\n", b.path().c_str(), checked, bad);
  if (bad) {
    std::printf("worst (%.3g x the tolerance): %s\n", worst, worst_where.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("compare", body, argc, argv); }
