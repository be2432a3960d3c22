// Compositing by depth: the nearer of a and b at each pixel, by the depth each light field
// carries (LiOverByDepth, the per-pixel sort). Right from every camera, where crossing.lsl's
// program order is wrong from behind (docs/depth.md).
LtColor main(LtVec2 currentPixel)
{
  LtRay ray = LiGetRay(front, currentPixel, LtVec2(0, 0));
  return LiOverByDepth(LiSampleLF(a, ray), LiSampleDepth(a, ray), LiSampleLF(b, ray), LiSampleDepth(b, ray));
}
