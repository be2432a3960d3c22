#pragma once
// Reading back what a frame's loops did (docs/language.md, "Loops and their limit"): a program
// with loops reports, per pixel, whether each loop finished; a pixel whose loops did not makes the
// frame an error at the loop that stopped it. The report comes one of two ways
// (compiler::LoopStatusOutput): a status per pixel in a second attachment of the runtime's own
// framebuffer, or a storage buffer, for a framebuffer that is not the runtime's.
#include <cstdint>
#include <span>

#include "lightshop/compiler/compiler.h"
#include "lightshop/diagnostics/source.h"
#include "lightshop/runtime/gl.h"

namespace lightshop::runtime {

// What a frame's loops reported: how many pixels stopped, and the first in reading order (the
// top row first, as an image is read) with its status (compiler::decode_loop_status); x and y
// count from the output's lower-left corner, as `--trace`, `--mouse` and `currentPixel` do.
struct LoopStatusReport {
  long long failed = 0;
  int32_t status = 0;
  int x = 0, y = 0;
};

// The attachment form: `status`, read back bottom row first, `width` × `height`.
LoopStatusReport scan_loop_status(std::span<const int32_t> status, int width, int height);

// Returns when no pixel stopped; else throws Error (codes::loop_limit) at the loop that stopped
// the first pixel, saying how many of `pixels` stopped.
void check_loop_status(const LoopStatusReport& report, long long pixels,
                       const compiler::ProgramInterface& interface, const SourceManager& sources);

// Where the runtime's own frames (Renderer::draw) report their loops: the storage buffer where
// the context has one (its store is made only by the pixels that stopped, where the attachment
// costs every pixel a store), else the attachment. The renderer's shaders are GLSL 4.50, so a
// context that runs them has OpenGL 4.3's storage buffers; the attachment remains for GLSL
// handed over with an interface that asks for it, and LIGHTSHOP_LOOP_STATUS=attachment forces it
// (docs/glsl-interface.md, "Loop status"). Another value is an Error.
compiler::LoopStatusOutput own_frame_loop_status(const Gl& gl);

// The storage-buffer form: the block the compiler declares for LoopStatusOutput::StorageBuffer
// (a count, then per status the first pixel's index in reading order), bound at
// compiler::kLoopStatusBinding around one draw. The host's binding there is put back after.
class LoopStatusBuffer {
 public:
  explicit LoopStatusBuffer(const Gl& gl) : gl_(gl) {}
  ~LoopStatusBuffer();
  LoopStatusBuffer(const LoopStatusBuffer&) = delete;
  LoopStatusBuffer& operator=(const LoopStatusBuffer&) = delete;

  // OpenGL 4.3's storage buffers are there (the entry points, and the version).
  static bool supported(const Gl& gl);

  // Before the draw: clears the block for a program of `loops` loops and binds it.
  void bind(int loops);
  // After the draw: waits for it, reads the block for an output `width` pixels wide, and puts
  // the host's binding back.
  LoopStatusReport read(int width, int height);
  // The context is gone and its objects with it: nothing to delete.
  void forget() { buffer_ = 0; }

 private:
  const Gl& gl_;
  unsigned buffer_ = 0;
  int loops_ = 0;
  GLint saved_generic_ = 0, saved_indexed_ = 0;
  GLint64 saved_start_ = 0, saved_size_ = 0;
};

}  // namespace lightshop::runtime
