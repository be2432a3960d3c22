// A `/*` without `*/` inside a block swallows the closing `}` too: that is the same mistake,
// reported once.
LtColor main(LtVec2 currentPixel) {
  LtFloat x = 1.0;
  //~v error[E0002]@3: unterminated block comment
  /* the rest of the file is this comment
  return LtVec4(x);
}
