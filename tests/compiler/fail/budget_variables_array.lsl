// One huge local array is refused by the front end at once (E0503), not by a GL driver that runs
// out of memory after minutes: 65 536 matrices of 16 scalars are 1 048 576 scalars, over the
// limit of 16 384, though the array's length is within E0308's 65 536.
LtColor main(LtVec2 p) { //~ error[E0503]@9: the variables of one pixel hold 1 048 578 scalars at once //~ note: an array counts every element
  LtMat4 a[65536];
  a[1] = LtMat4(p.x);
  return a[1][0];
}
