LtColor main(LtVec2 currentPixel) {
  LtVec3 a = LtVec3(1);
  LtVec3 b = a + currentPixel; //~ error[E0303]@16: operator `+` cannot be applied to `LtVec3` and `LtVec2` //~ note: the vectors have different sizes; use a swizzle such as `.xyz` to match them
  LtBool c = a && true; //~ error[E0303]@16: operator `&&` cannot be applied //~ note: use `any(...)` or `all(...)` on vectors of booleans
  LtFloat f = 1.0 % 2.0; //~ error[E0303]@19: operator `%` cannot be applied to `LtFloat` and `LtFloat`
  LtInt i = 1;
  i += 0.5; //~ error[E0303]@5: operator `+=` cannot be applied to `LtInt` and `LtFloat`
  LtBool n = !f; //~ error[E0303]@14: unary `!` cannot be applied to `LtFloat`
  return LtVec4(b, f);
}
