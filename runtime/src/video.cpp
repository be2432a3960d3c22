#include "lightshop/runtime/video.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "lightshop/input/write_file.h"
#include "lightshop/lightfield/color.h"
#include "lightshop/runtime/error.h"

#ifdef LIGHTSHOP_HAVE_FFMPEG
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}
#endif

namespace lightshop::runtime {
namespace fs = std::filesystem;

std::optional<VideoFormat> video_format(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".mp4") return VideoFormat::Mp4;
  if (ext == ".webm") return VideoFormat::WebM;
  if (ext == ".gif") return VideoFormat::Gif;
  return std::nullopt;
}

std::string video_support() {
#ifdef LIGHTSHOP_HAVE_FFMPEG
  return "";
#elif defined(LIGHTSHOP_VIDEO_OFF)
  // The libraries may well be installed: what to change is the option, not the packages.
  return "this build of LightShop has no video output: it was built without FFmpeg's libraries "
         "(configured with -DLIGHTSHOP_WITH_VIDEO=OFF; configure with ON to encode video). Render a "
         "sequence of images instead, e.g. -o 'frames/%04d.png' (docs/animation.md)";
#else
  return "this build of LightShop has no video output: it was built without FFmpeg's libraries "
         "(libavcodec, libavformat, libswscale; scripts/install-deps.sh installs them). Render a "
         "sequence of images instead, e.g. -o 'frames/%04d.png' (docs/animation.md)";
#endif
}

std::string video_options_error(VideoFormat format, const VideoOptions& o) {
  if (o.quality < 0 || o.quality > kMaxVideoQuality)
    return "--quality must be from 0 to " + std::to_string(kMaxVideoQuality) + " (got " +
           std::to_string(o.quality) + ")";
  if (!(o.fps > 0) || o.fps > 1000) return "a video's --fps must be above 0 and at most 1000";
  if (o.width < 1 || o.height < 1) return "a video needs a frame size";
  if (format != VideoFormat::Gif && (o.width % 2 || o.height % 2))
    return "MP4 and WebM frames are yuv420p, which needs an even width and height (the frame is " +
           std::to_string(o.width) + "x" + std::to_string(o.height) + "); change --size, or write a .gif";
  return "";
}

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  throw Error(codes::video_write, path.string() + ": " + what, 2);
}

}  // namespace

#ifdef LIGHTSHOP_HAVE_FFMPEG

