#pragma once
// What a file was made from: the size and CRC-32 of each input, recorded in the header of the
// file made from them ("# from: 1.dat 61234 0x1a2b3c4d 2.dat 1890 0x99aa00ff"). The next tool
// compares the record with the inputs beside it and refuses a mismatch, naming both files: a
// state left from an earlier fc run is not run against a 1.dat or 2.dat edited since.
#include <cstdint>
#include <string>
#include <vector>

namespace sph::io {

struct FileDigest {
  std::string name;  // as recorded (no folder)
  std::uintmax_t size = 0;
  std::uint32_t crc = 0;
};

// The digest of the file at `path`, recorded under `name`; throws InputError if unreadable.
FileDigest digest_of(const std::string& path, const std::string& name);
// "NAME SIZE 0xCRC ..." for a '# from:' header line, and back; parse throws InputError naming
// `file` and `line` on a malformed record.
std::string digest_text(const std::vector<FileDigest>& digests);
std::vector<FileDigest> parse_digests(const std::string& text, const std::string& file, int line);

// The '# from:' line of a file written by this project (empty when it has none, as a file
// written by hand or by the book's program).
std::vector<FileDigest> recorded_sources(const std::string& path);

// Compares each recorded input with the file of that name in `folder` (a missing file is not
// checked: the state may have been copied on its own). Throws InputError naming `made` and the
// input that changed, with the remedy `remedy` ("run fc again").
void check_made_from(const std::string& made, const std::vector<FileDigest>& recorded,
                     const std::string& folder, const std::string& remedy);

}  // namespace sph::io
