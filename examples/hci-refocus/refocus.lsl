// The paper's focusing loop (§7.2): the colour of a pixel is the light field summed over lens
// samples of a thin-lens camera; the camera's focal distance decides what is sharp.
uniform LtFloat stepSizeX = 0.25;
uniform LtFloat stepSizeY = 0.25;

LtColor main(LtVec2 currentPixel)
{
  LtColor col = LtVec4(0, 0, 0, 0);
  LtFloat count = 0;
  for (LtFloat i = -1; i < 1; i += stepSizeX) {
    for (LtFloat j = -1; j < 1; j += stepSizeY) {
      col += LiSampleLF(antinous, LiGetRay(0, currentPixel, LtVec2(i + stepSizeX / 2, j + stepSizeY / 2)));
      count += 1;
    }
  }
  return col / count;
}
