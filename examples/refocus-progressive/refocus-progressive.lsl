// The focusing loop of refocus.lsl written one lens sample per frame: LiFrameIndex() picks the
// sample and the frames are averaged (docs/language.md, "Progressive refinement"). The window
// shows the first frame at once and refines it; `lsrender` averages LiFrameCount() frames
// (256 unless `--accumulate N` says otherwise), which gives the 16×16 loop's image.
LtColor main(LtVec2 currentPixel)
{
  LtVec2 lens = LiLensSample(LiFrameIndex(), LiFrameCount());
  return LiSampleLF(cards, LiGetRay(0, currentPixel, lens));
}
