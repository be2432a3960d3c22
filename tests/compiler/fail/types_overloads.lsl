LtFloat scale(LtFloat x, LtFloat s) { return x * s; } //~ note@9: candidate: LtFloat scale(LtFloat x, LtFloat s)
LtFloat pick(LtFloat a) { return a; } //~ note@9: candidate: LtFloat pick(LtFloat a)
LtFloat pick(LtVec2 a) { return a.x; } //~ note@9: candidate: LtFloat pick(LtVec2 a)
LtFloat both(LtFloat a, LtInt b) { return a; } //~ note@9: candidate: LtFloat both(LtFloat a, LtInt b)
LtFloat both(LtInt a, LtFloat b) { return b; } //~ note@9: candidate: LtFloat both(LtInt a, LtFloat b)
LtColor main(LtVec2 currentPixel) {
  LtFloat d = dot(LtVec3(1), currentPixel); //~ error[E0301]@15: no overload of `dot` takes (LtVec3, LtVec2) //~ note: candidate: LtFloat dot(LtFloat x, LtFloat y) //~ note: candidate: LtFloat dot(LtVec2 x, LtVec2 y) //~ note: candidate: LtFloat dot(LtVec3 x, LtVec3 y) //~ note: candidate: LtFloat dot(LtVec4 x, LtVec4 y)
  LtFloat p = pick(LtVec3(1)); //~ error[E0301]@15: no overload of `pick` takes (LtVec3)
  LtFloat q = both(1, 2); //~ error[E0302]@15: is ambiguous
  LtFloat s = scale(1.0); //~ error[E0305]@15: `scale` takes 2 arguments but 1 was given
  LtRay r = LiGetRay(0, currentPixel); //~ error[E0305]@13: `LiGetRay` takes 3 arguments but 2 were given //~ note: candidate: LtRay LiGetRay(LtInt camera, LtVec2 pixel, LtVec2 lensSample)
  return LtVec4(d + p + q + s + r.pos.x);
}
