// expect: mismatch — found by the long run (seed 210238): a matrix doubled 16 times in nested
// loops (v7 = v7 + v7) escapes the generator's ±64 bound, so llvmpipe's 8-bit texture-filter
// weights (within tolerance in one sample) come out 65536 times larger before sin. The generator
// now scales every value stored in a matrix variable to within 1, the bound its reads assume, so
// it no longer writes such programs (seed 210238 agrees); this file keeps the measure.
// reduced by lsdiff from seed 210238 (74 lines, 400 candidates tried): 16 of 64 pixels differ; first: pixel (0, 5) from the lower-left: llvmpipe (0.980542, 0.210366, 0.921129, 0.909297), interpreter (0.978979, 0.299097, 0.951742, 0.909297)
LtColor main(LtVec2 currentPixel) {
  LtColor acc = LtVec4(1);
  LtMat4 v7 = LtMat4(1);
  {
    v7 = outerProduct((LiSampleLF(cards, (LiGetRay(0, currentPixel, LtVec2(1))))), LtVec4(1));
    for (LtInt i12 = 0; i12 < 4; i12++) for (LtInt i14 = 0; i14 < 4; ++i14) v7 = ((v7 + v7));
  }
  acc += LtVec4(v7[0].xyz, 1.0);
  return sin(acc);
}
