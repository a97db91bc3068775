#include "sph/output/resume.h"

#include <cstdlib>
#include <fstream>
#include <ostream>
#include <vector>

#include "sph/core/error.h"

namespace sph::output {

int copy_before_step(const std::string& path, const std::string& columns_line, long step,
                     std::ostream& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, ""}, "cannot open the earlier output to append to it");
  std::string line;
  std::vector<std::string> blanks;  // held until a kept line follows
  int frames = 0, number = 0;
  bool columns_seen = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("# run stopped", 0) == 0) continue;
    if (line.empty()) {
      blanks.push_back(line);
      continue;
    }
    if (line.rfind("# columns:", 0) == 0) {
      if (line != columns_line)
        throw InputError({path, number, "columns"},
                         "cannot append: the columns differ from this run's (" + columns_line + ")");
      columns_seen = true;
    } else if (line.rfind("# frame ", 0) == 0) {
      const auto at = line.find(" step ");
      if (at != std::string::npos && std::atol(line.c_str() + at + 6) >= step) break;
      ++frames;
    } else if (line[0] != '#' && std::atol(line.c_str()) >= step && frames == 0) {
      break;  // a row of STEP.DAT or FORCE.DAT at or after the restart step
    }
    for (const std::string& b : blanks) out << b << "\n";
    blanks.clear();
    out << line << "\n";
  }
  if (!columns_seen) throw InputError({path, 0, "columns"}, "missing '# columns:' header line");
  return frames;
}

}  // namespace sph::output
