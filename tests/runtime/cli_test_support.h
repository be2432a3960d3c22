#pragma once
// What the lsrender process tests share (cli_test.cpp, cli_rendering_test.cpp,
// cli_cpu_backend_test.cpp): the tools' paths, running a command, scratch folders, reading
// images back, and a small scene and shader.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "processes.h"
#include "run_command.h"

namespace lsrender_cli_test {

namespace fs = std::filesystem;
inline const std::string kLsrender = LSRENDER_PATH;
inline const std::string kLsc = LSC_PATH;
inline const fs::path kExamples = EXAMPLES_BUILD_DIR;         // synthetic examples with generated data
inline const fs::path kSourceExamples = EXAMPLES_SOURCE_DIR;  // for the real-data examples

// Runs a shell command; stdout+stderr into *out; returns the exit status.
// Every shader is compiled afresh (no Mesa disk cache), as on a first run.
inline int run(const std::string& command, std::string* out = nullptr) {
  return lightshop::test_support::run_command("export MESA_SHADER_CACHE_DISABLE=true; " + command, out);
}

// Only stderr of a command.
inline int run_stderr(const std::string& command, std::string* err) {
  fs::path tmp = fs::temp_directory_path() / ("lsrender-cli-stderr-" + std::to_string(getpid()));
  int status = run("(" + command + " 2>" + tmp.string() + " >/dev/null)");
  std::ifstream in(tmp);
  std::stringstream s;
  s << in.rdbuf();
  *err = s.str();
  fs::remove(tmp);
  return status;
}

inline fs::path temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("lsrender-cli-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<float> read_image(const fs::path& p, int& w, int& h) {
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) return {};
  w = in->spec().width;
  h = in->spec().height;
  std::vector<float> px(static_cast<size_t>(w) * h * in->spec().nchannels);
  in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, px.data());
  return px;
}

inline std::string scene_and(const std::string& example, const std::string& shader) {
  return (kExamples / example / "scene.toml").string() + " " + (kExamples / example / shader).string();
}

inline const char* kSimpleScene = R"([[camera]]
name = "cam"
[uniforms]
level = 0.5
)";
inline const char* kSimpleShader = R"(uniform LtFloat level = 0.25;
LtColor main(LtVec2 p) { return LtVec4(level, p.x / LiResolution().x, LiTime() / 10.0, 1); }
)";

}  // namespace lsrender_cli_test
