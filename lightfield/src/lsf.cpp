#include "lightshop/lightfield/lsf.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>

#include "image_decode.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/io.h"

namespace fs = std::filesystem;

namespace lightshop::lightfield {
namespace {

constexpr unsigned char kMagic[8] = {0x89, 'L', 'S', 'F', '\r', '\n', 0x1A, '\n'};
constexpr std::uint64_t kMaxMetadata = 1 << 20;  // a manifest is a few hundred bytes
constexpr std::size_t kLsfReservedOffset = 88;   // version 1: bytes 88..127 reserved, zero
constexpr std::size_t kLsfDepthFieldsEnd = 104;  // version 2: depth offset and size at 88, 96

// Header fields, little-endian, at fixed offsets (docs/lightfield-format.md).
struct Header {
  std::uint32_t version, header_size;
  std::uint64_t file_size, metadata_offset, metadata_size, payload_offset, payload_size, layer_stride;
  std::uint32_t encoding, width, height, layers, content, flags;
  std::uint64_t depth_offset, depth_size;  // version 2
};

template <typename T>
T get(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // the format is little-endian, as is every target here
  return v;
}
template <typename T>
void put(unsigned char* p, T v) {
  std::memcpy(p, &v, sizeof v);
}

Header decode_header(const unsigned char* b) {
  Header h{};
  h.version = get<std::uint32_t>(b + 8);
  h.header_size = get<std::uint32_t>(b + 12);
  h.file_size = get<std::uint64_t>(b + 16);
  h.metadata_offset = get<std::uint64_t>(b + 24);
  h.metadata_size = get<std::uint64_t>(b + 32);
  h.payload_offset = get<std::uint64_t>(b + 40);
  h.payload_size = get<std::uint64_t>(b + 48);
  h.layer_stride = get<std::uint64_t>(b + 56);
  h.encoding = get<std::uint32_t>(b + 64);
  h.width = get<std::uint32_t>(b + 68);
  h.height = get<std::uint32_t>(b + 72);
  h.layers = get<std::uint32_t>(b + 76);
  h.content = get<std::uint32_t>(b + 80);
  h.flags = get<std::uint32_t>(b + 84);
  h.depth_offset = get<std::uint64_t>(b + 88);
  h.depth_size = get<std::uint64_t>(b + 96);
  return h;
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

bool read_exact(int fd, void* buf, std::size_t n, std::uint64_t offset) {
  auto* p = static_cast<unsigned char*>(buf);
  while (n > 0) {
    ssize_t r = ::pread(fd, p, n, static_cast<off_t>(offset));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
    offset += static_cast<std::uint64_t>(r);
  }
  return true;
}

// Opens, validates the whole header against the file, and parses the metadata. Nothing is
// allocated from a header value before it has been checked against the file's real size.
LsfInfo open_and_validate(const fs::path& path, Fd& fd) {
  const std::string name = path.string();
  auto bad = [&](const char* code, const std::string& m) -> Error {
    return Error(ErrorKind::data, code, name, m);
  };
  // O_NONBLOCK: a FIFO without a writer would block the open; it is refused just below.
  fd.fd = ::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd.fd < 0)
    throw Error(ErrorKind::io, codes::io, name, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.fd, &st) != 0 || !S_ISREG(st.st_mode))
    throw Error(ErrorKind::io, codes::io, name, "not a regular file");
  const auto actual = static_cast<std::uint64_t>(st.st_size);
  unsigned char b[kLsfHeaderSize];
  if (actual < kLsfHeaderSize || !read_exact(fd.fd, b, kLsfHeaderSize, 0)) {
    if (actual >= 8 && read_exact(fd.fd, b, 8, 0) && std::memcmp(b, kMagic, 8) == 0)
      throw bad(codes::lsf_truncated,
                "truncated: " + std::to_string(actual) + " bytes, shorter than the header");
    throw bad(codes::lsf_magic, "not a packed light field (.lsf): too short");
  }
  if (std::memcmp(b, kMagic, 8) != 0)
    throw bad(codes::lsf_magic, "not a packed light field (.lsf): bad magic");
  Header h = decode_header(b);
  if (h.version != kLsfVersionWithoutDepth && h.version != kLsfVersion)
    throw bad(codes::lsf_version,
              "version " + std::to_string(h.version) + " is not supported (this build reads " +
                  std::to_string(kLsfVersionWithoutDepth) + " and " + std::to_string(kLsfVersion) + ")");
  if (h.header_size != kLsfHeaderSize)
    throw bad(codes::lsf_header, "bad header size " + std::to_string(h.header_size));
  if (h.file_size != actual)
    throw bad(codes::lsf_truncated, "the header records " + std::to_string(h.file_size) +
                                        " bytes but the file has " + std::to_string(actual) +
                                        (actual < h.file_size ? " (truncated)" : ""));
  auto fits = [&](std::uint64_t off, std::uint64_t size) { return off <= actual && size <= actual - off; };
  if (h.metadata_offset < kLsfHeaderSize || h.metadata_size > kMaxMetadata ||
      !fits(h.metadata_offset, h.metadata_size))
    throw bad(codes::lsf_truncated, "metadata block outside the file");
  if (h.payload_offset % kLsfPayloadAlignment != 0 || !fits(h.payload_offset, h.payload_size) ||
      h.payload_offset < h.metadata_offset + h.metadata_size)
    throw bad(codes::lsf_truncated, "payload outside the file or misaligned");
  if (h.encoding > static_cast<std::uint32_t>(Encoding::rgba32f))
    throw bad(codes::lsf_header, "unknown encoding " + std::to_string(h.encoding));
  if (h.content > 0xffff || !modes::from_value<Content>(static_cast<int>(h.content)))
    throw bad(codes::lsf_header, "unknown content " + std::to_string(h.content));
  // Version 1 defines no flags and no reserved field, version 2 the depth flag and its two
  // fields: a file that sets more was written by a newer or broken writer whose meaning this
  // reader would silently ignore.
  const bool v2 = h.version == kLsfVersion;
  const std::uint32_t known_flags = v2 ? kLsfFlagDepth : 0;
  if (h.flags & ~known_flags)
    throw bad(codes::lsf_header, "unknown flags " + std::to_string(h.flags) + " (version " +
                                     std::to_string(h.version) +
                                     (v2 ? " defines only 1, depth)" : " defines none)"));
  const bool has_depth = (h.flags & kLsfFlagDepth) != 0;
  if (!has_depth && (h.depth_offset != 0 || h.depth_size != 0) && v2)
    throw bad(codes::lsf_header, "depth fields set without the depth flag");
  for (std::size_t i = v2 ? kLsfDepthFieldsEnd : kLsfReservedOffset; i < kLsfHeaderSize; ++i)
    if (b[i] != 0)
      throw bad(codes::lsf_header, "reserved header byte " + std::to_string(i) + " is " +
                                       std::to_string(b[i]) + ", must be zero");
  if (h.width < 1 || h.height < 1 || h.width > kMaxImageSide || h.height > kMaxImageSide)
    throw bad(codes::lsf_header, "image size " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                                     " outside 1.." + std::to_string(kMaxImageSide));
  if (h.layers < 1 || h.layers > static_cast<std::uint32_t>(kMaxViews))
    throw bad(codes::lsf_header,
              "layer count " + std::to_string(h.layers) + " outside 1.." + std::to_string(kMaxViews));
  auto enc = static_cast<Encoding>(h.encoding);
  std::uint64_t lb = layer_bytes(enc, static_cast<int>(h.width), static_cast<int>(h.height));
  if (h.layer_stride != lb)
    throw bad(codes::lsf_header,
              "layer stride " + std::to_string(h.layer_stride) + ", expected " + std::to_string(lb));
  if (h.payload_size != lb * h.layers)
    throw bad(codes::lsf_truncated, "payload is " + std::to_string(h.payload_size) + " bytes, expected " +
                                        std::to_string(lb * h.layers));
  if (has_depth) {
    const std::uint64_t expected = static_cast<std::uint64_t>(h.width) * h.height * h.layers * 4;
    if (static_cast<int>(h.content) != modes::value(Content::color))
      throw bad(codes::lsf_header, "a ray table cannot carry a depth plane");
    if (h.depth_offset % kLsfPayloadAlignment != 0 || !fits(h.depth_offset, h.depth_size) ||
        h.depth_offset < h.payload_offset + h.payload_size)
      throw bad(codes::lsf_truncated, "depth plane outside the file, misaligned or over the payload");
    if (h.depth_size != expected)
      throw bad(codes::lsf_truncated, "depth plane is " + std::to_string(h.depth_size) + " bytes, expected " +
                                          std::to_string(expected) + " (one float per pixel of every view)");
  }
  std::string meta(h.metadata_size, '\0');
  if (!read_exact(fd.fd, meta.data(), meta.size(), h.metadata_offset))
    throw Error(ErrorKind::io, codes::io, name, "cannot read the metadata");
  LsfInfo info;
  info.manifest = parse_manifest(meta, name + "[metadata]", false);
  const Manifest& m = info.manifest;
  int lpv = m.content == Content::ray_table ? 2 : 1;
  if (static_cast<int>(h.content) != modes::value(m.content))
    throw bad(codes::lsf_header, "header and metadata disagree on the content");
  if (static_cast<std::uint64_t>(m.geometry.view_count()) * lpv != h.layers)
    throw bad(codes::lsf_header, "metadata says " + std::to_string(m.geometry.cols) + "x" +
                                     std::to_string(m.geometry.rows) + " views, the header " +
                                     std::to_string(h.layers) + " layers");
  info.version = h.version;
  info.file_size = h.file_size;
  info.payload_offset = h.payload_offset;
  info.payload_size = h.payload_size;
  info.encoding = enc;
  info.width = static_cast<int>(h.width);
  info.height = static_cast<int>(h.height);
  info.layers = static_cast<int>(h.layers);
  info.has_depth = has_depth;
  info.depth_offset = h.depth_offset;
  info.depth_size = h.depth_size;
  return info;
}

// The payload, read into memory the light field owns. Not mapped: a mapped file that another
// process truncates or rewrites while it is in use turns the next access to a vanished page into
// SIGBUS, in this library or inside a GL driver's upload where no guard could catch it, and a
// rewrite in place changes the pixels under a render. Reading costs one copy from the page cache
// (docs/lightfield-format.md has the figures), and loading is followed by reading everything
// anyway (an upload or a conversion); the file may change or vanish afterwards without effect.
struct Payload {
  void* base = MAP_FAILED;
  std::size_t size = 0;
  ~Payload() {
    if (base != MAP_FAILED) ::munmap(base, size);
  }
};

// The depth plane, read (copied) rather than mapped: a depth map is a quarter of an rgba32f
// payload at most, and its values are checked once here.
std::vector<float> read_depth_plane(int fd, const LsfInfo& info, const std::string& name) {
  std::vector<float> depth(static_cast<std::size_t>(info.depth_size / 4));
  if (!read_exact(fd, depth.data(), static_cast<std::size_t>(info.depth_size), info.depth_offset))
    throw Error(ErrorKind::io, codes::io, name, "cannot read the depth plane");
  return depth;
}

}  // namespace

