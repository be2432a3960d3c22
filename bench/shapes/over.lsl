// Two light fields composited: the flower over the seated figure at every lens sample, refocused
// through the lensSide × lensSide grid of lens cells.
uniform LtInt lensSide = 4;

LtColor main(LtVec2 currentPixel)
{
  LtColor sum = LtVec4(0, 0, 0, 0);
  for (LtInt j = 0; j < lensSide; j++) {
    for (LtInt i = 0; i < lensSide; i++) {
      LtVec2 lens = (LtVec2(i, j) + 0.5) / LtFloat(lensSide) * 2.0 - 1.0;
      LtRay ray = LiGetRay(0, currentPixel, lens);
      sum += LiOver(LiSampleLF(flower, ray), LiSampleLF(statue, ray));
    }
  }
  return sum / LtFloat(lensSide * lensSide);
}
