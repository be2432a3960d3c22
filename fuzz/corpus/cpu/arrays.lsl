LtFloat f(inout LtVec4 a[64], LtInt i) { a[i] = LtVec4(LtFloat(i)); return a[i].x; }
LtColor main(LtVec2 p) {
  LtVec4 a[64];
  LtFloat s = 0.0;
  for (LtInt i = 0; i < 64; ++i) s += f(a, i);
  LtMat4 m = LtMat4(p.x);
  return m * a[63] / s;
}
