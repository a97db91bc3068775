#include "sph/io/file_digest.h"

#include <boost/crc.hpp>
#include <boost/filesystem.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sph/core/error.h"

namespace sph::io {

FileDigest digest_of(const std::string& path, const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, ""}, "cannot open the file to take its checksum");
  boost::crc_32_type crc;
  FileDigest d;
  d.name = name;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    const std::streamsize got = in.gcount();
    crc.process_bytes(buffer, static_cast<std::size_t>(got));
    d.size += static_cast<std::uintmax_t>(got);
  }
  d.crc = crc.checksum();
  return d;
}

std::string digest_text(const std::vector<FileDigest>& digests) {
  std::ostringstream os;
  for (std::size_t k = 0; k < digests.size(); ++k) {
    char crc[16];
    std::snprintf(crc, sizeof crc, "0x%08x", static_cast<unsigned>(digests[k].crc));
    os << (k ? " " : "") << digests[k].name << ' ' << digests[k].size << ' ' << crc;
  }
  return os.str();
}

std::vector<FileDigest> parse_digests(const std::string& text, const std::string& file, int line) {
  std::istringstream in(text);
  std::vector<FileDigest> out;
  std::string name, size, crc;
  while (in >> name) {
    if (!(in >> size >> crc) || crc.rfind("0x", 0) != 0)
      throw InputError({file, line, "from"}, "expected '# from: NAME SIZE 0xCRC ...'");
    FileDigest d;
    d.name = name;
    try {
      std::size_t used = 0;
      d.size = std::stoull(size, &used);
      if (used != size.size()) throw std::invalid_argument(size);
      d.crc = static_cast<std::uint32_t>(std::stoul(crc.substr(2), &used, 16));
      if (used != crc.size() - 2) throw std::invalid_argument(crc);
    } catch (const std::logic_error&) {
      throw InputError({file, line, "from"}, "bad size or checksum of " + name);
    }
    out.push_back(d);
  }
  return out;
}

std::vector<FileDigest> recorded_sources(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.rfind("# from:", 0) == 0) return parse_digests(line.substr(7), path, n);
  }
  return {};
}

void check_made_from(const std::string& made, const std::vector<FileDigest>& recorded,
                     const std::string& folder, const std::string& remedy) {
  for (const FileDigest& r : recorded) {
    const boost::filesystem::path input = boost::filesystem::path(folder) / r.name;
    if (!boost::filesystem::exists(input)) continue;
    const FileDigest now = digest_of(input.string(), r.name);
    if (now.size == r.size && now.crc == r.crc) continue;
    throw InputError({made, 0, "from"},
                     "was made from another " + r.name + " than the one beside it (" +
                         input.string() + " has changed since: " + digest_text({now}) +
                         " against " + digest_text({r}) + " recorded); " + remedy);
  }
}

}  // namespace sph::io
