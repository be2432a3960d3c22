// The paper's compositing: a over b, in the order the program writes. Right from the front,
// where card a is nearer; wrong from behind (`--camera back`), where card b is nearer and should
// hide a. Only the light fields' depth can order them per pixel (docs/depth.md).
LtColor main(LtVec2 currentPixel)
{
  LtRay ray = LiGetRay(front, currentPixel, LtVec2(0, 0));
  return LiOver(LiSampleLF(a, ray), LiSampleLF(b, ray));
}
