// Integer division and remainder by the language's rule (docs/language.md, "Operators"): through
// ls_div and ls_mod, never a GLSL `/` or `%` on integers that a driver could trap on; folded
// constants as their value; a global whose initialiser divides set at the start of main(), and a
// local constant that divides without GLSL's `const`.
const LtInt kLo = -2147483647 - 1;
const LtInt kFolded = kLo / -1 + 7 % 0;
const LtIVec2 kHalf = LtIVec2(7, 9) / 2;
const LtIVec2 kTwice = kHalf * 2;
uniform LtInt divisor = 3;

LtColor main(LtVec2 currentPixel) {
  const LtIVec2 rest = kTwice % 4;
  LtIVec3 v = LtIVec3(LtInt(currentPixel.x), 3, 4);
  LtInt a[3] = LtInt[3](9, 8, 7);
  LtInt i = 0;
  a[i++] /= divisor;
  v.xy %= LtIVec2(2);
  v /= divisor;
  LtInt q = a[0] / divisor % 2;
  return LtVec4(LtFloat(kFolded), LtFloat(rest.x + v.z + q), LtFloat(kHalf.y), LtFloat(i));
}
