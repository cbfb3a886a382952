// Result folders are atomic: a run's files appear under the name asked for all at once or not at
// all, a previous result is replaced whole or left as it was, and a killed run leaves nothing that
// looks complete.

#include "studies/common/result_folder.h"
#include "tests/studies/study_test_support.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;
using dhsim::studies::ResultFolder;

std::string contents(const fs::path& file) {
  std::ifstream is(file, std::ios::binary);
  std::ostringstream os;
  os << is.rdbuf();
  return os.str();
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

/// Every file of a folder with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    files[e.path().filename().string()] = contents(e.path());
  return files;
}

/// Siblings of `dir` other than itself.
std::vector<fs::path> siblings(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir.parent_path()))
    if (e.path() != dir) out.push_back(e.path());
  return out;
}

/// A folder holding the result of an earlier run.
void makeEarlierResult(const fs::path& dir) {
  fs::create_directories(dir);
  write(dir / "summary.json", "{\"run\": 1}\n");
  write(dir / "stale.sto", "earlier\n");
}

TEST(ResultFolder, FilesAppearOnlyAtCommit) {
  const fs::path dir = dhsim::test::freshDir("new") / "out";
  {
    ResultFolder folder(dir.string());
    write(folder.path("a.csv"), "1,2\n");
    folder.writeJson("summary.json", {{"status", "completed"}});
    EXPECT_FALSE(fs::exists(dir));
    EXPECT_FALSE(fs::exists(dir / "a.csv"));
    folder.commit();
  }
  EXPECT_EQ(contents(dir / "a.csv"), "1,2\n");
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_TRUE(siblings(dir).empty()) << siblings(dir).front();
}

TEST(ResultFolder, APreviousResultIsReplacedWhole) {
  const fs::path dir = dhsim::test::freshDir("replace") / "out";
  makeEarlierResult(dir);
  {
    ResultFolder folder(dir.string());
    folder.writeJson("summary.json", {{"run", 2}});
    EXPECT_EQ(contents(dir / "stale.sto"), "earlier\n");  // untouched until the commit
    folder.commit();
  }
  EXPECT_FALSE(fs::exists(dir / "stale.sto"));
  EXPECT_NE(contents(dir / "summary.json").find("2"), std::string::npos);
  EXPECT_TRUE(siblings(dir).empty());
}

TEST(ResultFolder, AnUncommittedRunLeavesThePreviousResultAndNoTrace) {
  const fs::path dir = dhsim::test::freshDir("abandon") / "out";
  makeEarlierResult(dir);
  const auto before = snapshot(dir);
  {
    ResultFolder folder(dir.string());
    folder.writeJson("summary.json", {{"run", 2}});
    write(folder.path("new.sto"), "new\n");
  }
  EXPECT_EQ(snapshot(dir), before);
  EXPECT_TRUE(siblings(dir).empty());
}

TEST(ResultFolder, ASealedFailureHoldsOnlyItsSummary) {
  const fs::path dir = dhsim::test::freshDir("failure") / "out";
  makeEarlierResult(dir);
  {
    ResultFolder folder(dir.string());
    write(folder.path("half.sto"), "half\n");
    EXPECT_THROW(folder.commitFailure({{"status", "failed"}}), std::logic_error);
    folder.commitFailure({{"status", "failed"}, {"message", "the solver diverged"}});
  }
  const auto files = snapshot(dir);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_NE(files.at("summary.json").find("the solver diverged"), std::string::npos);
}

TEST(ResultFolder, RefusesToReplaceWhatIsNotAResult) {
  const fs::path root = dhsim::test::freshDir("refuse");
  const fs::path home = root / "home";
  fs::create_directories(home);
  write(home / "thesis.tex", "precious\n");
  EXPECT_THROW(ResultFolder(home.string()), std::invalid_argument);
  write(root / "file", "x");
  EXPECT_THROW(ResultFolder((root / "file").string()), std::invalid_argument);
  EXPECT_THROW(ResultFolder("."), std::invalid_argument);
  EXPECT_THROW(ResultFolder("/"), std::invalid_argument);
  EXPECT_THROW(ResultFolder(""), std::invalid_argument);
  EXPECT_EQ(contents(home / "thesis.tex"), "precious\n");

  fs::create_directories(root / "empty");
  ResultFolder empty((root / "empty").string());
  EXPECT_THROW(empty.path("../escape.txt"), std::invalid_argument);
  EXPECT_THROW(empty.path("sub/../../escape.txt"), std::invalid_argument);
  EXPECT_THROW(empty.path("/tmp/escape.txt"), std::invalid_argument);
  EXPECT_THROW(empty.path("sub/./file.txt"), std::invalid_argument);
  EXPECT_THROW(empty.path("sub/"), std::invalid_argument);
  EXPECT_THROW(empty.path(".."), std::invalid_argument);
  EXPECT_THROW(empty.path(""), std::invalid_argument);
  // A file in a folder of the result: the folder is made inside the partial folder.
  const fs::path nested = empty.path("sub/file.txt");
  EXPECT_TRUE(fs::is_directory(nested.parent_path()));
  EXPECT_EQ(nested.parent_path().parent_path().parent_path(), root);
}

