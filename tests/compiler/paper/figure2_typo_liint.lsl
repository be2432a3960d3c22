// scene: toy_scene.toml
// Figure 2 with the paper's `LiInt` for `LtInt`.
LtColor main(LtVec2 currentPixel)
{
  LiInt ball = 2; //~ error[E0202]@3: unknown type `LiInt` //~ note: did you mean `LtInt`?
  LtColor col = LtVec4(0, 0, 0, 0);
  LtRay ray = LiGetRay(0, currentPixel, LtVec2(0, 0));
  LtRay warpedRay = LiWarpRayLookup(ball, ray);
  if (warpedRay.dir != 0) {
    LtColor buddha = LiSampleLF(0, warpedRay);
    LtColor flower = LiSampleLF(1, warpedRay);
    col = LiOver(flower, buddha);
    col = col * LtVec4(1, 0.5, 0.5, 1);
  }
  LtColor highlight = LiSampleLF(3, ray);
  col = LiOver(highlight, col);
  return col;
}
