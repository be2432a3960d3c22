uniform LtFloat gain = 1.0;
const LtFloat kHalf = 0.5; //~ note@15: declared here
void bump(out LtFloat x) { x = 1.0; }
LtColor main(LtVec2 currentPixel) {
  gain = 2.0; //~ error[E0304]@3: cannot assign to the uniform `gain`: it is read-only //~ note: uniforms are set from the scene or `--set`; copy it into a local variable to change it
  kHalf += 1.0; //~ error[E0304]@3: the constant `kHalf`
  LtVec3 v = LtVec3(0);
  v.xx = LtVec2(1); //~ error[E0304]@5: cannot assign to the swizzle `xx`: it repeats a component
  bump(1.0); //~ error[E0304]@8: cannot pass as an `out` argument
  LtFloat(1.0) = 2.0; //~ error[E0304]@3: it is not a variable
  return LtVec4(v, gain);
}