bool is_lsf_path(const fs::path& path) {
  return path.extension() == ".lsf";
}

LsfInfo read_lsf_info(const fs::path& path) {
  Fd fd;
  return open_and_validate(path, fd);
}

LightField load_lsf(const fs::path& path) {
  Fd fd;
  LsfInfo info = open_and_validate(path, fd);
  auto payload = std::make_shared<Payload>();
  const auto size = static_cast<std::size_t>(info.payload_size);
  payload->size = std::max<std::size_t>(size, 1);
  // Anonymous memory, page-aligned as the payload is in the file (for the GL driver), in huge
  // pages where the system has them: one fault per 4 KiB page made the read 4x slower (85 MB:
  // 120-140 ms, in 2 MiB pages 35 ms; docs/performance.md).
  payload->base = ::mmap(nullptr, payload->size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (payload->base == MAP_FAILED)
    throw Error(ErrorKind::io, codes::limit, path.string(),
                "cannot allocate " + std::to_string(size) + " bytes");
  ::madvise(payload->base, payload->size, MADV_HUGEPAGE);
  auto* bytes = static_cast<std::byte*>(payload->base);
  ::posix_fadvise(fd.fd, static_cast<off_t>(info.payload_offset), static_cast<off_t>(size),
                  POSIX_FADV_SEQUENTIAL);
  // A file cut short since it was validated reads short: an error, never a signal.
  if (!read_exact(fd.fd, bytes, size, info.payload_offset))
    throw Error(
        ErrorKind::data, codes::lsf_truncated, path.string(),
        "truncated or changed while it was read (" + std::to_string(size) + " bytes of payload expected)");
  LightField lf(info.manifest.geometry, info.manifest.content, info.encoding, info.width, info.height,
                payload, {bytes, size});
  if (info.has_depth) lf.set_depth(read_depth_plane(fd.fd, info, path.string()), path.string() + "[depth]");
  return lf;
}

void save_lsf(const LightField& source, const fs::path& path, Encoding encoding, const Manifest& extra,
              const std::function<void(int, int)>& progress, bool fast_bc) {
  check_writable_geometry(source, path);
  LightField converted_storage;
  const LightField* lf = &source;
  if (source.encoding() != encoding) {
    converted_storage = source.converted(encoding, progress, fast_bc);
    lf = &converted_storage;
  }
  Manifest m;
  m.geometry = lf->geometry();
  m.content = lf->content();
  m.source = extra.source;
  // Informational copies of header fields first: top-level TOML keys must precede [source].
  std::string meta = "# informational; the binary header is authoritative\nencoding = \"" +
                     std::string(to_string(encoding)) + "\"\nimage_size = [" + std::to_string(lf->width()) +
                     ", " + std::to_string(lf->height()) + "]\n" + format_manifest(m);
  const std::uint64_t meta_off = kLsfHeaderSize;
  const std::uint64_t payload_off =
      (meta_off + meta.size() + kLsfPayloadAlignment - 1) / kLsfPayloadAlignment * kLsfPayloadAlignment;
  const std::uint64_t payload_size = lf->payload().size();
  const bool depth = source.has_depth();
  const std::uint64_t depth_off =
      (payload_off + payload_size + kLsfPayloadAlignment - 1) / kLsfPayloadAlignment * kLsfPayloadAlignment;
  const std::uint64_t depth_size = depth ? source.depth().size() * sizeof(float) : 0;
  const std::uint64_t file_size = depth ? depth_off + depth_size : payload_off + payload_size;
  unsigned char h[kLsfHeaderSize] = {};
  std::memcpy(h, kMagic, 8);
  put<std::uint32_t>(h + 8, depth ? kLsfVersion : kLsfVersionWithoutDepth);
  put<std::uint32_t>(h + 12, kLsfHeaderSize);
  put<std::uint64_t>(h + 16, file_size);
  put<std::uint64_t>(h + 24, meta_off);
  put<std::uint64_t>(h + 32, meta.size());
  put<std::uint64_t>(h + 40, payload_off);
  put<std::uint64_t>(h + 48, payload_size);
  put<std::uint64_t>(h + 56, lf->layer_bytes());
  put<std::uint32_t>(h + 64, static_cast<std::uint32_t>(encoding));
  put<std::uint32_t>(h + 68, static_cast<std::uint32_t>(lf->width()));
  put<std::uint32_t>(h + 72, static_cast<std::uint32_t>(lf->height()));
  put<std::uint32_t>(h + 76, static_cast<std::uint32_t>(lf->layer_count()));
  put<std::uint32_t>(h + 80, static_cast<std::uint32_t>(modes::value(lf->content())));
  if (depth) {
    put<std::uint32_t>(h + 84, kLsfFlagDepth);
    put<std::uint64_t>(h + 88, depth_off);
    put<std::uint64_t>(h + 96, depth_size);
  }
  write_atomically(path, [&](const fs::path& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f)
      throw Error(ErrorKind::io, codes::io, path.string(),
                  std::string("cannot create: ") + std::strerror(errno));
    // fwrite of nothing is skipped: an empty vector's data() may be null, which fwrite may not take.
    auto put_bytes = [f](const void* data, std::size_t size) {
      return size == 0 || std::fwrite(data, 1, size, f) == size;
    };
    std::vector<unsigned char> pad(static_cast<std::size_t>(payload_off - meta_off - meta.size()), 0);
    bool ok = put_bytes(h, sizeof h) && put_bytes(meta.data(), meta.size()) &&
              put_bytes(pad.data(), pad.size()) && put_bytes(lf->payload().data(), payload_size);
    if (ok && depth) {
      std::vector<unsigned char> gap(static_cast<std::size_t>(depth_off - payload_off - payload_size), 0);
      ok = put_bytes(gap.data(), gap.size()) && put_bytes(source.depth().data(), depth_size);
    }
    ok = (std::fclose(f) == 0) && ok;
    if (!ok)
      throw Error(ErrorKind::io, codes::io, path.string(),
                  std::string("cannot write: ") + std::strerror(errno));
  });
}

}  // namespace lightshop::lightfield
