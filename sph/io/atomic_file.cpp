#include "sph/io/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include <boost/filesystem.hpp>
#include <locale>

#include "sph/core/error.h"

namespace fs = boost::filesystem;

namespace sph::io {

void configure_stream(std::ostream& os) {
  os.imbue(std::locale::classic());
  os.precision(9);
}

namespace {

// Removes the temporary files '.NAME.tmp.PID' (and '.NAME.tmp.PID.pub', of publish()) of `target` left by processes that no longer
// run (a run killed by SIGKILL or a power cut); those of a live process are left alone.
void remove_stale_temporaries(const fs::path& dir, const std::string& name) {
  const std::string prefix = "." + name + ".tmp.";
  boost::system::error_code ec;
  for (fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (f.rfind(prefix, 0) != 0) continue;
    std::string pid_text = f.substr(prefix.size());
    if (pid_text.size() > 4 && pid_text.compare(pid_text.size() - 4, 4, ".pub") == 0)
      pid_text.resize(pid_text.size() - 4);
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(pid_text);
    if (pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours
    boost::system::error_code rm;
    fs::remove(it->path(), rm);
  }
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  fs::path target(path);
  fs::path dir = target.parent_path();
  if (!dir.empty() && !fs::exists(dir)) fs::create_directories(dir);
  remove_stale_temporaries(dir, target.filename().string());
  temp_ = (dir / fs::path("." + target.filename().string() + ".tmp." +
                          std::to_string(static_cast<long>(::getpid()))))
              .string();
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError({path, 0, ""}, "cannot open file for writing");
  configure_stream(out_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    boost::system::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::publish() {
  out_.flush();
  if (!out_) throw InputError({path_, 0, ""}, "write failed (disk full?)");
  const std::string copy = temp_ + ".pub";
  boost::system::error_code ec;
  fs::copy_file(temp_, copy, fs::copy_options::overwrite_existing, ec);
  if (!ec) fs::rename(copy, path_, ec);
  if (ec) {
    boost::system::error_code rm;
    fs::remove(copy, rm);
    throw InputError({path_, 0, ""}, "cannot publish the file so far: " + ec.message());
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw InputError({path_, 0, ""}, "write failed (disk full?)");
  out_.close();
  boost::system::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) throw InputError({path_, 0, ""}, "cannot rename temporary file: " + ec.message());
  committed_ = true;
}

}  // namespace sph::io
