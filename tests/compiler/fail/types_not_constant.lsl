LtFloat offset = sin(LiTime()); //~ error[E0316]@18: a global initialiser must be a constant expression //~ note: compute it inside `main` instead, or make the inputs `const`
uniform LtFloat speed = offset; //~ error[E0316]@25: a uniform's default must be a constant expression //~ note: compute it inside `main` instead, or make the inputs `const`
const LtFloat kNone; //~ error[E0316]@15: the constant `kNone` needs a value
// GLSL math glslang cannot evaluate at compile time is not constant (library.def `fold=no`).
const LtFloat kSinh = sinh(1.0); //~ error[E0316]@23: a global initialiser must be a constant expression //~ note: compute it inside `main` instead, or make the inputs `const`
LtMat3 kFlip = transpose(LtMat3(1.0)); //~ error[E0316]@16: a global initialiser must be a constant expression //~ note: compute it inside `main` instead, or make the inputs `const`
LtColor main(LtVec2 currentPixel) {
  const LtFloat local = tanh(0.5) + determinant(inverse(LtMat3(2.0)));  // allowed: read-only, not a constant
  const LtFloat copy = local;  // neither is this one
  return LtVec4(offset + speed + kNone + kSinh + kFlip[0][0] + local + copy);
}
