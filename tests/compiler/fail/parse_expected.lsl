// A missing semicolon is reported once, after the token it should follow.
LtColor main(LtVec2 currentPixel) {
  LtFloat a = 1.0 //~ error[E0100]@18: expected `;` after the declaration
  LtFloat b = 2.0;
  return LtVec4(a + b);
}
