// expect: mismatch — found by the long run (seed 303231): llvmpipe's acos is less
// exact than the reference's, and pow(acos(x), 6.0) multiplies that relative error by the
// exponent (6) before sin. A generator limitation (an approximate base under a large exact
// exponent), kept as a measure of llvmpipe's acos and pow.
// reduced by lsdiff from seed 303231 (46 lines, 379 candidates tried): 64 of 64 pixels differ; first: pixel (0, 7) from the lower-left: llvmpipe (-0.975606, 0.909247, 0.0395941, 0.909297), interpreter (-0.975651, 0.910189, 0.036049, 0.909297)
LtColor main(LtVec2 currentPixel) {
  LtColor acc = LtVec4(1);
  LtVec3 v0 = ((LiGetRay(1, LtVec2(1), LtVec2(1))).dir);
  v0 = (pow(((acos((v0)))), (LtVec3(2.75, 6.0, 4.25))));
  const LtRay v10 = LtRay((v0), (v0));
  acc += LtVec4(v10.dir, 1.0);
  return sin(acc);
}
