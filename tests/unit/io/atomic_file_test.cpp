// Atomic output: nothing appears (no target, no temporary) unless commit() is called.
#include "sph/io/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../test_support.h"

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(AtomicFile, UncommittedLeavesNoFile) {
  sph::test::ScratchDir dir;
  {
    sph::io::AtomicFile f(dir.file("out.dat"));
    f.stream() << "half written\n";
    EXPECT_FALSE(dir.entries().empty());  // the temporary exists meanwhile
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, CommitReplacesAndUncommittedKeepsOld) {
  sph::test::ScratchDir dir;
  const std::string path = dir.file("out.dat");
  {
    sph::io::AtomicFile f(path);
    f.stream() << 0.1 << " first\n";
    f.commit();
  }
  EXPECT_EQ(slurp(path), "0.1 first\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.dat"});
  {
    sph::io::AtomicFile f(path);
    f.stream() << "second\n";
  }
  EXPECT_EQ(slurp(path), "0.1 first\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.dat"});
  // Missing folders are created.
  {
    sph::io::AtomicFile f(dir.file("a/b/c.dat"));
    f.stream() << "x";
    f.commit();
  }
  EXPECT_EQ(slurp(dir.file("a/b/c.dat")), "x");
}

TEST(AtomicFile, RemovesTheTemporariesOfDeadProcessesOnly) {
  sph::test::ScratchDir dir;
  // PID 1 is alive (init); a PID above the kernel's pid_max never is.
  const std::string dead = dir.file(".OUT.DAT.tmp.2147483000");
  const std::string alive = dir.file(".OUT.DAT.tmp.1");
  const std::string other = dir.file(".OTHER.DAT.tmp.2147483000");
  for (const std::string& f : {dead, alive, other}) std::ofstream(f) << "partial frame\n";
  {
    sph::io::AtomicFile out(dir.file("OUT.DAT"));
    out.stream() << "x\n";
    out.commit();
  }
  EXPECT_FALSE(boost::filesystem::exists(dead));
  EXPECT_TRUE(boost::filesystem::exists(alive));
  EXPECT_TRUE(boost::filesystem::exists(other));  // another file's temporaries are not touched
}
