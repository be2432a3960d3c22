// Errors in several statements: each one reported, nothing more.
LtColor main(LtVec2 currentPixel) {
  LtFloat a = ; //~ error[E0100]@15: expected an expression, found `;`
  LtFloat b = (1.0 + ; //~ error[E0100]@22: expected an expression
  LtFloat c = 3.0;
  if (c > 1.0 { //~ error[E0100]@15: expected `)` to close the condition
    c = 2.0;
  }
  return LtVec4(c);
}
