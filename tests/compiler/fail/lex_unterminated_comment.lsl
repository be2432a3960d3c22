LtColor main(LtVec2 currentPixel) {
  return LtVec4(0);
}
//~v error[E0002]@1: unterminated block comment
/* this comment never ends
