// All in focus: the focusing loop of examples/refocus, with each pixel focused at its own depth.
// The pixel's centre ray finds the depth the light field's depth maps put on it; every lens
// sample then aims at that point, so whatever the pixel sees is sharp, near or far. Where the
// centre ray meets nothing, the camera's own focus applies.
uniform LtFloat stepSizeX = 0.25;
uniform LtFloat stepSizeY = 0.25;

LtColor main(LtVec2 currentPixel)
{
  LtRay centre = LiGetRay(0, currentPixel, LtVec2(0.0));
  LtFloat depth = LiSampleDepth(cards, centre);
  LtVec3 focus = centre.pos + depth * centre.dir;
  LtColor col = LtVec4(0, 0, 0, 0);
  LtFloat count = 0;
  for (LtFloat i = -1; i < 1; i += stepSizeX) {
    for (LtFloat j = -1; j < 1; j += stepSizeY) {
      LtRay ray = LiGetRay(0, currentPixel, LtVec2(i + stepSizeX / 2, j + stepSizeY / 2));
      if (depth < LI_NO_DEPTH) ray = LtRay(ray.pos, normalize(focus - ray.pos));
      col += LiSampleLF(cards, ray);
      count += 1;
    }
  }
  return col / count;
}
