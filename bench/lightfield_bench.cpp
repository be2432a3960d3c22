// Light-field data benchmark: load throughput of a packed .lsf against the same light field as a
// PNG folder (ratio measured in the same run), pack time, and peak memory against the raw size.
// Prints figures; asserts nothing (docs/architecture.md, "Testing"). Results: docs/performance.md.
//
//   lightfield_bench [SRC] [--format stanford|hci|quilt|grid] [--repeat N] [--no-bc]
// SRC defaults to the Stanford knights in LIGHTSHOP_DATA or ../shared/data.

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/lightfield/synth.h"

namespace fs = std::filesystem;
namespace lf = lightshop::lightfield;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Reads every byte so mapped pages are really faulted in (what an upload does).
std::uint64_t touch(std::span<const std::byte> bytes) {
  std::uint64_t sum = 0;
  const std::size_t step = 64;
  for (std::size_t i = 0; i < bytes.size(); i += step) sum += static_cast<std::uint8_t>(bytes[i]);
  return sum;
}

// Drops one file's pages from the page cache (our own file only): a cold read from the disk.
void evict(const fs::path& p) {
  int fd = ::open(p.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fdatasync(fd);
  ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED);
  ::close(fd);
}

void evict_folder(const fs::path& dir) {
  for (auto& e : fs::directory_iterator(dir)) evict(e.path());
}

