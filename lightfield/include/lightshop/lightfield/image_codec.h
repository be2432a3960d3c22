#pragma once
// Image files, read and written sample for sample as the file holds them: PNG through libpng
// directly, every other format through OpenImageIO, which lives in a module loaded the first
// time such a file is met. OpenImageIO and the ~250 libraries it links cost a process ~0.4 s to
// load and relocate (docs/performance.md, "Start-up"); a run that reads and writes only PNG and
// .lsf files never pays it.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace lightshop::lightfield::codec {

enum class Sample { u8, u16, half, f32, f64, other };

struct Header {
  int width = 0, height = 0, depth = 1, channels = 0;
  Sample sample = Sample::other;
  std::string quilt_geometry;  // the kQuiltGeometryAttribute text, when the file has one
};

// What to read once the header is known: `channels` samples a pixel (the file's first ones) as
// u8 or f32 into `pixels` (width × height × channels of them); channels = 0 reads the header only.
struct Target {
  int channels = 0;
  bool as_float = false;
  void* pixels = nullptr;
};
using ChooseTarget = std::function<Target(const Header&)>;

// no_module: the file needs OpenImageIO and its module cannot be loaded (the message says why).
enum class Status { ok, open_failed, read_failed, no_writer, write_failed, no_module };

struct Outcome {
  Status status = Status::ok;
  std::string message;  // the decoder's or encoder's own words, possibly empty
};

// Opens `path`, calls choose(header) (which may throw to refuse the file before anything is
// allocated) and reads what it asks for. Samples are the file's: never premultiplied by the
// reader, never linearised.
Outcome read(const std::filesystem::path& path, const ChooseTarget& choose);

struct WriteSpec {
  int width = 0, height = 0, channels = 0;
  Sample sample = Sample::u8;  // what the file holds: u8, u16, half or f32
  Sample pixels = Sample::u8;  // what `data` holds (rows top-down): u8, u16 or f32
  int alpha_channel = -1;      // the channel that is alpha, if any
  // OpenImageIO's attributes, in the order they are set: strings (the colour space, compression,
  // text the format keeps) and integers (oiio:UnassociatedAlpha, tiff:half).
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<std::pair<std::string, int>> int_attributes;
};

// Writes `data` to `path`, the format chosen by the extension.
Outcome write(const std::filesystem::path& path, const WriteSpec& spec, const void* data);

}  // namespace lightshop::lightfield::codec
