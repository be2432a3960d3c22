// lsdiff as a process: hostile inputs end at once with a clear error, never a hang, an abort or
// an uncaught exception; bad option values are usage errors (exit 2).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "run_command.h"

namespace {

namespace fs = std::filesystem;
using lightshop::test_support::run_command;
using lightshop::test_support::shell_quote;

const std::string kLsdiff = LSDIFF_PATH;

fs::path temp_dir() {
  fs::path dir = fs::temp_directory_path() / ("lsdiff_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

int lsdiff(const std::string& args, std::string* out) {
  // Bounded, so that a regression is a failure rather than a hung suite.
  return run_command("timeout 60 " + kLsdiff + " " + args, out);
}

TEST(LsdiffCli, ReplayReadsOnlyRegularFiles) {
  std::string out;
  EXPECT_EQ(lsdiff("--no-reduce --replay /dev/zero", &out), 2) << out;
  EXPECT_NE(out.find("lsdiff: error: /dev/zero: is a device, not a regular file"), std::string::npos) << out;
  const fs::path fifo = temp_dir() / "program.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(lsdiff("--no-reduce --replay " + shell_quote(fifo.string()), &out), 2) << out;
  EXPECT_NE(out.find("is a FIFO, not a regular file"), std::string::npos) << out;
  fs::remove(fifo);
}

TEST(LsdiffCli, AChainOfThreeThousandCallsIsRefusedByTheCompilersBudget) {
  std::string text = "LtFloat f0(LtFloat x) { return x + 1.0; }\n";
  for (int i = 1; i < 3000; ++i)
    text +=
        "LtFloat f" + std::to_string(i) + "(LtFloat x) { return f" + std::to_string(i - 1) + "(x) + 1.0; }\n";
  text += "LtColor main(LtVec2 p) { return LtColor(f2999(0.0), 0, 0, 1); }\n";
  const fs::path program = temp_dir() / "chain.lsl";
  write(program, text);
  std::string out;
  EXPECT_EQ(lsdiff("--no-reduce --replay " + shell_quote(program.string()), &out), 1) << out;
  EXPECT_NE(out.find("error[E0502]"), std::string::npos) << out;
  EXPECT_NE(out.find("1 invalid"), std::string::npos) << out;
}

TEST(LsdiffCli, TheReduceFolderMustBeAFolder) {
  const fs::path file = temp_dir() / "not-a-folder";
  write(file, "x");
  std::string out;
  for (const std::string& path : {file.string(), std::string("/dev/null")}) {
    EXPECT_EQ(lsdiff("--count 1 --reduce " + shell_quote(path), &out), 2) << out;
    EXPECT_NE(out.find("lsdiff: error: --reduce " + path + ": is not a folder"), std::string::npos) << out;
    EXPECT_EQ(out.find("filesystem_error"), std::string::npos) << out;
  }
}

TEST(LsdiffCli, OptionValuesAreReadWhole) {
  std::string out;
  for (const char* args : {"--tolerance nan", "--tolerance inf", "--tolerance -1", "--tolerance 0.1x",
                           "--seed 1e3", "--seed -1", "--seed x", "--count 2.5", "--reduce-trials 0"}) {
    EXPECT_EQ(lsdiff(args, &out), 2) << args << "\n" << out;
    EXPECT_NE(out.find("lsdiff: error: "), std::string::npos) << args << "\n" << out;
  }
}

TEST(LsdiffCli, AnUnknownOptionGetsTheClosestKnownOne) {
  std::string out;
  EXPECT_EQ(lsdiff("--sede 3", &out), 2) << out;
  EXPECT_NE(out.find("unknown argument `--sede`; did you mean `--seed`?"), std::string::npos) << out;
}

// lsdiff's scratch folder (where spirv-val's module and log go) is a registered temporary
// (input/temporaries.h): a SIGTERM or SIGINT while it runs removes it, and the exit status is the
// signal's.
TEST(LsdiffCli, ASignalRemovesTheScratchFolder) {
  for (int signal : {SIGTERM, SIGINT}) {
    const fs::path dir = temp_dir() / ("scratch-" + std::to_string(signal));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, SIG_DFL);
      ::setenv("TMPDIR", dir.c_str(), 1);
      ::execl(kLsdiff.c_str(), kLsdiff.c_str(), "--no-reduce", "--quiet", "--count", "100000", nullptr);
      ::_exit(127);
    }
    const fs::path scratch = dir / ("lsdiff." + std::to_string(child));
    // Polls (no deadline asserted) until the folder is there or lsdiff ended.
    int status = 0;
    bool ended = false;
    while (!fs::exists(scratch)) {
      if (::waitpid(child, &status, WNOHANG) == child) {
        ended = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_FALSE(ended) << "lsdiff ended before it made its scratch folder: exit " << WEXITSTATUS(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // into the run
    ::kill(child, signal);
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status);
    EXPECT_EQ(WTERMSIG(status), signal);
    EXPECT_FALSE(fs::exists(scratch)) << "the scratch folder was left behind";
    fs::remove_all(dir);
  }
}

}  // namespace
