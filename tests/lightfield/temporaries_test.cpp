// Temporaries in progress (input/temporaries.h): a SIGINT, SIGTERM or SIGHUP removes every
// registered temporary and ends the process by that signal; a folder output is replaced in one
// step, never missing; and lsfield, killed while it writes a folder over an old one, leaves the
// old one whole or the new one complete and no temporary.
#include "lightshop/input/temporaries.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <memory>
#include <thread>

#include "lightshop/input/write_file.h"
#include "test_util.h"

namespace fs = std::filesystem;
using lightshop::input::replace_folder;
using lightshop::input::Temporary;
using lightshop::input::TemporaryKind;

namespace {

void touch(const fs::path& p, const std::string& text = "x") {
  std::ofstream(p) << text;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Entries of `dir` whose name says temporary.
std::vector<std::string> temporaries_in(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos)
      found.push_back(e.path().filename().string());
  return found;
}

}  // namespace

TEST(Temporaries, ASignalRemovesEveryRegisteredTemporaryAndEndsTheProcessByIt) {
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
    lftest::TempDir tmp;
    const fs::path file = tmp / ".out.tmp.host.1.png", folder = tmp / ".views.tmp.host.1",
                   done = tmp / "done.png";
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      // Defaults, as a tool starts with (the test runner may have others).
      for (int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, SIG_DFL);
      Temporary a(file, TemporaryKind::file);
      touch(file);
      Temporary b(folder, TemporaryKind::folder);
      fs::create_directory(folder);
      for (int i = 0; i < 40; ++i) touch(folder / ("view_" + std::to_string(i) + ".png"));
      {
        Temporary c(tmp / ".done.tmp.host.1.png", TemporaryKind::file);
        touch(c.path());
        fs::rename(c.path(), done);
        c.release();  // renamed into place: not removed, not registered
      }
      ::kill(::getpid(), signal);
      ::_exit(99);  // not reached: the signal ends the process
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "signal " << signal << ": exit " << WEXITSTATUS(status);
    EXPECT_EQ(WTERMSIG(status), signal);
    EXPECT_FALSE(fs::exists(file)) << signal;
    EXPECT_FALSE(fs::exists(folder)) << signal;
    EXPECT_TRUE(fs::exists(done)) << signal;
  }
}

