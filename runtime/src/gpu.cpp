// The device choice's one parser (runtime/gpu.h); enumeration is in context_egl.cpp.
#include "lightshop/runtime/gpu.h"

#include <cstdlib>

#include "lightshop/runtime/error.h"

namespace lightshop::runtime {

std::optional<GpuChoice> parse_gpu(std::string_view text, std::string_view origin, std::string& why) {
  GpuChoice choice;
  choice.origin = std::string(origin);
  if (text.empty() || text == "auto") return choice;
  int value = 0;
  bool digits = text.size() <= 4;
  for (char c : text) {
    if (c < '0' || c > '9') digits = false;
    if (digits) value = value * 10 + (c - '0');
  }
  if (!digits || value > kMaxGpuIndex) {
    why = std::string(origin) + " `" + std::string(text) +
          "` is not a device: it takes `auto` or a device index from 0 to " + std::to_string(kMaxGpuIndex) +
          " (`lsrender --list-gpus` lists them)";
    return std::nullopt;
  }
  choice.index = value;
  return choice;
}

GpuChoice gpu_from_environment() {
  const char* text = std::getenv(kGpuEnvironment);
  std::string why;
  std::optional<GpuChoice> choice = parse_gpu(text ? text : "", kGpuEnvironment, why);
  if (!choice) throw Error(codes::gpu, why, 2);
  return *choice;
}

std::string_view gpu_kind(const GpuDevice& device) {
  return device.hardware ? "hardware" : "software";
}

std::string describe_gpus(const std::vector<GpuDevice>& devices) {
  std::string out;
  for (const GpuDevice& d : devices) {
    out += std::to_string(d.index) + " " + std::string(gpu_kind(d)) + " ";
    out += d.usable ? d.renderer + " (" + d.vendor + ")" : "unusable: " + d.problem;
    if (!d.drm_file.empty()) out += " " + d.drm_file;
    out += "\n";
  }
  return out;
}

}  // namespace lightshop::runtime
