// All in focus: the focusing loop of examples/refocus, with each pixel focused at its own depth.
// The pixel's centre ray finds the depth the light field's depth maps put on it; every lens
// sample then aims at that point, so whatever the pixel sees is sharp, near or far.
//
// The lens samples sit on the light field's views (`views` per axis, the lens as wide as the
// camera plane): each lens ray then meets the camera plane at one view's centre and takes that
// view's colour where it sees the point. Between views, LiSampleLF blends two views at one
// st, which for a surface off the st plane are two different points of it: the far card would
// be as soft as its parallax between neighbouring views (docs/depth.md, "All in focus").
// A lens sample counts only where its view sees the point: its own depth must be the point's
// distance (within 2 %), so an occluder in front (the near card before the middle one) and
// views that look past their data do not mix in. Where the centre ray meets nothing, or no
// view sees the point, the centre ray alone is taken (a lens would blur the cards' edges into
// the empty background).
uniform LtInt views = 16;

LtColor main(LtVec2 currentPixel)
{
  LtRay centre = LiGetRay(0, currentPixel, LtVec2(0.0));
  LtFloat depth = LiSampleDepth(cards, centre);
  if (depth >= LI_NO_DEPTH) return LiSampleLF(cards, centre);
  LtVec3 focus = centre.pos + depth * centre.dir;
  LtColor col = LtVec4(0, 0, 0, 0);
  LtFloat count = 0.0;
  LtFloat step = 2.0 / LtFloat(max(views - 1, 1));
  for (LtInt i = 0; i < views; i += 1) {
    for (LtInt j = 0; j < views; j += 1) {
      LtRay ray = LiGetRay(0, currentPixel, LtVec2(-1.0 + LtFloat(i) * step, -1.0 + LtFloat(j) * step));
      LtRay aimed = LtRay(ray.pos, normalize(focus - ray.pos));
      // A view that sees the point takes part; one that sees something nearer (an occluder) or
      // looks past its data (no depth) does not.
      LtFloat distance = length(focus - ray.pos);
      if (abs(LiSampleDepth(cards, aimed) - distance) < 0.02 * distance) {
        col += LiSampleLF(cards, aimed);
        count += 1.0;
      }
    }
  }
  return count > 0.0 ? col / count : LiSampleLF(cards, centre);
}
