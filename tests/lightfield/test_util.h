#pragma once
// Shared helpers for the light-field tests: the real-data folder, scratch folders, and running
// lsfield as a process.

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>

#include "lightshop/lightfield/lightfield.h"
#include "run_command.h"

namespace lftest {

namespace fs = std::filesystem;

// LIGHTSHOP_DATA, else ../shared/data beside the checkout.
inline std::optional<fs::path> data_dir() {
  if (const char* env = std::getenv("LIGHTSHOP_DATA"); env && *env) {
    if (fs::is_directory(env)) return fs::path(env);
    return std::nullopt;
  }
  fs::path p = LIGHTSHOP_DEFAULT_DATA;
  if (fs::is_directory(p)) return p;
  return std::nullopt;
}

inline std::optional<fs::path> dataset(const std::string& name) {
  auto d = data_dir();
  if (!d || !fs::is_directory(*d / name)) return std::nullopt;
  return *d / name;
}

#define LF_REQUIRE_DATASET(var, name)                                                                    \
  auto var##_opt = ::lftest::dataset(name);                                                              \
  if (!var##_opt)                                                                                        \
    GTEST_SKIP() << "dataset " << name << " not found (set LIGHTSHOP_DATA or put it in ../shared/data)"; \
  const std::filesystem::path var = *var##_opt

// A fresh scratch folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    path_ = fs::temp_directory_path() / ("lightshop-lf-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& s) const { return path_ / s; }

 private:
  fs::path path_;
};

struct RunResult {
  int rc = -1;
  std::string output;  // stdout and stderr together
};

inline std::string quote(const std::string& s) {
  return lightshop::test_support::shell_quote(s);
}

// Runs lsfield with `args` (already quoted where needed). With `timeout_s`, a run that takes
// longer is killed and fails the test (rc 124) instead of hanging the suite: for FIFOs.
inline RunResult lsfield(const std::string& args, int timeout_s = 0) {
  std::string cmd = (timeout_s > 0 ? "timeout -k 5 " + std::to_string(timeout_s) + " " : std::string()) +
                    quote(LSFIELD_EXE) + " " + args;
  RunResult r;
  r.rc = lightshop::test_support::run_command(cmd, &r.output);
  return r;
}

inline void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// No temporary or partial outputs left in `dir` (the atomic-write contract).
inline bool no_leftovers(const fs::path& dir) {
  for (auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return false;
  return true;
}

inline double psnr_rgba8(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b) {
  double se = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    double d = double(a[i]) - double(b[i]);
    se += d * d;
  }
  double mse = se / double(a.size());
  return mse == 0 ? 999 : 10 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace lftest
