// Lexical errors: each is reported once, and parsing goes on as if the bad text were absent.
LtColor main(LtVec2 currentPixel) {
  LtFloat a = 1.0; $ //~ error[E0001]@20: unexpected `$`
  LtFloat b = 1e; //~ error[E0003]@15: malformed number `1e`
  LtFloat c = 0x; //~ error[E0003]@15: malformed number `0x`
  LtFloat xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx = 2.0; //~ error[E0004]@11: identifier is 300 characters long
  LtFloat d = 1e99999; //~ error[E0008]@15: float literal `1e99999` is beyond `LtFloat`'s range
  LtFloat e = 1.00000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001; //~ error[E0007]@15: number literal is 265 characters long
  // A name with a non-ASCII character is still one name: one error at each use, none after.
  LtFloat café = 1.0; //~ error[E0001]@14: `café` contains `é`
  LtFloat f = café * 2.0; //~ error[E0001]@18: `café` contains `é`
  // So is a name of letters of another script alone; a symbol between numbers is not a name.
  LtFloat é = 1.0; //~ error[E0001]@11: `é` is not a name
  LtFloat g = é + é; //~ error[E0001]@15: `é` is not a name //~ error[E0001]@19: `é` is not a name
  LtFloat h = 1.0 × 2.0; //~ error[E0001]@19: unexpected non-ASCII character //~ error[E0100]@18: expected `;`
  return LtVec4(a + f + g + h);
}
