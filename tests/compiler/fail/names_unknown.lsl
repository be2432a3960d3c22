LtColor main(LtVec2 currentPixel) {
  LtFloat radius = 1.0;
  LtFloat r = raduis * 2.0; //~ error[E0200]@15: unknown name `raduis` //~ note: did you mean `radius`?
  LtFloat t = lenght(currentPixel); //~ error[E0201]@15: unknown function `lenght` //~ note: did you mean `length`?
  LtVek3 v = LtVec3(r); //~ error[E0202]@3: unknown type `LtVek3` //~ note: did you mean `LtVec3`?
  uint u = 1; //~ error[E0202]@3: the GLSL type `uint` is not part of LightShop //~ note: LightShop has LtBool, LtInt, LtFloat, LtVec2-4, LtIVec2-4, LtBVec2-4, LtMat3, LtMat4, LtColor and LtRay
  LtRay ray = LiGetRay(0, currentPixel, LtVec2(0));
  LtVec3 d = ray.direction; //~ error[E0203]@18: `LtRay` has no field `direction` //~ note: did you mean `dir`?
  LtVec3 o = ray.origin; //~ error[E0203]@18: `LtRay` has no field `origin` //~ note: its fields are `pos` and `dir` (both `LtVec3`)
  LtVec2 w = currentPixel.xyz; //~ error[E0203]@27: `LtVec2` has no field or swizzle `xyz` //~ note: swizzles use up to four of `xy` (or `rgba`, `stpq`), not mixed
  LtVec2 m = currentPixel.xg; //~ error[E0203]@27: has no field or swizzle `xg` //~ note: swizzles use up to four of `xy` (or `rgba`, `stpq`), not mixed
  LtFloat f = main; //~ error[E0200]@15: `main` is a function
  return LtVec4(r + t + d.x + w.x + m.x + f + radius + v.x + LtFloat(u));
}
