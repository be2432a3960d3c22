#pragma once
// The language server's `lightshop/tracePixel`, done by the reference interpreter
// (runtime::trace_pixel). A library of its own so that the server itself needs no runtime: the
// executable (and the transcript tests) plug it in where the runtime is built.
#include "lightshop/lsp/server.h"

namespace lightshop::lsp {

PixelTracer interpreter_pixel_tracer();

}  // namespace lightshop::lsp
