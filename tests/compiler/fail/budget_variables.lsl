// The scalars one pixel's variables hold at once (docs/language.md, "Limits"): the globals, and
// along the chain of calls that holds most, every parameter and local of each function (an array
// counts every element). 4 000 in the global, 3 × 2 000 in `blur` and 2 × 4 000 in `main`, with
// their parameters, are 18 003, over the limit of 16 384; `small` holds less than `blur`, so the
// chain goes through `blur`.
LtFloat table[4000];

LtFloat small(LtFloat x) {
  LtFloat w[10];
  w[0] = x;
  return w[0];
}

LtFloat blur(LtFloat x) {
  LtVec3 taps[2000];
  taps[0] = LtVec3(x);
  return taps[0].x + table[1];
}

LtColor main(LtVec2 p) { //~ error[E0503]@9: the variables of one pixel hold 18 003 scalars at once //~ note: an array counts every element
  LtVec2 history[4000];
  history[0] = p;
  return LtVec4(small(p.x) + blur(history[0].y)); //~ note@30: in the function called here
}
