// scene: ../paper/toy_scene.toml
// Camera rays in loops (docs/glsl-interface.md): which LiGetRay calls get a focal point computed
// once before the loop, and which rays keep a unit direction.
uniform LtFloat aperture = 1.0;

void nudge(inout LtVec2 q) { q.x += 0.5; }

LtColor main(LtVec2 currentPixel)
{
  LtColor col = LtVec4(0);
  LtVec2 moved = currentPixel;
  // Hoisted once for the nest; both samples share the focal point.
  for (LtInt j = 0; j < 3; j++)
    for (LtInt i = 0; i < 3; i++) {
      LtVec2 lens = aperture * LtVec2(i - 1, j - 1) / 2.0;
      col += LiSampleLF(buddha, LiGetRay(camera0, currentPixel, lens));
      col += LiSampleLF(flower, LiGetRay(0, currentPixel, -lens));
      // Stored: hoisted, but the direction stays unit length.
      LtRay r = LiGetRay(0, currentPixel, lens);
      col.a += r.dir.z * 0.0;
    }
  // Not hoisted: the loop moves the pixel (an assignment, then an inout argument).
  for (LtInt k = 0; k < 2; k++) {
    moved.y += 1.0;
    col += LiSampleLF(buddha, LiGetRay(0, moved, LtVec2(0)));
  }
  for (LtInt k = 0; k < 2; k++) {
    nudge(moved);
    col += LiSampleLF(buddha, LiGetRay(0, moved, LtVec2(0)));
  }
  // Not hoisted: the camera is the loop's own variable.
  for (LtInt c = 0; c < 1; c++) col += LiSampleLF(buddha, LiGetRay(c, currentPixel, LtVec2(0)));
  // Outside loops: a sampled ray skips the normalisation.
  col += LiSampleLF(flower, LiGetRay(0, currentPixel, LtVec2(0)));
  return col / 20.0;
}
