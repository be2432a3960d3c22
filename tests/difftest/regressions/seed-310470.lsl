// expect: mismatch — found by the long run (seeds 310441, 310470 and 310475, reduced by lsdiff to
// this and the like): faceforward is discontinuous where dot(Nref, I) = 0, and at pixel (5, 6) a
// camera ray (rounded differently on llvmpipe and in the interpreter) meets Nref at almost a
// right angle, so the two take different sides. The generator now gives faceforward exact I and
// Nref (docs/debugging.md).
uniform LtVec3 u1 = LtVec3(-6.0);
LtColor main(LtVec2 currentPixel) {
  LtColor acc = LtVec4(1);
  {
      LtRay v20 = LiGetRay(1, LtVec2(1), LtVec2(1)), v21 = v20;
      v21.dir = (faceforward(LtVec3(1), (LiGetRay(0, currentPixel, ((LtVec2(1) - LtVec2(1))))).dir, (u1)));
      acc += LtVec4(v21.dir, 1.0);
    }
  return (acc);
}
