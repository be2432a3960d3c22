// Each expression below reads or writes a variable that another of its operands writes, in an
// order the language does not fix (docs/language.md, "Evaluation order").
LtFloat g = 1.0;
LtFloat ga[2];
LtFloat setG() {
  g = 2.0; //~ note@3: `viaTwo` writes `g` (through `viaOne`, then `setG`) //~ note@3: `setG` writes `g` //~ note@3: `setG` writes `g`
  return 1.0;
}
LtFloat viaOne() { return setG(); }
LtFloat viaTwo() { return viaOne(); }
LtFloat readG() { return g * 2.0; } //~ note@26: `readG` reads `g` //~ note@26: `readG` reads `g`
LtInt nextIndex() {
  ga[0] = 3.0; //~ note@3: `nextIndex` writes `ga`
  return 1;
}
LtVoid bothOut(out LtFloat a, out LtFloat b) {
  a = 1.0;
  b = 2.0;
}
LtFloat bumped(inout LtFloat a) {
  a += 1.0;
  return a;
}
LtColor main(LtVec2 currentPixel) {
  LtInt i = 0;
  LtFloat x = 1.0;
  LtVec2 v = LtVec2(0.0);
  LtFloat a[3];
  LtFloat y = i++ + i; //~ error[E0320]@15: `i` is written here and read elsewhere in the same expression //~ note@21: `i` is read here //~ note: make the write a statement of its own
  x = x++; //~ error[E0320]@7: `x` is written here and written again elsewhere in the same expression //~ note@3: `x` is written here //~ note: make the write a statement of its own
  v = LtVec2(x++, x); //~ error[E0320]@14: `x` is written here and read elsewhere in the same expression //~ note@19: `x` is read here //~ note: make the write a statement of its own
  a[0] = a[i] + a[i++]; //~ error[E0320]@19: `i` is written here and read elsewhere in the same expression //~ note@12: `i` is read here //~ note: make the write a statement of its own
  y = v.x++ + v.y; //~ error[E0320]@7: `v` is written here and read elsewhere in the same expression //~ note@15: `v` is read here //~ note: make the write a statement of its own
  y = g + viaTwo(); //~ error[E0320]@11: the call to `viaTwo` writes `g`, which another operand of the same expression reads //~ note@7: `g` is read here //~ note: evaluate the call in a statement of its own
  g += setG(); //~ error[E0320]@8: the call to `setG` writes `g`, which another operand of the same expression reads //~ note@3: `g` is read here //~ note: evaluate the call in a statement of its own
  y = ga[nextIndex()]; //~ error[E0320]@10: the call to `nextIndex` writes `ga`, which another operand of the same expression reads //~ note@7: `ga` is read here //~ note: evaluate the call in a statement of its own
  y = setG() + readG(); //~ error[E0320]@7: the call to `setG` writes `g`, which the call to `readG` in another operand of the same expression reads //~ note@16: the call to `readG` is here //~ note: evaluate one of the calls in a statement of its own
  y = (g = 3.0) + readG(); //~ error[E0320]@8: `g` is written here and read by the call to `readG` in another operand of the same expression //~ note@19: the call to `readG` is here //~ note: make the write a statement of its own
  bothOut(x, x); //~ error[E0320]@11: `x` is written here and written again elsewhere in the same expression //~ note@14: `x` is written here //~ note: make the write a statement of its own
  y = bumped(x) + x; //~ error[E0320]@14: `x` is written here and read elsewhere in the same expression //~ note@19: `x` is read here //~ note: make the write a statement of its own
  y = max(x, x++); //~ error[E0320]@14: `x` is written here and read elsewhere in the same expression //~ note@11: `x` is read here //~ note: make the write a statement of its own
  return LtVec4(x + y + g + a[0] + ga[0] + v.x);
}
