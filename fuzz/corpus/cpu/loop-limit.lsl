LtColor main(LtVec2 p) {
  LtFloat s = 0.0;
  while (true) { s += 1.0; }
  return LtVec4(s);
}
