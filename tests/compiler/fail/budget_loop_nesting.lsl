// Loops nested (docs/language.md): once every call is inlined, loops nest at most 12 deep. Four
// levels in `inner`, called from the innermost of ten levels in main: 14 deep, reported at the
// outermost loop of the nest.
uniform LtInt n = 2;

LtFloat inner(LtFloat x) {
  for (LtInt a = 0; a < n; ++a)
    for (LtInt b = 0; b < n; ++b)
      for (LtInt c = 0; c < n; ++c)
        for (LtInt d = 0; d < n; ++d) x = x * 0.5 + 0.25;
  return x;
}

LtColor main(LtVec2 p) {
  LtFloat x = p.x;
  for (LtInt i0 = 0; i0 < n; ++i0) //~ error[E0501]@3: this loop nests loops 14 deep once every call is inlined, over the limit of 12 //~ note: for each level of loop nesting
    for (LtInt i1 = 0; i1 < n; ++i1)
      for (LtInt i2 = 0; i2 < n; ++i2)
        for (LtInt i3 = 0; i3 < n; ++i3)
          for (LtInt i4 = 0; i4 < n; ++i4)
            for (LtInt i5 = 0; i5 < n; ++i5)
              for (LtInt i6 = 0; i6 < n; ++i6)
                for (LtInt i7 = 0; i7 < n; ++i7)
                  for (LtInt i8 = 0; i8 < n; ++i8)
                    for (LtInt i9 = 0; i9 < n; ++i9) x = inner(x);
  return LtColor(x, x, x, 1.0);
}
