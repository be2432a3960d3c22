// expect: mismatch — found by the long run (seed 314211), reduced by lsdiff from 88 lines:
// `g0 /= mix(g0, f1(...), 0.25)` where f1 writes g0 (through f0). The interpreter reads g0 for
// mix's first argument before the call; Mesa's GLSL compiler makes the call first, then reads g0.
// The language does not yet say in which order an expression's operands are evaluated, and the
// generator does not yet keep a call that writes a global out of an expression that reads it.
LtVec3 g0 = LtVec3(1.0, 3.25, 1.0);
LtFloat f0() {
  g0 = LtVec3(1);
  return 1.0;
}
LtVec3 f1(LtVec2 p0, LtVec4 p1) {
  f0();
  return LtVec3(1);
}
LtColor main(LtVec2 currentPixel) {
  LtColor acc = LtVec4(1);
  g0 /= (mix((g0), f1(LtVec2(1), LtVec4(1)), 0.25));
  acc += LtVec4((g0), 1.0);
  return (acc);
}
