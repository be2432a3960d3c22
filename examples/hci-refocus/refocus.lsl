// The paper's focusing loop (§7.2, the library's lsRefocus): the colour of a pixel is the light
// field summed over lens samples of a thin-lens camera; the camera's focal distance decides what
// is sharp.
import "lightshop/focus.lsl";

uniform LtFloat stepSizeX = 0.25;
uniform LtFloat stepSizeY = 0.25;

LtColor main(LtVec2 currentPixel)
{
  return lsRefocus(antinous, 0, currentPixel, LtVec2(stepSizeX, stepSizeY));
}
