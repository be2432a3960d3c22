// Design metadata `[[ ... ]]`: only on uniforms, entries `TYPE NAME = VALUE`, strings on one line.
uniform LtFloat a = 1.0 [[ float min = 0, float max = 2 ]];
uniform LtFloat b = 1.0 [[ min = 0 ]]; //~ error[E0100]@32: expected the metadata name after `min`
uniform LtFloat c = 1.0 [[ float min 0 ]]; //~ error[E0100]@38: expected `=` and a value after `min`
uniform LtFloat d = 1.0 [[ float min = LtVec2(0) ]]; //~ error[E0100]@40: expected a number, a string or `true`/`false` as the value of `min`
uniform LtFloat e = 1.0 [[ float min = 0 ; //~ error[E0100]@42: expected `]]` to close the metadata
const LtFloat f = 1.0 [[ float min = 0 ]]; //~ error[E0319]@23: design metadata `[[ ... ]]` belongs on `uniform` declarations only
uniform LtFloat g = 1.0 [[ string label = "unterminated ]]; //~ error[E0006]@43: unterminated string
LtFloat h = "text"; //~ error[E0100]@13: expected an expression, found string "text"

LtColor main(LtVec2 currentPixel) {
  LtFloat local = 1.0 [[ float max = 1 ]]; //~ error[E0319]@23: design metadata `[[ ... ]]` belongs on `uniform` declarations only
  return LtVec4(a + local);
}
