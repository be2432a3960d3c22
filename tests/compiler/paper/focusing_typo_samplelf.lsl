// scene: focus_scene.toml
// The focusing loop as the paper prints it, with `SampleLF` for `LiSampleLF`.
uniform LtFloat stepSizeX = 0.25;
uniform LtFloat stepSizeY = 0.25;

LtColor main(LtVec2 currentPixel)
{
  LtColor col = LtVec4(0, 0, 0, 0);
  LtFloat i;
  LtFloat j;
  LtInt count = 0;
  for (i = -1; i < 1; i += stepSizeX) {
    for (j = -1; j < 1; j += stepSizeY) {
      col += SampleLF(0, LiGetRay(0, currentPixel, LtVec2(i, j))); //~ error[E0201]@14: unknown function `SampleLF` //~ note: did you mean `LiSampleLF`?
      count++;
    }
  }
  return col / count;
}
