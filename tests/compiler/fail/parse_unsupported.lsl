// GLSL constructs LightShop leaves out.
layout(std140); //~ error[E0102]@1: `layout` declarations are not part of LightShop
LtColor main(LtVec2 currentPixel) {
  LtInt k = 1;
  switch (k) { } //~ error[E0102]@3: `switch` is not part of LightShop
  LtInt i = 0, j = 1;
  i++, j++; //~ error[E0102]@6: the comma operator
  return LtVec4(LtFloat(i + j));
}
#define TWO 2.0 //~ error[E0102]@1: preprocessor directives are not supported
LtFloat half(LtFloat x) { return x * 0.5; }
