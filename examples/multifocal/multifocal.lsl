// The multi-focal composite of §7.2: four refocused layers, each seen through a camera focused
// at another depth and matted to one horizontal band of the image, composited with LiOver.
uniform LtFloat stepSize = 0.25;
uniform LtFloat band = 0.25; // height of each layer's band, as a fraction of the image

// Refocus through camera `cam` by summing lens samples.
LtColor refocus(LtInt cam, LtVec2 pixel)
{
  LtColor sum = LtVec4(0, 0, 0, 0);
  LtFloat n = 0;
  for (LtFloat i = -1; i < 1; i += stepSize) {
    for (LtFloat j = -1; j < 1; j += stepSize) {
      sum += LiSampleLF(cards, LiGetRay(cam, pixel, LtVec2(i + stepSize / 2, j + stepSize / 2)));
      n += 1;
    }
  }
  return sum / n;
}

// A soft matte selecting layer `layer`'s band of the image (layer 0 at the top).
LtFloat matte(LtInt layer, LtVec2 pixel)
{
  LtFloat y = 1.0 - pixel.y / LiResolution().y;
  LtFloat lo = LtFloat(layer) * band;
  return smoothstep(lo - 0.02, lo + 0.02, y) * (1.0 - smoothstep(lo + band - 0.02, lo + band + 0.02, y));
}

LtColor main(LtVec2 currentPixel)
{
  LtColor col = LtVec4(0, 0, 0, 0);
  col = LiOver(col, refocus(near, currentPixel) * matte(0, currentPixel));
  col = LiOver(col, refocus(middle, currentPixel) * matte(1, currentPixel));
  col = LiOver(col, refocus(far, currentPixel) * matte(2, currentPixel));
  col = LiOver(col, refocus(farthest, currentPixel) * matte(3, currentPixel));
  return col;
}
