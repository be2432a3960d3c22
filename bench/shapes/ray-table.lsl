// A ray table: the seated figure seen through the glass ball (a 4D table of refracted rays made
// by `lsfield warp`), tinted where the ball bends the ray, directly elsewhere, refocused through
// the lensSide × lensSide grid of lens cells.
uniform LtInt lensSide = 4;
uniform LtColor tint = LtVec4(1, 0.5, 0.5, 1);

LtColor main(LtVec2 currentPixel)
{
  LtColor sum = LtVec4(0, 0, 0, 0);
  for (LtInt j = 0; j < lensSide; j++) {
    for (LtInt i = 0; i < lensSide; i++) {
      LtVec2 lens = (LtVec2(i, j) + 0.5) / LtFloat(lensSide) * 2.0 - 1.0;
      LtRay ray = LiGetRay(0, currentPixel, lens);
      LtRay bent = LiWarpRayLookup(glassBall, ray);
      if (bent.dir != 0) {
        sum += LiSampleLF(statue, bent) * tint;
      } else {
        sum += LiSampleLF(statue, ray);
      }
    }
  }
  return sum / LtFloat(lensSide * lensSide);
}
