#pragma once
// Which device renders headless (docs/performance.md, "Which device renders"). EGL's devices
// (EGL_EXT_device_enumeration, EGL_EXT_platform_device) are listed in EGL's order; a device that
// names EGL_MESA_device_software is software (llvmpipe), any other hardware. By default the first
// hardware device that gives an OpenGL 4.5 core context renders, else Mesa's surfaceless platform
// (llvmpipe, or Mesa's own driver for a GPU it can open). `--gpu N`, LIGHTSHOP_GPU=N and
// Python's `gpu=` name a device by its index instead; each goes through parse_gpu.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightshop::runtime {

// The environment variable that chooses the device when no option does.
inline constexpr const char* kGpuEnvironment = "LIGHTSHOP_GPU";
// The largest device index accepted (far beyond any machine's device count; the bound only keeps
// the number a number).
inline constexpr int kMaxGpuIndex = 1023;

// A device choice: automatic (no index) or the device of that index. `origin` names where it
// came from in messages: "--gpu", "LIGHTSHOP_GPU", "gpu=".
struct GpuChoice {
  std::optional<int> index;
  std::string origin = "--gpu";
};

// "auto" (or "", from an empty variable) or a device index from 0 to kMaxGpuIndex, written in
// decimal digits only. Anything else: nullopt, and `why` says what is accepted.
std::optional<GpuChoice> parse_gpu(std::string_view text, std::string_view origin, std::string& why);

// The choice LIGHTSHOP_GPU makes (automatic when unset); throws Error(R0110, exit status 2) when
// it holds anything parse_gpu refuses.
GpuChoice gpu_from_environment();

struct GpuDevice {
  int index = 0;
  bool hardware = false;
  std::string drm_file;  // the DRM device file (EGL_DRM_DEVICE_FILE_EXT); empty when it has none
  std::string renderer;  // GL_RENDERER of a context on it; empty when `usable` is false
  std::string vendor;    // GL_VENDOR
  bool usable = false;   // an OpenGL 4.5 core context could be made on it
  std::string problem;   // why not, when not usable
};

// Every EGL device, each tried with a context (a few milliseconds each on llvmpipe). Empty when
// EGL cannot enumerate devices.
std::vector<GpuDevice> list_gpus();

// "hardware" | "software"
std::string_view gpu_kind(const GpuDevice& device);

// One line per device for `lsrender --list-gpus`:
// `0 software llvmpipe (LLVM 15.0.6, 256 bits) (Mesa/X.org)`, then ` /dev/dri/renderD128` when it has a file.
std::string describe_gpus(const std::vector<GpuDevice>& devices);

}  // namespace lightshop::runtime
