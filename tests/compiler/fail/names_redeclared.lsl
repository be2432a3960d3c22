LtFloat twice(LtFloat x) { return 2.0 * x; } //~ note@9: previous definition here
LtFloat twice(LtFloat y) { return y + y; } //~ error[E0204]@9: function `twice` is already defined
LtColor main(LtVec2 currentPixel) {
  LtFloat a = 1.0; //~ note@11: previous declaration here
  LtFloat a = 2.0; //~ error[E0204]@11: `a` is already declared in this scope
  {
    LtFloat a = 3.0;
  }
  return LtVec4(twice(a));
}
