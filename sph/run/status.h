#pragma once
// The STATUS file of a run folder: one line saying what the outputs beside it are, so that
// the tables of an older or a killed run are never taken for the current one:
//   running: step 1200 of 6000, t = 0.6 s, pid 4242, started 2026-12-16T19:05:15Z, updated ...
//   finished: step 6000, t = 3 s, wall 812.4 s
//   stopped at step 3117 (t = 1.56 s): <the reason>
//   interrupted at step 2500 (t = 1.25 s) by SIGINT; resume with --restart RESTART.DAT
// A run killed by SIGKILL leaves "running" with the pid of a process that no longer exists
// (and CHECKPOINT.DAT, when one was written, to resume from). Written atomically each time.
#include <string>

namespace sph::run {

class RunStatus {
 public:
  // An empty path writes nothing (library callers that want no file).
  explicit RunStatus(std::string path);
  void running(long step, long last_step, double time);
  void finished(long step, double time, double wall);
  void stopped(const std::string& why);
  // Every line of the file (for the tests and for tools that read it).
  const std::string& last() const { return last_; }

 private:
  void write(const std::string& line);
  std::string path_;
  std::string started_;
  std::string last_;
};

// The time now as 2026-12-16T19:05:15Z.
std::string utc_now();

}  // namespace sph::run
