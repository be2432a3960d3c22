// Seed 314211 of the differential tests' long run, reduced by lsdiff from 88 lines: in
// `g0 /= mix(g0, f1(...), 0.25)`, f1 writes g0 (through f0). The reference interpreter read g0
// for mix's first argument before the call, Mesa's GLSL compiler made the call first. The order of
// an expression's operands is not fixed (docs/language.md, "Evaluation order"): this is E0320.
LtVec3 g0 = LtVec3(1.0, 3.25, 1.0);
LtFloat f0() {
  g0 = LtVec3(1); //~ note@3: `f1` writes `g0` (through `f0`)
  return 1.0;
}
LtVec3 f1(LtVec2 p0, LtVec4 p1) {
  f0();
  return LtVec3(1);
}
LtColor main(LtVec2 currentPixel) {
  LtColor acc = LtVec4(1);
  g0 /= (mix((g0), f1(LtVec2(1), LtVec4(1)), 0.25)); //~ error[E0320]@20: the call to `f1` writes `g0`, which another operand of the same expression reads, in an order the language does not fix //~ note@14: `g0` is read here //~ note: evaluate the call in a statement of its own first
  acc += LtVec4((g0), 1.0);
  return (acc);
}
