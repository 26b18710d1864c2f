// Every malformed case under tests/bad_cases/ is run through the real `sphrock run` executable
// in a fresh, empty working directory: the exit status must be the one the file's
// "# expect-exit:" line documents, stderr must contain each "# expect-message:" line, the
// process must not crash, and the working directory must still be empty afterwards.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace fs = std::filesystem;
using sphrock::testing::shell;
using sphrock::testing::shell_status;
using sphrock::testing::slurp;

namespace {

struct Outcome {
  int status = -1;
  bool signalled = false;
  std::string err;
};

// Runs `sphrock ARGS` in `cwd` with stderr captured to `errfile` (outside cwd).
Outcome run_sphrock(const fs::path& cwd, const std::string& args, const fs::path& errfile) {
  const std::string cmd = "cd '" + cwd.string() + "' && '" SPHROCK_EXE "' " + args +
                          " >/dev/null 2>'" + errfile.string() + "'";
  const int rc = shell_status(cmd);
  Outcome o;
  o.signalled =
      WIFSIGNALED(rc) || (WIFEXITED(rc) && WEXITSTATUS(rc) > 128 && WEXITSTATUS(rc) != 130);
  o.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  o.err = slurp(errfile);
  return o;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(SPHROCK_BINARY_DIR) / "bad_cases_scratch" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<fs::path> bad_cases() {
  std::vector<fs::path> v;
  for (const auto& e : fs::directory_iterator(fs::path(SPHROCK_SOURCE_DIR) / "tests" / "bad_cases"))
    if (e.path().extension() == ".toml") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST(BadCases, AtLeastFifteenFiles) {
  EXPECT_GE(bad_cases().size(), 15u);
}

TEST(BadCases, EachFailsCleanlyWithItsDocumentedMessage) {
  for (const fs::path& file : bad_cases()) {
    SCOPED_TRACE(file.filename().string());
    int expect_exit = -1;
    std::vector<std::string> expect_msgs;
    std::istringstream lines(slurp(file));
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("# expect-exit: ", 0) == 0) expect_exit = std::stoi(line.substr(15));
      if (line.rfind("# expect-message: ", 0) == 0) expect_msgs.push_back(line.substr(18));
    }
    ASSERT_EQ(expect_exit, 2) << "every bad case documents exit 2 (bad input)";
    ASSERT_FALSE(expect_msgs.empty());
    const fs::path cwd = scratch(file.stem().string());
    const fs::path err = cwd.parent_path() / (file.stem().string() + ".stderr");
    const Outcome o = run_sphrock(cwd, "run '" + file.string() + "' --quiet", err);
    EXPECT_FALSE(o.signalled) << o.err;
    EXPECT_EQ(o.status, expect_exit) << o.err;
    for (const auto& m : expect_msgs) EXPECT_NE(o.err.find(m), std::string::npos) << o.err;
    EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
    EXPECT_TRUE(fs::is_empty(cwd)) << "output left behind in " << cwd;
  }
}

// Bad --set overrides and command lines are bad input too.
TEST(BadCases, BadOverridesAndCommandLines) {
  const std::string good = std::string(SPHROCK_SOURCE_DIR) + "/cases/example1_inclined_crack.toml";
  struct Item {
    std::string args, message;
  };
  const std::vector<Item> items = {
      {"run '" + good + "' --set numerics.cfl=2",
       "--set numerics.cfl=2: numerics.cfl: must be in (0, 1]"},
      {"run '" + good + "' --set numerics.kernal=cubic",
       "numerics.kernal: unknown key (did you mean 'kernel'?)"},
      {"run '" + good + "' --set cfl=0.2", "the key needs its section"},
      {"run '" + good + "' --set flaws[3].width=0.001", "the case has no flaws[3]"},
      {"run '" + good + "' --set flaws[0].width=0.001",
       "the case has no flaws[0] (flaws are numbered from 1; the case has 1)"},
      {"run '" + good + "' --max-particles 1000", "above --max-particles 1000"},
      {"run '" + good + "' --threads 0", "--threads"},
      {"run", "case is required"},
      {"frobnicate", "A subcommand is required"},
      {"run /nonexistent/case.toml", "cannot open the case file"},
  };
  for (const auto& it : items) {
    SCOPED_TRACE(it.args);
    const fs::path cwd = scratch("cli");
    const Outcome o = run_sphrock(cwd, it.args + " --quiet", cwd.parent_path() / "cli.stderr");
    EXPECT_FALSE(o.signalled);
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find(it.message), std::string::npos) << o.err;
    EXPECT_TRUE(fs::is_empty(cwd));
  }
}

TEST(Cli, VersionAndHelp) {
  const fs::path cwd = scratch("version");
  const fs::path out = cwd.parent_path() / "version.out";
  const std::string cmd = "'" SPHROCK_EXE "' --version >'" + out.string() + "' 2>&1";
  EXPECT_EQ(shell(cmd), 0);
  EXPECT_NE(slurp(out).find("sphrock " SPHROCK_VERSION), std::string::npos);
  const std::string help = "'" SPHROCK_EXE "' --help >'" + out.string() + "' 2>&1";
  EXPECT_EQ(shell(help), 0);
  const std::string h = slurp(out);
  EXPECT_NE(h.find("Exit codes"), std::string::npos) << h;
  EXPECT_NE(h.find("particles"), std::string::npos) << h;
}
