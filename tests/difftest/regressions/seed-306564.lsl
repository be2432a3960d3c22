// expect: mismatch — found by the long run (seed 306564), reduced by lsdiff from 76 lines in 684
// candidates: acos of a light-field sample. The sample's alpha is 1 in the interpreter and 8-bit
// filtering below 1 on llvmpipe, and near 1 acos multiplies the difference without bound (8 of
// 64 pixels, alpha 0.405221 against 0.399956). Not a difference in meaning: the generator now
// keeps acos within ±0.875 (docs/debugging.md, "What it found").
uniform LtVec4 u1 = LtVec4(1);
LtColor main(LtVec2 currentPixel) {
  LtColor acc = LtVec4(1);
  LtVec4 v5 = (u1);
  {
      v5 = acos((LiSampleLF(cards, LiGetRay(0, currentPixel, LtVec2(1)))));
      LtRay v7 = (LiGetRay(1, LtVec2(1), LtVec2(1))), v8 = LiGetRay(1, LtVec2(1), LtVec2(1));
      v7.pos = tan(((v5).yww));
      acc += LtVec4(v7.dir, v7.pos.x);
    }
  return sin(acc);
}
