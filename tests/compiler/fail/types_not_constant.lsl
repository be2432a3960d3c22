LtFloat offset = sin(LiTime()); //~ error[E0316]: a global initialiser must be a constant expression //~ note: compute it inside `main` instead, or make the inputs `const`
uniform LtFloat speed = offset; //~ error[E0316]: a uniform's default must be a constant expression //~ note: compute it inside `main` instead, or make the inputs `const`
const LtFloat kNone; //~ error[E0316]: the constant `kNone` needs a value
LtColor main(LtVec2 currentPixel) {
  return LtVec4(offset + speed + kNone);
}