namespace {

// A frame as a JPEG holds it: premultiplied colour over black, sRGB-encoded to 8 bits.
void to_srgb8(const Image& frame, std::vector<std::uint8_t>& rgb) {
  const size_t pixels = static_cast<size_t>(frame.width) * frame.height;
  rgb.resize(pixels * 3);
  for (size_t i = 0; i < pixels; ++i)
    for (int k = 0; k < 3; ++k)
      rgb[i * 3 + k] = lightfield::srgb8_from_linear(std::clamp(frame.rgba[i * 4 + k], 0.0f, 1.0f));
}

// Median cut over a 5-bit-per-channel histogram: up to 256 colours that follow where the frame's
// pixels are, each the mean of the pixels it stands for; every pixel then takes the nearest
// colour of its histogram cell. No dithering: a dither pattern changes from frame to frame and
// shimmers when played.
struct Palette {
  std::vector<std::uint32_t> argb;  // up to 256 entries, 0xAARRGGBB
  std::vector<std::uint8_t> index;  // per pixel
};

Palette quantize(const std::vector<std::uint8_t>& rgb, size_t pixels) {
  constexpr int kBits = 5, kSide = 1 << kBits, kCells = kSide * kSide * kSide;
  struct Cell {
    std::uint32_t count = 0;
    std::uint64_t sum[3] = {0, 0, 0};
  };
  std::vector<Cell> cells(kCells);
  auto cell_of = [&](size_t i) {
    return ((rgb[i * 3] >> 3) << (2 * kBits)) | ((rgb[i * 3 + 1] >> 3) << kBits) | (rgb[i * 3 + 2] >> 3);
  };
  for (size_t i = 0; i < pixels; ++i) {
    Cell& c = cells[static_cast<size_t>(cell_of(i))];
    ++c.count;
    for (int k = 0; k < 3; ++k) c.sum[k] += rgb[i * 3 + k];
  }
  std::vector<int> used;
  for (int i = 0; i < kCells; ++i)
    if (cells[static_cast<size_t>(i)].count) used.push_back(i);
  auto channel = [](int cell, int k) { return (cell >> (kBits * (2 - k))) & (kSide - 1); };

  // Boxes are ranges of `used`; the box with the most pixels times its longest side is split at
  // its pixel median along that side.
  struct Box {
    size_t begin, end;
    std::uint64_t pixels;
    int axis, extent;
  };
  auto measure = [&](size_t begin, size_t end) {
    Box b{begin, end, 0, 0, 0};
    int lo[3] = {kSide, kSide, kSide}, hi[3] = {-1, -1, -1};
    for (size_t i = begin; i < end; ++i) {
      b.pixels += cells[static_cast<size_t>(used[i])].count;
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], channel(used[i], k));
        hi[k] = std::max(hi[k], channel(used[i], k));
      }
    }
    for (int k = 0; k < 3; ++k)
      if (hi[k] - lo[k] > b.extent) b.extent = hi[k] - lo[k], b.axis = k;
    return b;
  };
  std::vector<Box> boxes;
  if (!used.empty()) boxes.push_back(measure(0, used.size()));
  while (boxes.size() < 256) {
    size_t pick = boxes.size();
    std::uint64_t best = 0;
    for (size_t i = 0; i < boxes.size(); ++i) {
      const std::uint64_t score = boxes[i].pixels * static_cast<std::uint64_t>(boxes[i].extent);
      if (boxes[i].end - boxes[i].begin > 1 && score > best) best = score, pick = i;
    }
    if (pick == boxes.size()) break;
    const Box b = boxes[pick];
    std::sort(used.begin() + static_cast<std::ptrdiff_t>(b.begin),
              used.begin() + static_cast<std::ptrdiff_t>(b.end),
              [&](int x, int y) { return channel(x, b.axis) < channel(y, b.axis); });
    std::uint64_t seen = 0;
    size_t split = b.begin + 1;
    for (size_t i = b.begin; i + 1 < b.end; ++i) {
      seen += cells[static_cast<size_t>(used[i])].count;
      split = i + 1;
      if (2 * seen >= b.pixels) break;
    }
    boxes[pick] = measure(b.begin, split);
    boxes.push_back(measure(split, b.end));
  }

  Palette p;
  std::vector<std::array<int, 3>> colours;
  for (const Box& b : boxes) {
    std::uint64_t sum[3] = {0, 0, 0}, n = 0;
    for (size_t i = b.begin; i < b.end; ++i) {
      const Cell& c = cells[static_cast<size_t>(used[i])];
      n += c.count;
      for (int k = 0; k < 3; ++k) sum[k] += c.sum[k];
    }
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) c[static_cast<size_t>(k)] = static_cast<int>((sum[k] + n / 2) / n);
    colours.push_back(c);
    p.argb.push_back(0xFF000000u | static_cast<std::uint32_t>(c[0]) << 16 |
                     static_cast<std::uint32_t>(c[1]) << 8 | static_cast<std::uint32_t>(c[2]));
  }
  if (p.argb.empty()) p.argb.push_back(0xFF000000u);
  // The nearest colour to each used cell's mean, then a few rounds of Lloyd's refinement: each
  // colour moved to the mean of the cells nearest it (median cut alone leaves ~27 dB on smooth
  // gradients, three rounds ~3 dB more).
  std::vector<std::uint8_t> nearest(kCells, 0);
  auto assign = [&] {
    for (int cell : used) {
      const Cell& c = cells[static_cast<size_t>(cell)];
      int mean[3];
      for (int k = 0; k < 3; ++k) mean[k] = static_cast<int>(c.sum[k] / c.count);
      int best = 0, best_d = 1 << 30;
      for (size_t j = 0; j < colours.size(); ++j) {
        int d = 0;
        for (int k = 0; k < 3; ++k) {
          const int e = mean[k] - colours[j][static_cast<size_t>(k)];
          d += e * e;
        }
        if (d < best_d) best_d = d, best = static_cast<int>(j);
      }
      nearest[static_cast<size_t>(cell)] = static_cast<std::uint8_t>(best);
    }
  };
  assign();
  for (int round = 0; round < 3 && !colours.empty(); ++round) {
    std::vector<std::array<std::uint64_t, 4>> sums(colours.size(), {0, 0, 0, 0});
    for (int cell : used) {
      const Cell& c = cells[static_cast<size_t>(cell)];
      auto& t = sums[nearest[static_cast<size_t>(cell)]];
      for (int k = 0; k < 3; ++k) t[static_cast<size_t>(k)] += c.sum[k];
      t[3] += c.count;
    }
    for (size_t j = 0; j < colours.size(); ++j)
      if (sums[j][3])
        for (int k = 0; k < 3; ++k)
          colours[j][static_cast<size_t>(k)] =
              static_cast<int>((sums[j][static_cast<size_t>(k)] + sums[j][3] / 2) / sums[j][3]);
    assign();
  }
  for (size_t j = 0; j < colours.size(); ++j)
    p.argb[j] = 0xFF000000u | static_cast<std::uint32_t>(colours[j][0]) << 16 |
                static_cast<std::uint32_t>(colours[j][1]) << 8 | static_cast<std::uint32_t>(colours[j][2]);
  p.index.resize(pixels);
  for (size_t i = 0; i < pixels; ++i) p.index[i] = nearest[static_cast<size_t>(cell_of(i))];
  return p;
}

