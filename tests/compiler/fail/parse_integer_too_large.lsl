LtColor main(LtVec2 currentPixel) {
  LtInt big = 3000000000; //~ error[E0103]@15: does not fit in 32 bits
  return LtVec4(LtFloat(big));
}
