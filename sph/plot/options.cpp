#include "sph/plot/options.h"

#include "sph/io/records.h"

namespace sph::plot {

bool parse_size(const std::string& s, int& width, int& height) {
  auto x = s.find('x');
  if (x == std::string::npos) return false;
  long w, h;
  if (!parse_long(s.substr(0, x), w) || !parse_long(s.substr(x + 1), h)) return false;
  if (w < 16 || h < 16 || w > 20000 || h > 20000) return false;
  width = static_cast<int>(w);
  height = static_cast<int>(h);
  return true;
}

bool parse_id_list(const std::string& s, std::vector<long>& ids) {
  std::vector<long> out;
  std::size_t start = 0;
  while (true) {
    auto comma = s.find(',', start);
    std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    long v;
    if (!parse_long(item, v)) return false;
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  ids = out;
  return true;
}

}  // namespace sph::plot
