//~ error[E0314]@1: the program has no `main` function //~ note: every program needs `LtColor main(LtVec2 currentPixel)`, run once per output pixel
LtColor shade(LtVec2 currentPixel) { return LtVec4(1); }
