// Seed 303930 reduced further by hand (docs/debugging.md, "When the driver crashes"): two nested
// calls of the scalar form of `max`, each with a scalar argument, crashed llvmpipe.
LtColor main(LtVec2 currentPixel) {
  return LtVec4(max(max(LtVec2(-5.0, -5.0), currentPixel.x), -1.0), 1.0, 1.0);
}
