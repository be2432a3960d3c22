// A matrix warp: every lens ray is turned about the view axis (z, through the image's centre) by
// an angle that grows with the pixel's height, a matrix per pixel applied with LiWarpRay.
uniform LtInt lensSide = 4;
uniform LtFloat twist = 0.6;

LtColor main(LtVec2 currentPixel)
{
  LtFloat a = twist * (currentPixel.y / LiResolution().y - 0.5);
  LtFloat c = cos(a);
  LtFloat s = sin(a);
  // column-major, as in GLSL: a rotation about z
  LtMat4 turn = LtMat4(c, s, 0, 0,
                       -s, c, 0, 0,
                       0, 0, 1, 0,
                       0, 0, 0, 1);
  LtColor sum = LtVec4(0, 0, 0, 0);
  for (LtInt j = 0; j < lensSide; j++) {
    for (LtInt i = 0; i < lensSide; i++) {
      LtVec2 lens = (LtVec2(i, j) + 0.5) / LtFloat(lensSide) * 2.0 - 1.0;
      sum += LiSampleLF(cards, LiWarpRay(turn, LiGetRay(0, currentPixel, lens)));
    }
  }
  return sum / LtFloat(lensSide * lensSide);
}
