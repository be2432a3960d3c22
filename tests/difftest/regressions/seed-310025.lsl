// expect: mismatch — found by the long run (seed 310025), reduced by lsdiff from 45 lines: asin of
// a light-field sample's alpha, then degrees. The alpha is 1 in the interpreter and 8-bit
// filtering below 1 on llvmpipe; near 1 asin multiplies the difference without bound (12 of 64
// pixels, 0.340 against 0.352). The generator now keeps asin within ±0.875 (docs/debugging.md).
LtVec4 g0 = LtVec4(1);
LtColor main(LtVec2 currentPixel) {
  LtColor acc = LtVec4(1);
  g0[2] = (LiSampleLF(0, (LiGetRay(0, currentPixel, LtVec2(1))))).a;
  g0 -= asin((g0));
  g0 = (degrees(((g0))));
  acc += (g0);
  return (acc);
}