TEST(ResultFolder, UpdateKeepsTheResultAndRewritesNoFileInPlace) {
  const fs::path dir = dhsim::test::freshDir("update") / "out";
  makeEarlierResult(dir);
  {
    ResultFolder folder(dir.string(), ResultFolder::Mode::Update);
    write(folder.path("stale.sto"), "rewritten\n");
    folder.writeJson("verification.json", {{"ok", true}});
    // The previous result's file is a hard link of the copy: it must not change before the commit.
    EXPECT_EQ(contents(dir / "stale.sto"), "earlier\n");
    EXPECT_FALSE(fs::exists(dir / "verification.json"));
    folder.commit();
  }
  EXPECT_EQ(contents(dir / "stale.sto"), "rewritten\n");
  EXPECT_TRUE(fs::exists(dir / "verification.json"));
  EXPECT_EQ(contents(dir / "summary.json"), "{\"run\": 1}\n");
  EXPECT_THROW(ResultFolder((dir.parent_path() / "absent").string(), ResultFolder::Mode::Update),
               std::invalid_argument);
}

TEST(ResultFolder, APartialFolderOfAProcessThatIsGoneIsRemoved) {
  const fs::path dir = dhsim::test::freshDir("stale") / "out";
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  const fs::path dead = ResultFolder::partialName(dir.string(), child, 0);
  fs::create_directories(dead);
  write(dead / "summary.json", "{}");
  const fs::path alive = ResultFolder::partialName(dir.string(), getppid(), 0);
  fs::create_directories(alive);
  {
    ResultFolder folder(dir.string());
    folder.writeJson("summary.json", {{"run", 1}});
    folder.commit();
  }
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));  // its process may still be writing
}

/// dhsim simulate killed with SIGKILL while it simulates: the previous result stays byte for byte,
/// and no folder beside it looks complete.
TEST(ResultFolder, AKilledRunLeavesThePreviousResultIntact) {
  const fs::path root = dhsim::test::freshDir("kill");
  const fs::path scenario = root / "long_stand.yaml";
  write(scenario,
        "avatar: {sex: male, percentile: 50}\ncontact: {feet: true}\npassive: {enabled: true}\n"
        "controller: {type: posture_hold}\n"
        "simulation: {duration: 0.3, integrator: cpodes}\n");
  const fs::path dir = root / "out";
  const std::string dhsim = std::string(DHSIM_BINARY_DIR) + "/bin/dhsim";
  const std::string first = dhsim + " simulate --quiet --scenario " + scenario.string() +
                            " --out " + dir.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(first.c_str()), 0);
  const auto before = snapshot(dir);
  ASSERT_TRUE(before.count("summary.json"));
  ASSERT_TRUE(before.count("states.sto"));

  write(scenario,
        "avatar: {sex: male, percentile: 50}\ncontact: {feet: true}\npassive: {enabled: true}\n"
        "controller: {type: posture_hold}\n"
        "simulation: {duration: 600, integrator: cpodes}\n");
  const pid_t pid = fork();
  if (pid == 0) {
    const int null_fd = ::open("/dev/null", O_WRONLY);
    dup2(null_fd, 1);
    dup2(null_fd, 2);
    execl(dhsim.c_str(), "dhsim", "simulate", "--scenario", scenario.c_str(), "--out", dir.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path partial = ResultFolder::partialName(dir.string(), pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(partial) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(fs::exists(partial)) << "the run never started its result folder";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";

  EXPECT_EQ(snapshot(dir), before);
  for (const fs::path& other : siblings(dir)) {
    if (other == scenario) continue;
    EXPECT_EQ(other.filename().string().rfind(".out.partial-", 0), 0u) << other;
    EXPECT_FALSE(fs::exists(other / "summary.json")) << other;
  }
  // The next run into the same folder clears what the killed one left.
  write(scenario,
        "avatar: {sex: male, percentile: 50}\ncontact: {feet: true}\npassive: {enabled: true}\n"
        "controller: {type: posture_hold}\n"
        "simulation: {duration: 0.3, integrator: cpodes}\n");
  ASSERT_EQ(std::system(first.c_str()), 0);
  EXPECT_FALSE(fs::exists(partial));
}

}  // namespace
