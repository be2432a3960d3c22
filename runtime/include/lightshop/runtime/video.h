#pragma once
// Video files encoded from rendered frames through FFmpeg's libraries (docs/animation.md): H.264
// in MP4, VP9 in WebM, and GIF. Frames are the images the runtime renders (linear premultiplied
// RGBA), converted as a JPEG is: sRGB-encoded colour over black, 8 bits; then to yuv420p with the
// BT.709 matrix in video range, tagged BT.709 (MP4, WebM), or to a palette of 256 colours per
// frame (GIF). The file is written to a temporary name beside the output and renamed onto it
// when the last frame is in (input/write_file.h's rule): an encode that fails or is abandoned
// leaves nothing.
//
//   runtime::VideoWriter video("orbit.mp4", {512, 512, 24.0, runtime::kDefaultVideoQuality});
//   for (int i = 0; i < 96; ++i) video.add(render_frame(i));
//   video.finish();
//
// FFmpeg is optional at build time: without it video_support() says so and VideoWriter throws.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "lightshop/runtime/image.h"

namespace lightshop::runtime {

enum class VideoFormat { Mp4, WebM, Gif };

// The video type of an output name by its extension (.mp4, .webm, .gif, any case); nullopt for
// anything else (an image or an unknown type).
std::optional<VideoFormat> video_format(const std::filesystem::path& path);

// "" when this build encodes video, else why not ("lsrender was built without FFmpeg's
// libraries ...").
std::string video_support();

// --quality: 0 (smallest file) to 100 (best). H.264's CRF is 51·(1 − Q/100), at least 1 (CRF 0
// is lossless, which most players cannot decode); VP9's is 63·(1 − Q/100). GIF has no
// quality setting: its palette is always 256 colours. The default is H.264's CRF 18.
inline constexpr int kDefaultVideoQuality = 65;
inline constexpr int kMaxVideoQuality = 100;

// The longest video: 100 000 frames is over an hour at 24 fps, far past what a light-field
// animation needs; a mistyped range (`--frames 1-9999999`) is refused before it starts.
inline constexpr int kMaxVideoFrames = 100000;

struct VideoOptions {
  int width = 0, height = 0;  // every frame's size; MP4 and WebM need both even (yuv420p)
  double fps = 24;            // frames per second; GIF keeps delays in 1/100 s
  int quality = kDefaultVideoQuality;
};

// "" when a video of `format` can hold frames of `options`, else why not (an odd size for
// yuv420p, a quality outside 0..100, a frame rate above 1000 or not positive).
std::string video_options_error(VideoFormat format, const VideoOptions& options);

class VideoWriter {
 public:
  // Opens the encoder and a temporary file beside `path` (input::temporary_sibling); the
  // format is video_format(path). Throws Error (R0203, exit status 2) when the output cannot be
  // written there, when this build has no FFmpeg, or when video_options_error refuses `options`.
  VideoWriter(const std::filesystem::path& path, const VideoOptions& options);
  // An unfinished video is abandoned: its temporary file removed, `path` untouched.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Encodes one frame; `frame` must be options.width × options.height. Throws Error (R0203).
  void add(const Image& frame);
  // Flushes the encoder, closes the file and renames it onto the output (for a symlink, onto the
  // file it names). Throws Error (R0203).
  void finish();

  int frames() const;
  // The file finish() writes: input::output_destination(path).
  const std::filesystem::path& destination() const;

  struct State;

 private:
  std::unique_ptr<State> state_;
};

}  // namespace lightshop::runtime
