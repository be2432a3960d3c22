uniform LtInt count = 4;
LtColor main(LtVec2 currentPixel) {
  LtFloat a[count]; //~ error[E0308]@13: an array size must be a constant `LtInt`
  LtFloat b[0]; //~ error[E0308]@13: array size 0 is outside 1..65536
  LtFloat c[4];
  c[4] = 1.0; //~ error[E0309]@5: index 4 is out of range for `LtFloat[4]` (0..3)
  LtVec3 v = LtVec3(0);
  LtFloat y = v[3]; //~ error[E0309]@17: index 3 is out of range for `LtVec3`
  LtFloat f = 1.0;
  LtFloat g = f[0]; //~ error[E0310]@15: cannot index a value of type `LtFloat`
  return LtVec4(c[0] + y + g);
}