TEST(Temporaries, OnEveryOrdinaryWayOutTheTemporaryIsRemoved) {
  lftest::TempDir tmp;
  try {
    Temporary t(tmp / ".x.tmp.h.1", TemporaryKind::folder);
    fs::create_directory(t.path());
    touch(t.path() / "a");
    throw std::runtime_error("failed half-way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(temporaries_in(tmp.path()).empty());
  // More at once than the handler holds: each still removed on an ordinary way out.
  {
    std::vector<std::unique_ptr<Temporary>> many;
    for (int i = 0; i < lightshop::input::kMaxTemporaries + 8; ++i) {
      many.push_back(
          std::make_unique<Temporary>(tmp / (".f" + std::to_string(i) + ".tmp"), TemporaryKind::file));
      touch(many.back()->path());
    }
  }
  EXPECT_TRUE(temporaries_in(tmp.path()).empty());
}

TEST(Temporaries, AFolderIsReplacedInOneStepAndTheOldOneRemoved) {
  lftest::TempDir tmp;
  const fs::path out = tmp / "out", fresh = tmp / ".out.tmp.h.1";
  fs::create_directory(fresh);
  touch(fresh / "lightfield.toml", "first");
  ASSERT_EQ(replace_folder(fresh, out), "");  // nothing there yet: a rename
  EXPECT_EQ(read(out / "lightfield.toml"), "first");
  fs::create_directory(fresh);
  touch(fresh / "lightfield.toml", "second");
  ASSERT_EQ(replace_folder(fresh, out), "");
  EXPECT_EQ(read(out / "lightfield.toml"), "second");
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_TRUE(temporaries_in(tmp.path()).empty());  // the old one went with the temporary's name
}

// lsfield writing a folder light field over an older one, killed by SIGTERM or SIGINT at several
// points of the write (as soon as its temporary folder appears, after some views, after most):
// the exit status is the signal's, no temporary is left, and `out` is the old light field whole
// or the new one complete, never missing.
TEST(Temporaries, LsfieldKilledWhileReplacingAFolderLeavesAnOutputAndNoTemporary) {
  lftest::TempDir tmp;
  const fs::path out = tmp / "out";
  auto old =
      lftest::lsfield("synth toy --views 2x2 --size 8x8 --samples 1 -o " + lftest::quote(out.string()));
  ASSERT_EQ(old.rc, 0) << old.output;
  const std::string old_manifest = read(out / "lightfield.toml");
  int caught_mid_write = 0;
  for (int signal : {SIGTERM, SIGINT})
    for (int views_written : {0, 40, 200}) {
      const pid_t child = ::fork();
      ASSERT_GE(child, 0);
      if (child == 0) {
        ::setpgid(0, 0);
        for (int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, SIG_DFL);
        ::execl(LSFIELD_EXE, LSFIELD_EXE, "synth", "toy", "--views", "16x16", "--size", "96x96", "--samples",
                "1", "-o", out.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
      }
      // Waits (polling, no deadline asserted) for the temporary folder to hold `views_written`
      // views, or for the process to end first.
      int status = 0;
      bool ended = false;
      for (;;) {
        if (::waitpid(child, &status, WNOHANG) == child) {
          ended = true;
          break;
        }
        const std::vector<std::string> temps = temporaries_in(tmp.path());
        if (!temps.empty()) {
          std::error_code ec;
          int n = 0;
          for (fs::directory_iterator it(tmp / temps.front(), ec), end; !ec && it != end; it.increment(ec))
            ++n;
          if (n >= views_written) break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      if (!ended) {
        // Stopped first, so that a temporary seen now is one the signal finds mid-write.
        ::kill(child, SIGSTOP);
        ASSERT_EQ(::waitpid(child, &status, WUNTRACED), child);
        const bool mid_write = WIFSTOPPED(status) && !temporaries_in(tmp.path()).empty();
        caught_mid_write += mid_write;
        ::kill(child, signal);
        ::kill(child, SIGCONT);
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        if (mid_write) {
          ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status);
          EXPECT_EQ(WTERMSIG(status), signal);
        }
      }
      EXPECT_TRUE(temporaries_in(tmp.path()).empty()) << "signal " << signal << " after " << views_written;
      ASSERT_TRUE(fs::exists(out / "lightfield.toml")) << "the output went missing";
      const std::string manifest = read(out / "lightfield.toml");
      if (manifest == old_manifest) {
        EXPECT_TRUE(fs::exists(out / "view_01_01.png"));  // the old one, whole
      } else {
        EXPECT_TRUE(fs::exists(out / "view_15_15.png"));  // the new one, complete
        // Back to the old one for the next round.
        ASSERT_EQ(
            lftest::lsfield("synth toy --views 2x2 --size 8x8 --samples 1 -o " + lftest::quote(out.string()))
                .rc,
            0);
      }
    }
  EXPECT_GT(caught_mid_write, 0) << "every run ended before its kill: the job is too small to test";
}

// The rename-aside path replace_folder takes where the file system cannot exchange two folders,
// forced by its test hook (LIGHTSHOP_NO_RENAME_EXCHANGE=1, temporaries.h). That the hook takes it
// shows where the two paths differ: only renaming aside needs the name `TEMPORARY.old` free. Then
// a process replacing a folder over and over on that path, killed at many moments, leaves the
// output whole every time (the old one or the new one, never missing) and no temporary.
TEST(Temporaries, TheRenameAsidePathNeverLeavesTheOutputMissing) {
  lftest::TempDir tmp;
  const fs::path out = tmp / "out", fresh = tmp / ".out.tmp.h.1";
  fs::create_directory(out);
  touch(out / "lightfield.toml", "old");
  touch(out / "views", "old");
  fs::create_directories(tmp / ".out.tmp.h.1.old" / "occupied");
  fs::create_directory(fresh);
  touch(fresh / "lightfield.toml", "new");
  touch(fresh / "views", "new");
  ::setenv("LIGHTSHOP_NO_RENAME_EXCHANGE", "1", 1);
  const std::string refused = replace_folder(fresh, out);
  ::unsetenv("LIGHTSHOP_NO_RENAME_EXCHANGE");
  EXPECT_NE(refused, "") << "the hook did not take the rename-aside path";
  EXPECT_EQ(read(out / "lightfield.toml"), "old");  // on failure the old folder is where it was
  EXPECT_EQ(replace_folder(fresh, out), "");        // the exchange needs no such name
  EXPECT_EQ(read(out / "lightfield.toml"), "new");
  fs::remove_all(tmp / ".out.tmp.h.1.old");

  int replaced_before_kill = 0;
  for (int round = 0; round < 24; ++round) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, SIG_DFL);
      ::setenv("LIGHTSHOP_NO_RENAME_EXCHANGE", "1", 1);
      try {
        for (int i = 0;; ++i) {
          Temporary t(tmp / (".out.tmp.h." + std::to_string(::getpid())), TemporaryKind::folder);
          fs::create_directory(t.path());
          touch(t.path() / "lightfield.toml", std::to_string(i));
          touch(t.path() / "views", std::to_string(i));
          if (replace_folder(t.path(), out) != "") ::_exit(3);
          t.release();
          if (i == 0) touch(tmp / "replaced");
        }
      } catch (...) {
        ::_exit(4);
      }
    }
    // A kill at a different moment each round: at once, or after the child's first replacements.
    std::this_thread::sleep_for(std::chrono::microseconds(round * 700));
    ::kill(child, round % 2 ? SIGTERM : SIGINT);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status);
    replaced_before_kill += fs::exists(tmp / "replaced");
    fs::remove(tmp / "replaced");
    ASSERT_TRUE(fs::exists(out / "lightfield.toml")) << "round " << round << ": the output went missing";
    EXPECT_TRUE(fs::exists(out / "views")) << "round " << round << ": the output is not whole";
    EXPECT_EQ(read(out / "lightfield.toml"), read(out / "views")) << "round " << round;
    EXPECT_TRUE(temporaries_in(tmp.path()).empty()) << "round " << round;
  }
  EXPECT_GT(replaced_before_kill, 0) << "every kill came before the first replacement";
}
