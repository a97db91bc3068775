// Command-line parsing: every problem reported at once.
#include "sph/core/cli.h"

#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <string>

#include "sph/core/error.h"

namespace {
sph::cli::Parser parser() {
  return sph::cli::Parser("dlsph", "[options] [DIR]", "runs a scene",
                          {{"-C", "--dir", "DIR", "folder"},
                           {"--steps", "", "N", "steps"},
                           {"--dt", "", "S", "time step"},
                           {"-q", "--quiet", "", "quiet"}},
                          1);
}
struct Argv {
  explicit Argv(std::vector<std::string> a) : args(std::move(a)) {
    for (auto& s : args) ptrs.push_back(s.data());
  }
  int argc() { return static_cast<int>(ptrs.size()); }
  char** argv() { return ptrs.data(); }
  std::vector<std::string> args;
  std::vector<char*> ptrs;
};
}  // namespace

TEST(Cli, ParsesOptionsAndPositionals) {
  auto p = parser();
  Argv a({"dlsph", "-C", "run", "--steps=40", "-q", "--dt", "-1e-3", "scene"});
  ASSERT_TRUE(p.parse(a.argc(), a.argv()));
  EXPECT_EQ(p.get("-C"), "run");
  EXPECT_EQ(p.get_long("--steps", 0), 40);
  EXPECT_DOUBLE_EQ(p.get_double("--dt", 0), -1e-3);  // a negative number is a value
  EXPECT_TRUE(p.has("-q"));
  EXPECT_EQ(p.positional(), std::vector<std::string>{"scene"});
  EXPECT_NO_THROW(p.finish());
  EXPECT_EQ(p.get("--nothing", "dflt"), "dflt");
}

TEST(Cli, AllProblemsInOneUsageError) {
  auto p = parser();
  Argv a({"dlsph", "--bogus", "-x", "--quiet=1", "one", "two", "--steps=many", "--dir"});
  ASSERT_TRUE(p.parse(a.argc(), a.argv()));
  p.get_long("--steps", 10);
  try {
    p.finish();
    FAIL() << "expected UsageError";
  } catch (const sph::UsageError& e) {
    const std::string m = e.what();
    for (const char* part : {"unknown option --bogus", "unknown option -x", "--quiet takes no value",
                             "--dir needs a value (DIR)", "too many arguments (two)",
                             "--steps: 'many' is not an integer"})
      EXPECT_NE(m.find(part), std::string::npos) << "'" << m << "' lacks '" << part << "'";
    EXPECT_EQ(std::count(m.begin(), m.end(), '\n'), 5);  // six problems, one per line
  }
}

TEST(Cli, HelpStopsParsing) {
  auto p = parser();
  Argv a({"dlsph", "--bogus", "-h"});
  testing::internal::CaptureStdout();
  EXPECT_FALSE(p.parse(a.argc(), a.argv()));
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("usage: dlsph"), std::string::npos);
  EXPECT_NE(out.find("--steps N"), std::string::npos);
}

// A folder that is not there: the tool says what it was doing, the path and the reason, not
// the library's text, and exits 1.
TEST(Cli, FolderErrorsAreSaidPlainly) {
  auto body = [](int, char**) -> int {
    boost::filesystem::current_path("/nonexistent-geosph-folder");
    return 0;
  };
  testing::internal::CaptureStderr();
  const int rc = sph::cli::guarded_main("tool", body, 0, nullptr);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(rc, 1);
  EXPECT_EQ(err, "tool: error: cannot work in the folder /nonexistent-geosph-folder: No such file or directory\n");
}