// Runs `f` in a child process and returns its peak resident set (MiB) and wall time (s).
std::pair<double, double> in_child(const std::function<void()>& f) {
  double t0 = now();
  pid_t pid = ::fork();
  if (pid == 0) {
    try {
      f();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      ::_exit(1);
    }
    ::_exit(0);
  }
  int status = 0;
  struct rusage ru{};
  ::wait4(pid, &status, 0, &ru);
  return {static_cast<double>(ru.ru_maxrss) / 1024.0, now() - t0};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string src, format;
  int repeat = 5;
  bool bc = true;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--format" && i + 1 < argc) format = argv[++i];
    else if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--no-bc") bc = false;
    else src = a;
  }
  if (src.empty()) {
    const char* env = std::getenv("LIGHTSHOP_DATA");
    fs::path data = env && *env ? fs::path(env) : fs::path(LIGHTSHOP_SOURCE_DIR) / ".." / "shared" / "data";
    src = (data / "stanford-lego-knights-17x17-256").string();
    format = "stanford";
  }
  try {
    fs::path tmp = fs::temp_directory_path() / ("lightfield-bench-" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    lf::LoadOptions lo;
    lo.format = format;
    lf::LightField field;
    if (fs::exists(src)) {
      field = lf::load(src, lo);
    } else {
      std::printf("source %s not found: using `synth toy` 17x17 of 256x256\n", src.c_str());
      lf::SynthOptions so;
      so.cols = so.rows = 17;
      so.width = so.height = 256;
      so.samples = 1;
      field = lf::synthesize("toy", so).converted(lf::Encoding::rgba8);
      src = "synth toy";
    }
    const double raw_mib = static_cast<double>(field.payload().size()) / (1 << 20);
    std::printf("light field: %s, %dx%d views of %dx%d, %s, raw %.1f MiB\n", src.c_str(), field.cols(),
                field.rows(), field.width(), field.height(), lf::to_string(field.encoding()), raw_mib);

    fs::path folder = tmp / "png", lsf = tmp / "lf.lsf", bc1 = tmp / "lf_bc1.lsf", bc3 = tmp / "lf_bc3.lsf";
    double t0 = now();
    lf::save_folder(field, folder);
    double png_write = now() - t0;
    t0 = now();
    lf::save_lsf(field, lsf, lf::Encoding::rgba8);
    double pack_rgba8 = now() - t0;
    std::printf("write PNG folder: %.2f s; pack rgba8 .lsf: %.3f s (%.0f MB/s)\n", png_write, pack_rgba8,
                field.payload().size() / pack_rgba8 / 1e6);
    if (bc) {
      t0 = now();
      lf::save_lsf(field, bc1, lf::Encoding::bc1);
      double pack_bc1 = now() - t0;
      t0 = now();
      lf::save_lsf(field, bc3, lf::Encoding::bc3);
      double pack_bc3 = now() - t0;
      t0 = now();
      lf::save_lsf(field, bc1, lf::Encoding::bc1, {}, {}, true);
      double pack_bc1_fast = now() - t0;
      std::printf("pack bc1 .lsf: %.2f s; pack bc3 .lsf: %.2f s (libsquish cluster fit); bc1 --fast (range fit): %.2f s\n",
                  pack_bc1, pack_bc3, pack_bc1_fast);
    }

    const double mb = static_cast<double>(field.payload().size()) / 1e6;
    std::vector<double> lsf_warm, lsf_cold, png_warm, png_cold;
    for (int i = 0; i < repeat; ++i) {
      t0 = now();
      { lf::LightField l = lf::load_lsf(lsf); volatile auto s = touch(l.payload()); (void)s; }
      lsf_warm.push_back(now() - t0);
      evict(lsf);
      t0 = now();
      { lf::LightField l = lf::load_lsf(lsf); volatile auto s = touch(l.payload()); (void)s; }
      lsf_cold.push_back(now() - t0);
      t0 = now();
      { lf::LightField l = lf::load_folder(folder); volatile auto s = touch(l.payload()); (void)s; }
      png_warm.push_back(now() - t0);
      evict_folder(folder);
      t0 = now();
      { lf::LightField l = lf::load_folder(folder); volatile auto s = touch(l.payload()); (void)s; }
      png_cold.push_back(now() - t0);
    }
    double lw = median(lsf_warm), lc = median(lsf_cold), pw = median(png_warm), pc = median(png_cold);
    std::printf("load .lsf (read into memory + read every page), page cache warm: %.4f s = %.0f MB/s\n", lw, mb / lw);
    std::printf("load .lsf, file evicted from the page cache:          %.4f s = %.0f MB/s\n", lc, mb / lc);
    std::printf("load PNG folder (2 decode threads), warm:             %.3f s = %.0f MB/s\n", pw, mb / pw);
    std::printf("load PNG folder, evicted:                             %.3f s = %.0f MB/s\n", pc, mb / pc);
    std::printf("ratio .lsf / PNG folder: %.0fx warm, %.0fx evicted (medians of %d)\n", pw / lw, pc / lc, repeat);
    {
      // Plain sequential read of the same file as the disk's reference speed.
      evict(lsf);
      t0 = now();
      std::FILE* f = std::fopen(lsf.c_str(), "rb");
      std::vector<char> buf(1 << 20);
      std::size_t total = 0, n;
      while (f && (n = std::fread(buf.data(), 1, buf.size(), f)) > 0) total += n;
      if (f) std::fclose(f);
      double t = now() - t0;
      std::printf("reference: fread of the evicted .lsf: %.0f MB/s\n", total / t / 1e6);
    }

    field = lf::LightField();  // so the children inherit no copy of the data
    auto [rss_base, t_base] = in_child([] {});
    auto [rss_lsf, t_lsf] = in_child([&] {
      lf::LightField l = lf::load_lsf(lsf);
      volatile auto s = touch(l.payload());
      (void)s;
    });
    auto [rss_png, t_png] = in_child([&] {
      lf::LightField l = lf::load_folder(folder);
      volatile auto s = touch(l.payload());
      (void)s;
    });
    (void)t_base;
    (void)t_lsf;
    (void)t_png;
    std::printf("peak RSS of a child process that loads and reads everything: base %.1f MiB\n", rss_base);
    std::printf("  load .lsf: %.1f MiB = base + %.2f x raw (mapped pages)\n", rss_lsf, (rss_lsf - rss_base) / raw_mib);
    std::printf("  load PNG folder: %.1f MiB = base + %.2f x raw\n", rss_png, (rss_png - rss_base) / raw_mib);
    fs::remove_all(tmp);
  } catch (const lf::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return e.exit_code();
  }
  return 0;
}
