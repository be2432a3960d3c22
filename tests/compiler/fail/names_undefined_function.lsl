// A prototype is accepted, but a call needs the function's definition.
LtFloat helper(LtFloat x); //~ note@9: declared here, without a body
LtFloat unused(LtFloat x);
LtColor main(LtVec2 currentPixel) {
  return LtVec4(helper(currentPixel.x)); //~ error[E0201]@17: function `helper` is declared but never defined
}
