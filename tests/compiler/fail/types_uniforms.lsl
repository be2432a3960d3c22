uniform LtRay start; //~ error[E0318]@9: a uniform must be a scalar, vector or matrix
uniform LtFloat weights[4]; //~ error[E0318]@9: not `LtFloat[4]`
LtColor main(LtVec2 currentPixel) {
  return LtVec4(start.pos, weights[0]);
}
