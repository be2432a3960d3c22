LtColor main(LtVec2 currentPixel) {
  LtVec3 a = LtVec3(1, 2); //~ error[E0307]@14: `LtVec3` needs 3 components, found 2
  LtVec2 b = LtVec2(1, 2, 3); //~ error[E0307]@14: too many arguments for `LtVec2`
  LtRay r = LtRay(LtVec3(0)); //~ error[E0307]@13: `LtRay(pos, dir)` takes 2 arguments
  LtFloat k[3] = LtFloat[3](1, 2); //~ error[E0307]@18: `LtFloat[3]` needs 3 elements, found 2
  return LtVec4(a, b.x + r.pos.x + k[0]);
}