// FFmpeg's own messages are kept, not printed: the last error-level one joins the message of the
// Error a failed step throws (x264's "width not divisible by 2", a muxer's complaint).
thread_local std::string g_last_ffmpeg_message;

void keep_ffmpeg_message(void* object, int level, const char* format, va_list arguments) {
  if (level > AV_LOG_ERROR) return;
  char line[512];
  int prefix = 0;
  av_log_format_line2(object, level, format, arguments, line, sizeof line, &prefix);
  std::string text = line;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (!text.empty()) g_last_ffmpeg_message = text;
}

std::string av_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  std::string message = text;
  if (!g_last_ffmpeg_message.empty()) message += " (" + g_last_ffmpeg_message + ")";
  g_last_ffmpeg_message.clear();
  return message;
}
}  // namespace

struct VideoWriter::State {
  fs::path output, destination, temporary;
  VideoFormat format = VideoFormat::Mp4;
  VideoOptions options;
  AVFormatContext* container = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::vector<std::uint8_t> rgb;
  int count = 0;
  bool finished = false;

  ~State() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(scaler);
    avcodec_free_context(&codec);
    if (container) {
      if (container->pb) avio_closep(&container->pb);
      avformat_free_context(container);
    }
    if (!finished && !temporary.empty()) ::unlink(temporary.c_str());
  }

  void check(int result, const char* step) {
    if (result < 0) fail(output, std::string("cannot encode the video: ") + step + ": " + av_error(result));
  }

  // Sends `f` (nullptr: the end) and writes every packet the encoder has ready.
  void encode(AVFrame* f) {
    check(avcodec_send_frame(codec, f), "sending a frame to the encoder");
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "encoding a frame");
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(container, packet), "writing a packet");
    }
  }
};

