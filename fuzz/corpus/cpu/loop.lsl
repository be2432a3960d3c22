LtColor main(LtVec2 currentPixel) {
  LtFloat sum = 0.0;
  for (LtInt i = 0; i < 4; ++i) {
    sum += 0.25;
    if (sum > 0.6) break;
  }
  LtVec2 uv = currentPixel / LiResolution();
  return LtVec4(uv, sum, 1.0);
}
