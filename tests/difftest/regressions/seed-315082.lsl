// expect: mismatch — found by the long run (seeds 315082 and 315087, both reduced by lsdiff to
// this): llvmpipe's asin is about 2e-4 off, degrees multiplies that by 57, and main's final sin
// passes the absolute error on whole (0.624 against 0.636). A measure of llvmpipe's asin; the
// generator still lets degrees scale an approximate value that reaches the final sin.
LtColor main(LtVec2 currentPixel) {
  LtColor acc = LtVec4(1);
  {
        LtFloat v4 = (degrees(asin((asin((0.75))))));
        acc += LtVec4((v4));
      }
  return sin(acc);
}
