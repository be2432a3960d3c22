LtFloat half(LtFloat x) { //~ note@9: the return type is declared here
  return LtVec2(x); //~ error[E0311]@10: returning `LtVec2` from a function that returns `LtFloat`
}
void nothing() {
  return 1.0; //~ error[E0311]@10: this function returns `LtVoid`
}
LtFloat sometimes(LtFloat x) { //~ note@9: declared to return `LtFloat` here
  if (x > 0.0) {
    return x;
  }
} //~ error[E0312]@1: function `sometimes` can reach its end without returning a value
LtFloat bare(LtFloat x) {
  return; //~ error[E0311]@3: this function must return a value of type `LtFloat`
}
LtColor main(LtVec2 currentPixel) {
  LtFloat v = nothing(); //~ error[E0317]@15: this call returns no value
  return LtVec4(half(1.0) + sometimes(1.0) + bare(1.0) + v);
}
