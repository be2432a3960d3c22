#include "loop_status.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "lightshop/runtime/error.h"

namespace lightshop::runtime {

LoopStatusReport scan_loop_status(std::span<const int32_t> status, int width, int height) {
  // Scanned top row first, as the image is written, so the pixel named is the first one a
  // viewer reads (its y counted from the lower left, as --trace and currentPixel count); the
  // count says how widespread the failure is.
  LoopStatusReport report;
  for (int y = 0; y < height; ++y) {
    const int32_t* row = &status[static_cast<size_t>(height - 1 - y) * static_cast<size_t>(width)];
    for (int x = 0; x < width; ++x) {
      if (row[x] == 0) continue;
      if (report.failed++ == 0) {
        report.status = row[x];
        report.x = x;
        report.y = height - 1 - y;
      }
    }
  }
  return report;
}

void check_loop_status(const LoopStatusReport& report, long long pixels,
                       const compiler::ProgramInterface& interface, const SourceManager& sources) {
  if (report.failed == 0) return;
  auto [loop, why] = compiler::decode_loop_status(report.status);
  std::string location = "<program>";
  // GLSL handed over as it is (Renderer::set_program_glsl) has an interface but no LightShop
  // source to point at: the error names the program then.
  if (loop >= 0 && loop < static_cast<int>(interface.loops.size()) &&
      static_cast<size_t>(interface.loops[static_cast<size_t>(loop)].file) < sources.size()) {
    const Span span = interface.loops[static_cast<size_t>(loop)];
    const SourceFile& file = sources.file(span.file);
    const LineColumn at = file.position(span.begin);
    location = file.path() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
  }
  std::string where = " (at " + std::to_string(report.failed) + " of " + std::to_string(pixels) +
                      " pixels; the first at x=" + std::to_string(report.x) +
                      ", y=" + std::to_string(report.y) + " from the lower left); no image was written";
  throw Error(codes::loop_limit, location, compiler::loop_stop_message(why) + where);
}

LoopStatusBuffer::~LoopStatusBuffer() {
  if (buffer_) gl_.DeleteBuffers(1, &buffer_);
}

bool LoopStatusBuffer::supported(const Gl& gl) {
  if (!gl.GenBuffers || !gl.DeleteBuffers || !gl.BindBuffer || !gl.BindBufferBase || !gl.BindBufferRange ||
      !gl.BufferData || !gl.GetBufferSubData || !gl.MemoryBarrier || !gl.GetInteger64i_v || !gl.GetIntegeri_v)
    return false;
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  return major > 4 || (major == 4 && minor >= 3);
}

compiler::LoopStatusOutput own_frame_loop_status(const Gl& gl) {
  const char* forced = std::getenv("LIGHTSHOP_LOOP_STATUS");
  const std::string choice = forced ? forced : "";
  if (choice == "attachment") return compiler::LoopStatusOutput::Attachment;
  if (!choice.empty())
    throw Error(codes::gl,
                "LIGHTSHOP_LOOP_STATUS is \"" + choice + "\": the only value it takes is \"attachment\"", 2);
  return LoopStatusBuffer::supported(gl) ? compiler::LoopStatusOutput::StorageBuffer
                                         : compiler::LoopStatusOutput::Attachment;
}

void LoopStatusBuffer::bind(int loops) {
  loops_ = loops;
  gl_.GetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &saved_generic_);
  gl_.GetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, compiler::kLoopStatusBinding, &saved_indexed_);
  gl_.GetInteger64i_v(GL_SHADER_STORAGE_BUFFER_START, compiler::kLoopStatusBinding, &saved_start_);
  gl_.GetInteger64i_v(GL_SHADER_STORAGE_BUFFER_SIZE, compiler::kLoopStatusBinding, &saved_size_);
  if (!buffer_) gl_.GenBuffers(1, &buffer_);
  // No pixel failed yet; every status's first pixel is past the last.
  std::vector<uint32_t> words(1 + 2 * static_cast<size_t>(loops), std::numeric_limits<uint32_t>::max());
  words[0] = 0;
  gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffer_);
  gl_.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(words.size() * sizeof(uint32_t)),
                 words.data(), GL_DYNAMIC_READ);
  gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, compiler::kLoopStatusBinding, buffer_);
}

LoopStatusReport LoopStatusBuffer::read(int width, int height) {
  std::vector<uint32_t> words(1 + 2 * static_cast<size_t>(loops_));
  gl_.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffer_);
  gl_.GetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(words.size() * sizeof(uint32_t)),
                       words.data());
  // The host's binding back: its range, or its whole buffer.
  const auto indexed = static_cast<GLuint>(saved_indexed_);
  if (indexed != 0 && saved_size_ > 0)
    gl_.BindBufferRange(GL_SHADER_STORAGE_BUFFER, compiler::kLoopStatusBinding, indexed,
                        static_cast<GLintptr>(saved_start_), static_cast<GLsizeiptr>(saved_size_));
  else
    gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, compiler::kLoopStatusBinding, indexed);
  gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, static_cast<GLuint>(saved_generic_));

  LoopStatusReport report;
  report.failed = words[0];
  if (report.failed == 0) return report;
  uint32_t first = std::numeric_limits<uint32_t>::max();
  for (size_t s = 1; s < words.size(); ++s)
    if (words[s] < first) {
      first = words[s];
      report.status = static_cast<int32_t>(s);
    }
  const auto w = static_cast<uint32_t>(std::max(1, width));
  report.x = static_cast<int>(first % w);
  report.y = height - 1 - static_cast<int>(first / w);
  return report;
}

}  // namespace lightshop::runtime
