LtColor main(LtVec2 currentPixel) {
  LtFloat unused = 1.0; //~ warning[W0001]@11: variable `unused` is never used
  LtFloat _ignored = 2.0;
  return LtVec4(0);
}
