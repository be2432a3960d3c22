// Refocusing with integer loop bounds from a uniform: the lens points are the centres of a
// lensSide × lensSide grid of cells on the lens, computed from the loop indices.
uniform LtInt lensSide = 4;

LtColor main(LtVec2 currentPixel)
{
  LtColor sum = LtVec4(0, 0, 0, 0);
  for (LtInt j = 0; j < lensSide; j++) {
    for (LtInt i = 0; i < lensSide; i++) {
      LtVec2 lens = (LtVec2(i, j) + 0.5) / LtFloat(lensSide) * 2.0 - 1.0;
      sum += LiSampleLF(cards, LiGetRay(0, currentPixel, lens));
    }
  }
  return sum / LtFloat(lensSide * lensSide);
}
