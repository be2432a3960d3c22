LtFloat twice(LtFloat x) { return 2.0 * x; } //~ note: previous definition here
LtFloat twice(LtFloat y) { return y + y; } //~ error[E0204]: function `twice` is already defined
LtColor main(LtVec2 currentPixel) {
  LtFloat a = 1.0; //~ note: previous declaration here
  LtFloat a = 2.0; //~ error[E0204]: `a` is already declared in this scope
  {
    LtFloat a = 3.0;
  }
  return LtVec4(twice(a));
}
