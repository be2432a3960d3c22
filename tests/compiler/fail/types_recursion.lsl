LtFloat even(LtInt n);
LtFloat odd(LtInt n) { return even(n - 1); }
LtFloat even(LtInt n) { return odd(n - 1); } //~ error[E0313]@32: recursion is not allowed: `odd` calls `even` calls `odd` //~ note: GLSL has no recursion; rewrite it as a loop
LtFloat self(LtFloat x) { return self(x); } //~ error[E0313]@34: function `self` calls itself //~ note: GLSL has no recursion; rewrite it as a loop
LtColor main(LtVec2 currentPixel) {
  return LtVec4(odd(3) + self(1.0));
}
