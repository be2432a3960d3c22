// Found by the long run (seed 303930), reduced by lsdiff from 91 lines: llvmpipe (Mesa 22.3.6,
// LLVM 15) crashed (SIGSEGV in LLVMBuildExtractValue) compiling the GLSL of `clamp(max(v, u0),
// ...)` below, written with the scalar forms of `max` and `clamp`. The GLSL writer now writes
// scalar arguments of those built-ins as vectors (docs/debugging.md, "When the driver crashes"),
// and the program must render, and agree with the interpreter.
uniform LtFloat u0 = 1.0;
LtColor main(LtVec2 currentPixel) {
  LtColor acc = LtVec4(1);
  {
    LtBVec3 v16 = LtBVec3(true), v17 = isinf((LiGetRay(0, LtVec2(1), clamp(max(LtVec2(-5.0, -2.0), u0), -1.0, 1.0))).dir);
    acc += LtVec4(LtVec3(v17), 0.0);
  }
  return (acc);
}
