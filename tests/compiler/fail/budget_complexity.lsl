// The complexity budget (docs/language.md): every call is inlined by the driver, so ten
// samples in `ten`, called ten times by `hundred`, called five times by main, are 500 samples
// once inlined: 500 000 units and more, over the budget of 400 000.
LtColor ten(LtVec2 p, LtFloat k) {
  LtColor c = LtVec4(0, 0, 0, 0);
  c += LiSampleLF(0, LiGetRay(0, p, LtVec2(k, 0.0)));
  c += LiSampleLF(0, LiGetRay(0, p, LtVec2(k, 0.1)));
  c += LiSampleLF(0, LiGetRay(0, p, LtVec2(k, 0.2)));
  c += LiSampleLF(0, LiGetRay(0, p, LtVec2(k, 0.3)));
  c += LiSampleLF(0, LiGetRay(0, p, LtVec2(k, 0.4)));
  c += LiSampleLF(0, LiGetRay(0, p, LtVec2(k, 0.5)));
  c += LiSampleLF(0, LiGetRay(0, p, LtVec2(k, 0.6)));
  c += LiSampleLF(0, LiGetRay(0, p, LtVec2(k, 0.7)));
  c += LiSampleLF(0, LiGetRay(0, p, LtVec2(k, 0.8)));
  c += LiSampleLF(0, LiGetRay(0, p, LtVec2(k, 0.9)));
  return c / 10.0;
}

LtColor hundred(LtVec2 p) {
  return (ten(p, 0.0) + ten(p, 0.1) + ten(p, 0.2) + ten(p, 0.3) + ten(p, 0.4) + ten(p, 0.5) + ten(p, 0.6) +
          ten(p, 0.7) + ten(p, 0.8) + ten(p, 0.9)) / 10.0;
}

LtColor main(LtVec2 p) { //~ error[E0500]@9: this program is too large for a GL driver to compile: about //~ note: each LiSampleLF call counts 1 000
  return (hundred(p) + hundred(p) + hundred(p) + hundred(p) + hundred(p)) / 5.0;
}
