#include "sph/run/status.h"

#include <ctime>
#include <sstream>

#include <unistd.h>

#include "sph/io/atomic_file.h"

namespace sph::run {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

RunStatus::RunStatus(std::string path) : path_(std::move(path)), started_(utc_now()) {}

void RunStatus::write(const std::string& line) {
  last_ = line;
  if (path_.empty()) return;
  io::AtomicFile f(path_);
  f.stream() << line << "\n";
  f.commit();
}

void RunStatus::running(long step, long last_step, double time) {
  std::ostringstream os;
  os << "running: step " << step << " of " << last_step << ", t = " << time << " s, pid "
     << static_cast<long>(::getpid()) << ", started " << started_ << ", updated " << utc_now();
  write(os.str());
}

void RunStatus::finished(long step, double time, double wall) {
  std::ostringstream os;
  os << "finished: step " << step << ", t = " << time << " s, wall " << wall << " s, "
     << utc_now();
  write(os.str());
}

void RunStatus::stopped(const std::string& why) { write(why); }

}  // namespace sph::run
