#pragma once
// lsrender's outputs: single images, sequences (--frames, --shard), videos (--frames with -o
// .mp4/.webm/.gif, --quality) and quilts (--quilt), at a chosen sample depth (--depth). Parsing and the frame
// loop live here, apart from the rest of the command line; the work itself is the runtime's.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lightshop/input/command_line.h"
#include "lightshop/runtime/accumulate.h"
#include "lightshop/runtime/quilt.h"
#include "lightshop/runtime/renderer.h"
#include "lightshop/runtime/sequence.h"
#include "lightshop/runtime/video.h"

namespace lsrender {

namespace input = lightshop::input;
namespace runtime = lightshop::runtime;

// The lines these options add to `lsrender --help`.
extern const char* const kOutputUsage;

// Prints, once a run, that a JPEG output drops the alpha of `image` (runtime::alpha_dropped_warning).
void warn_alpha_dropped(const runtime::Image& image, const std::filesystem::path& path);

struct OutputOptions {
  std::string output;             // -o: a file, or with frames a pattern holding %04d
  int width = 512, height = 512;  // --size: the image, or one view of a quilt
  double time = 0;
  std::optional<std::pair<int, int>> frames;
  double fps = 24;
  bool overwrite = false;
  bool quiet = false;
  runtime::ImageDepth depth = runtime::ImageDepth::Default;
  std::optional<runtime::QuiltLayout> quilt;
  std::optional<double> viewcone;
  bool viewcone_fit = false;  // --viewcone fit: from the light fields' camera planes, once loaded
  std::optional<std::string> shard_text;
  std::optional<int> quality;  // --quality, for a video
  int accumulate =
      runtime::kDefaultFrameCount;  // --accumulate: frames averaged for a program that reads LiFrameIndex()
  runtime::Shard shard;             // resolved by check_outputs
  // Depth (docs/depth.md, "Depth out"): --focus-at X,Y (pixels from the lower left), --aov depth
  // (-o is the depth map, .exr or .pfm) and --rgbd (-o holds colour and depth side by side).
  std::optional<std::pair<int, int>> focus_at;
  bool aov_depth = false;
  bool rgbd = false;
};

// A non-negative decimal integer of at most `max_digits` digits (no sign, no spaces), the form
// every count and size on lsrender's command line takes.
bool parse_int(const std::string& s, int& out, size_t max_digits = 9);

enum class Parsed { NotMine, Yes, Error };
// Consumes the current argument (and its value) when it is --quilt, --viewcone, --depth, --shard,
// --accumulate, --quality, --focus-at, --aov or --rgbd.
Parsed parse_output_option(input::CommandLine& args, OutputOptions& o, std::string& error);

// The one `%d`/`%0Nd` of a frame pattern; false when there is none, or anything else with `%`.
bool frame_pattern(const std::string& pattern, size_t& at, size_t& length, int& width);

// The video -o names (.mp4, .webm, .gif), if it names one: the frames then go to one file.
std::optional<runtime::VideoFormat> video_output(const OutputOptions& o);

// Checks the combination once the command line is read and resolves --shard (reading Slurm's
// variables). "" when fine, else the usage message. `interactive`: --bench or --watch.
std::string check_outputs(OutputOptions& o, bool interactive);

// Every file the run writes, in order, after check_outputs: the image (or quilt, with its suffix),
// or this shard's frames.
std::vector<std::filesystem::path> output_paths(const OutputOptions& o);

// Renders and writes the image, quilt or sequence. `stop`: a signal asked to stop after the frame
// in progress. Returns the exit status. Throws runtime::Error.
// `R` is runtime::Renderer or runtime::CpuRenderer.
template <typename R>
int write_outputs(R& renderer, const OutputOptions& o, const std::function<bool()>& stop);

}  // namespace lsrender
