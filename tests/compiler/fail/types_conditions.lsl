LtColor main(LtVec2 currentPixel) {
  LtFloat x = 1.0;
  if (x) { x = 2.0; } //~ error[E0306]@7: the condition of `if` must be `LtBool`, found `LtFloat`
  while (currentPixel == currentPixel) { break; }
  for (LtInt i = 0; i; i++) { } //~ error[E0306]@21: the condition of `for`
  if (lessThan(currentPixel, LtVec2(1))) { } //~ error[E0306]@7: found `LtBVec2` //~ note: use `any(...)` or `all(...)` to reduce a vector of booleans
  return LtVec4(x);
}