VideoWriter::VideoWriter(const fs::path& path, const VideoOptions& options)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.output = path;
  av_log_set_callback(keep_ffmpeg_message);
  g_last_ffmpeg_message.clear();
  const std::optional<VideoFormat> format = video_format(path);
  if (!format) fail(path, "not a video name (use .mp4, .webm or .gif)");
  s.format = *format;
  s.options = options;
  if (std::string why = video_options_error(s.format, options); !why.empty()) fail(path, why);
  if (std::string why = input::output_problem(path); !why.empty()) fail(path, why);
  s.destination = input::output_destination(path);
  s.temporary = input::temporary_sibling(s.destination);
  // Made here by the shared rule (never through a symlink), then opened by FFmpeg by name: the
  // MP4 muxer reopens it to move its index to the front.
  if (std::string why = input::write_bytes(s.temporary, ""); !why.empty()) {
    s.temporary.clear();
    fail(path, "cannot write: " + why);
  }

  const bool gif = s.format == VideoFormat::Gif;
  const char* muxer = s.format == VideoFormat::Mp4 ? "mp4" : s.format == VideoFormat::WebM ? "webm" : "gif";
  s.check(avformat_alloc_output_context2(&s.container, nullptr, muxer, s.temporary.c_str()),
          "choosing the container");
  const AVCodec* encoder = s.format == VideoFormat::Mp4    ? avcodec_find_encoder_by_name("libx264")
                           : s.format == VideoFormat::WebM ? avcodec_find_encoder_by_name("libvpx-vp9")
                                                           : avcodec_find_encoder(AV_CODEC_ID_GIF);
  if (!encoder)
    fail(path, std::string("this FFmpeg has no ") +
                   (s.format == VideoFormat::Mp4    ? "libx264"
                    : s.format == VideoFormat::WebM ? "libvpx-vp9"
                                                    : "GIF") +
                   " encoder");
  s.stream = avformat_new_stream(s.container, nullptr);
  s.codec = avcodec_alloc_context3(encoder);
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (!s.stream || !s.codec || !s.frame || !s.packet) fail(path, "out of memory");

  const AVRational rate = av_d2q(options.fps, 100000);
  s.codec->width = options.width;
  s.codec->height = options.height;
  s.codec->time_base = av_inv_q(rate);
  s.codec->framerate = rate;
  s.stream->time_base = s.codec->time_base;
  s.stream->avg_frame_rate = rate;
  s.codec->pix_fmt = gif ? AV_PIX_FMT_PAL8 : AV_PIX_FMT_YUV420P;
  AVDictionary* settings = nullptr;
  const double keep = 1.0 - options.quality / 100.0;
  if (!gif) {
    // What the frames hold: sRGB-encoded values through the BT.709 matrix in video range. Players
    // show BT.709-tagged video as sRGB values on an sRGB screen, which is what the frames are.
    s.codec->color_primaries = AVCOL_PRI_BT709;
    s.codec->color_trc = AVCOL_TRC_BT709;
    s.codec->colorspace = AVCOL_SPC_BT709;
    s.codec->color_range = AVCOL_RANGE_MPEG;
    s.codec->chroma_sample_location = AVCHROMA_LOC_LEFT;
  }
  if (s.format == VideoFormat::Mp4) {
    const long crf = std::max(1L, std::lround(51 * keep));
    av_dict_set(&settings, "crf", std::to_string(crf).c_str(), 0);
    av_dict_set(&settings, "preset", "medium", 0);
  } else if (s.format == VideoFormat::WebM) {
    s.codec->bit_rate = 0;  // constant quality
    av_dict_set(&settings, "crf", std::to_string(std::lround(63 * keep)).c_str(), 0);
    av_dict_set(&settings, "row-mt", "1", 0);
    av_dict_set(&settings, "deadline", "good", 0);
    av_dict_set(&settings, "cpu-used", "4", 0);
  }
  if (s.container->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  const int opened = avcodec_open2(s.codec, encoder, &settings);
  av_dict_free(&settings);
  s.check(opened, "opening the encoder");
  s.check(avcodec_parameters_from_context(s.stream->codecpar, s.codec), "setting up the stream");

  s.frame->format = s.codec->pix_fmt;
  s.frame->width = options.width;
  s.frame->height = options.height;
  s.check(av_frame_get_buffer(s.frame, 0), "allocating a frame");
  if (!gif) {
    s.scaler = sws_getContext(options.width, options.height, AV_PIX_FMT_RGB24, options.width, options.height,
                              AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT,
                              nullptr, nullptr, nullptr);
    if (!s.scaler) fail(path, "cannot set up the conversion to yuv420p");
    // Full-range RGB in, BT.709 video range out.
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(s.scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  }

  s.check(avio_open(&s.container->pb, s.temporary.c_str(), AVIO_FLAG_WRITE), "opening the file");
  AVDictionary* muxing = nullptr;
  if (s.format == VideoFormat::Mp4)
    av_dict_set(&muxing, "movflags", "+faststart", 0);  // playable while it downloads
  if (gif) av_dict_set(&muxing, "loop", "0", 0);        // forever
  const int header = avformat_write_header(s.container, &muxing);
  av_dict_free(&muxing);
  s.check(header, "writing the header");
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::add(const Image& image) {
  State& s = *state_;
  if (s.finished) fail(s.output, "the video is already finished");
  if (image.width != s.options.width || image.height != s.options.height)
    fail(s.output, "a frame of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                       " in a video of " + std::to_string(s.options.width) + "x" +
                       std::to_string(s.options.height));
  to_srgb8(image, s.rgb);
  s.check(av_frame_make_writable(s.frame), "preparing a frame");
  if (s.format == VideoFormat::Gif) {
    const size_t pixels = static_cast<size_t>(image.width) * image.height;
    Palette p = quantize(s.rgb, pixels);
    for (int y = 0; y < image.height; ++y)
      std::memcpy(s.frame->data[0] + static_cast<ptrdiff_t>(y) * s.frame->linesize[0],
                  &p.index[static_cast<size_t>(y) * image.width], static_cast<size_t>(image.width));
    std::uint32_t* palette = reinterpret_cast<std::uint32_t*>(s.frame->data[1]);
    std::fill(palette, palette + 256, 0xFF000000u);
    std::copy(p.argb.begin(), p.argb.end(), palette);
  } else {
    const std::uint8_t* planes[1] = {s.rgb.data()};
    const int strides[1] = {image.width * 3};
    sws_scale(s.scaler, planes, strides, 0, image.height, s.frame->data, s.frame->linesize);
  }
  s.frame->pts = s.count++;
  s.encode(s.frame);
}

void VideoWriter::finish() {
  State& s = *state_;
  if (s.finished) return;
  if (s.count == 0) fail(s.output, "a video needs at least one frame");
  s.encode(nullptr);
  s.check(av_write_trailer(s.container), "writing the index");
  s.check(avio_closep(&s.container->pb), "closing the file");
  if (std::rename(s.temporary.c_str(), s.destination.c_str()) != 0)
    fail(s.output, std::string("cannot write: ") + std::strerror(errno));
  s.finished = true;
}

#else  // no FFmpeg: every video is refused

struct VideoWriter::State {
  fs::path destination;
  int count = 0;
};

VideoWriter::VideoWriter(const fs::path& path, const VideoOptions&) : state_(std::make_unique<State>()) {
  fail(path, video_support());
}
VideoWriter::~VideoWriter() = default;
void VideoWriter::add(const Image&) {}
void VideoWriter::finish() {}

#endif

int VideoWriter::frames() const {
  return state_->count;
}
const fs::path& VideoWriter::destination() const {
  return state_->destination;
}

}  // namespace lightshop::runtime
