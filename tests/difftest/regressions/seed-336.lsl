// expect: mismatch — llvmpipe's asin(0.5) and pow(4.75, x) are less exact than the reference's
// (about 2e-4 in x): pow's slope (3.5 here) and four sums amplify it to 0.003 before sin. A
// generator limitation (an approximate exponent): the generator now gives pow exact exponents
// only, and this program stays as a measure of llvmpipe's asin and pow.
// reduced by lsdiff from seed 336 (35 lines, 300 candidates tried): 8 of 64 pixels differ; first: pixel (0, 0) from the lower-left: llvmpipe (-0.756802, 0.374094, -0.756802, -0.756802), interpreter (-0.756802, 0.371346, -0.756802, -0.756802)
uniform LtVec4 u0 = LtVec4(1);
LtVec3 g0 = LtVec3(1);
LtFloat f0(LtBool p0) ;
LtColor main(LtVec2 currentPixel) {
  LtColor acc = LtVec4(0.0);
  for (LtInt i1 = 0; i1 < 4; i1++) {
    g0.yx = asin(clamp(currentPixel, -1.0, 1.0));
    LtMat4 v2 = LtMat4(1);
    v2[0] = (LtVec4(1.0, pow((((LtVec3(4.75f, 1.0, 1.0)))), (g0))));
    acc += LtVec4(v2[0].xyz, 1.0);
  }
  ;
  (acc);
  return sin(acc);
}
