#pragma once
// Atomic output: everything is written to a temporary file in the same folder and renamed
// over the target only by commit(). A tool that fails midway leaves no half-written output.
#include <fstream>
#include <string>

namespace sph::io {

class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // Flushes, checks the stream and renames the temporary file over the target.
  void commit();
  // Puts a copy of what was written so far at the target (atomically: a copy renamed into
  // place) and goes on writing: a checkpoint's tables, which a run killed later still leaves.
  void publish();

 private:
  std::string path_;
  std::string temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Sets C locale, full precision for doubles written by the project's writers.
void configure_stream(std::ostream& os);

}  // namespace sph::io
