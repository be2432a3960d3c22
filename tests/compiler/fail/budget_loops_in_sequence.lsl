// Loops one after another (docs/language.md): once every call is inlined, at most 12 loops with
// no loop inside may run outside every loop. `blur` has two, called seven times by main: 14. The
// error is at the first loop past the limit, the 13th, in the seventh call; the calls inside the
// loop at the end count none (they are inside a loop), and neither does the loop holding them.
uniform LtInt taps = 3;

LtFloat blur(LtFloat x) {
  for (LtInt i = 0; i < taps; ++i) x = x * 0.5 + 0.25; //~ error[E0501]@3: this program has 14 loops outside any other loop once every call is inlined //~ note: compile time grows by a factor for each loop one after another
  for (LtInt i = 0; i < taps; ++i) x = x * 0.5 - 0.25;
  return x;
}

LtColor main(LtVec2 p) {
  LtFloat x = p.x;
  x = blur(x);
  x = blur(x);
  x = blur(x);
  x = blur(x);
  x = blur(x);
  x = blur(x);
  x = blur(x); //~ note@7: in the function called here
  for (LtInt j = 0; j < taps; ++j) x = blur(blur(x));
  return LtColor(x, x, x, 1.0);
}
