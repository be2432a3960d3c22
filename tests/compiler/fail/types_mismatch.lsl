LtColor main(LtVec2 currentPixel) {
  LtVec3 v = currentPixel; //~ error[E0300]@14: cannot initialise `v` with this value: expected `LtVec3`, found `LtVec2`
  LtInt i = 1.5; //~ error[E0300]@13: expected `LtInt`, found `LtFloat`
  LtFloat f = 1.0;
  f = LtVec2(1); //~ error[E0300]@7: expected `LtFloat`, found `LtVec2`
  LtBool b = (f > 0.0) ? 1.0 : currentPixel; //~ error[E0300]@14: the branches of `?:` have different types
  LtFloat k[2];
  LtFloat x = k[f]; //~ error[E0300]@17: an index must be an `LtInt`
  return LtVec4(v, LtFloat(i) + x);
}
