#include "sph/plot/paths.h"

#include <boost/filesystem.hpp>

#include "sph/core/error.h"

namespace fs = boost::filesystem;

namespace sph::plot {

std::string path_from(const std::string& dir, const std::string& target) {
  boost::system::error_code ec;
  fs::path t = fs::weakly_canonical(fs::absolute(target), ec);
  if (ec) t = fs::absolute(target);
  fs::path d = fs::weakly_canonical(fs::absolute(dir), ec);
  if (ec) d = fs::absolute(dir);
  fs::path rel = t.lexically_relative(d);
  return rel.empty() ? t.string() : rel.string();
}

std::string sibling_folder(const std::string& file, const std::string& folder) {
  fs::path parent = fs::path(file).parent_path();
  return parent.empty() ? folder : (parent / folder).string();
}

void require_regular_file(const std::string& path) {
  boost::system::error_code ec;
  const auto st = boost::filesystem::status(path, ec);
  if (ec || !boost::filesystem::exists(st))
    throw UsageError(path + ": no such file");
  if (!boost::filesystem::is_regular_file(st))
    throw UsageError(path + " is not a regular file (a pipe or a device): gnuplot reads the table "
                            "again for every picture, so save the stream to a file first "
                            "(e.g. cat > MOVE.MGF) and name that file");
}

}  // namespace sph::plot
