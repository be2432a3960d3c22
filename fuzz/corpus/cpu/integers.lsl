uniform LtInt k = -1;
const LtInt m = -2147483647 - 1;
LtColor main(LtVec2 p) {
  LtInt a = m / k + m % k + LtInt(p.x) / 0 + (7 >> 40);
  return LtVec4(LtFloat(a), 0.0, 0.0, 1.0);
}
