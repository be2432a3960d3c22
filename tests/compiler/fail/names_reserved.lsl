LtFloat LiBrightness(LtColor c) { return c.a; } //~ error[E0205]@9: names beginning with `Li`
LtFloat mix(LtFloat a, LtFloat b) { return a + b; } //~ error[E0205]@9: `mix` is a library function //~ note: choose another name for your function
LtColor main(LtVec2 currentPixel) {
  LtFloat gl_Value = 1.0; //~ error[E0205]@11: reserved for the library
  return LtVec4(gl_Value);
}
