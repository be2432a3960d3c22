LtFloat main(LtVec2 currentPixel) { //~ error[E0314]@9: `main` must be declared as `LtColor main(LtVec2 currentPixel)` //~ note: it is run once per output pixel; `currentPixel` is in pixels from the lower-left corner
  return 1.0;
}
