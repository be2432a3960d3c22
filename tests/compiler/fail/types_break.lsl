LtColor main(LtVec2 currentPixel) {
  break; //~ error[E0315]@3: `break` outside a loop
  if (currentPixel.x > 1.0) {
    continue; //~ error[E0315]@5: `continue` outside a loop
  }
  return LtVec4(0);
}
