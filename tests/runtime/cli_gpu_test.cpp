// The EGL device choice (docs/cli.md, "Which device renders"): `lsrender --list-gpus`, `--gpu N`
// and LIGHTSHOP_GPU, one parser and one error (R0110) for both. On a machine without a GPU the
// only device is Mesa's software one; nothing here needs a GPU.
#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace lsrender_cli_test {
namespace {

struct Listed {
  int index;
  std::string kind, rest;
};

std::vector<Listed> list_gpus() {
  std::string out;
  EXPECT_EQ(run(kLsrender + " --list-gpus 2>/dev/null", &out), 0) << out;
  std::vector<Listed> devices;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    Listed d{};
    std::istringstream words(line);
    words >> d.index >> d.kind;
    std::getline(words, d.rest);
    devices.push_back(d);
  }
  return devices;
}

// `lsrender -v` names the renderer on one stderr line: the GL strings, then the device.
std::string renderer_line(const std::string& err) {
  const auto at = err.find("lsrender: renderer ");
  return at == std::string::npos ? std::string() : err.substr(at, err.find('\n', at) - at);
}

std::string base(const fs::path& dir) {
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "s.lsl", kSimpleShader);
  return kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() + " --size 8x8";
}

TEST(LsrenderGpu, ListsEachDeviceWithItsIndexAndKind) {
  const std::vector<Listed> devices = list_gpus();
  for (size_t i = 0; i < devices.size(); ++i) {
    EXPECT_EQ(devices[i].index, static_cast<int>(i));
    EXPECT_TRUE(devices[i].kind == "hardware" || devices[i].kind == "software") << devices[i].kind;
    EXPECT_FALSE(devices[i].rest.empty());
  }
  // Mesa's software device is llvmpipe, where Mesa lists one.
  for (const Listed& d : devices) {
    if (d.kind == "software" && d.rest.find("unusable") == std::string::npos) {
      EXPECT_NE(d.rest.find("llvmpipe"), std::string::npos) << d.rest;
    }
  }
}

TEST(LsrenderGpu, AnIndexRendersOnThatDeviceAndTheVariableAgrees) {
  const std::vector<Listed> devices = list_gpus();
  if (devices.empty()) GTEST_SKIP() << "EGL lists no devices here";
  fs::path dir = temp_dir("gpu-choice");
  const std::string cmd = base(dir);
  std::string flag_err, env_err, auto_err;
  ASSERT_EQ(run_stderr(cmd + " -v --gpu 0 -o " + (dir / "flag.exr").string(), &flag_err), 0) << flag_err;
  ASSERT_EQ(run_stderr("LIGHTSHOP_GPU=0 " + cmd + " -v -o " + (dir / "env.exr").string(), &env_err), 0)
      << env_err;
  const std::string line = renderer_line(flag_err);
  EXPECT_NE(line.find("; EGL device 0 (" + devices[0].kind), std::string::npos) << flag_err;
  EXPECT_EQ(renderer_line(env_err), line);
  // The GL renderer is the one the list gives for device 0.
  const std::string listed = devices[0].rest.substr(1, devices[0].rest.find(" (") - 1);
  EXPECT_EQ(line.rfind("lsrender: renderer " + listed, 0), 0u) << line << " vs " << devices[0].rest;
  int w = 0, h = 0;
  EXPECT_EQ(read_image(dir / "flag.exr", w, h), read_image(dir / "env.exr", w, h));
  // The option wins over the variable, which is then not read at all.
  std::string err;
  EXPECT_EQ(
      run_stderr("LIGHTSHOP_GPU=nonsense " + cmd + " -v --gpu 0 -o " + (dir / "both.exr").string(), &err), 0)
      << err;
  EXPECT_EQ(renderer_line(err), line);
  // Automatic: a hardware device when one is listed, else Mesa's surfaceless platform; the same
  // pixels as device 0 where both are llvmpipe.
  ASSERT_EQ(run_stderr(cmd + " -v --gpu auto -o " + (dir / "auto.exr").string(), &auto_err), 0) << auto_err;
  bool any_hardware = false;
  for (const Listed& d : devices)
    any_hardware |= d.kind == "hardware" && d.rest.find("unusable") == std::string::npos;
  if (!any_hardware) {
    EXPECT_NE(renderer_line(auto_err).find("; EGL surfaceless (Mesa)"), std::string::npos) << auto_err;
    if (devices[0].kind == "software") {
      EXPECT_EQ(read_image(dir / "auto.exr", w, h), read_image(dir / "flag.exr", w, h));
    }
  } else {
    EXPECT_NE(renderer_line(auto_err).find("(hardware"), std::string::npos) << auto_err;
  }
  fs::remove_all(dir);
}

TEST(LsrenderGpu, AnIndexWithNoDeviceIsR0110FromTheOptionAndTheVariable) {
  const std::string missing = std::to_string(list_gpus().size());
  fs::path dir = temp_dir("gpu-missing");
  const std::string cmd = base(dir) + " -o " + (dir / "o.png").string();
  std::string err;
  EXPECT_EQ(run_stderr(cmd + " --gpu " + missing, &err), 2);
  EXPECT_NE(err.find("lsrender: error[R0110]: --gpu " + missing + ": there is no EGL device " + missing),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("lsrender --list-gpus"), std::string::npos) << err;
  EXPECT_EQ(run_stderr("LIGHTSHOP_GPU=" + missing + " " + cmd, &err), 2);
  EXPECT_NE(
      err.find("lsrender: error[R0110]: LIGHTSHOP_GPU " + missing + ": there is no EGL device " + missing),
      std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir / "o.png"));
  fs::remove_all(dir);
}

TEST(LsrenderGpu, ValuesThatAreNoDeviceAreRefusedAlikeFromTheOptionAndTheVariable) {
  fs::path dir = temp_dir("gpu-bad");
  const std::string cmd = base(dir) + " -o " + (dir / "o.png").string();
  for (const std::string bad : {"-1", "x", "1.5", "0x1", "+1", "1e3", "99999", "1024", "AUTO"}) {
    std::string flag_err, env_err;
    EXPECT_EQ(run_stderr(cmd + " --gpu '" + bad + "'", &flag_err), 2) << bad;
    EXPECT_NE(flag_err.find("lsrender: error[R0110]: --gpu `" + bad + "` is not a device"), std::string::npos)
        << flag_err;
    EXPECT_EQ(run_stderr("LIGHTSHOP_GPU='" + bad + "' " + cmd, &env_err), 2) << bad;
    EXPECT_NE(env_err.find("lsrender: error[R0110]: LIGHTSHOP_GPU `" + bad + "` is not a device"),
              std::string::npos)
        << env_err;
  }
  std::string err;
  EXPECT_EQ(run_stderr(cmd + " --gpu", &err), 2);
  EXPECT_EQ(run_stderr(cmd + " --gpu 0 --backend osmesa", &err), 2);
  EXPECT_NE(err.find("--gpu picks an EGL device"), std::string::npos) << err;
  // OSMesa is software only: the variable does not concern it.
  EXPECT_EQ(run_stderr("LIGHTSHOP_GPU=x " + cmd + " --backend osmesa", &err), 0) << err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lsrender_cli_test
