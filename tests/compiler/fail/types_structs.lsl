// Structs: the rules of their declarations and of their uses.
struct Empty { //~ error[E0321]@8: the struct `Empty` has no fields
};
struct Self {
  Self inner; //~ error[E0321]@3: the struct `Self` cannot hold itself
  //~^ note: an array of the struct
};
struct Pair {
  LtFloat a; //~ note@11: previous declaration here
  LtInt a; //~ error[E0204]@9: the struct `Pair` already has a field `a`
};
struct Wide { //~ error[E0321]@8: the struct `Wide` has 65 fields; the limit is 64
  LtFloat f0;
  LtFloat f1;
  LtFloat f2;
  LtFloat f3;
  LtFloat f4;
  LtFloat f5;
  LtFloat f6;
  LtFloat f7;
  LtFloat f8;
  LtFloat f9;
  LtFloat f10;
  LtFloat f11;
  LtFloat f12;
  LtFloat f13;
  LtFloat f14;
  LtFloat f15;
  LtFloat f16;
  LtFloat f17;
  LtFloat f18;
  LtFloat f19;
  LtFloat f20;
  LtFloat f21;
  LtFloat f22;
  LtFloat f23;
  LtFloat f24;
  LtFloat f25;
  LtFloat f26;
  LtFloat f27;
  LtFloat f28;
  LtFloat f29;
  LtFloat f30;
  LtFloat f31;
  LtFloat f32;
  LtFloat f33;
  LtFloat f34;
  LtFloat f35;
  LtFloat f36;
  LtFloat f37;
  LtFloat f38;
  LtFloat f39;
  LtFloat f40;
  LtFloat f41;
  LtFloat f42;
  LtFloat f43;
  LtFloat f44;
  LtFloat f45;
  LtFloat f46;
  LtFloat f47;
  LtFloat f48;
  LtFloat f49;
  LtFloat f50;
  LtFloat f51;
  LtFloat f52;
  LtFloat f53;
  LtFloat f54;
  LtFloat f55;
  LtFloat f56;
  LtFloat f57;
  LtFloat f58;
  LtFloat f59;
  LtFloat f60;
  LtFloat f61;
  LtFloat f62;
  LtFloat f63;
  LtFloat f64;
};
struct D1 { LtFloat x; };
struct D2 { D1 inner; };
struct D3 { D2 inner; };
struct D4 { D3 inner; };
struct D5 { D4 inner; };
struct D6 { D5 inner; };
struct D7 { D6 inner; };
struct D8 { D7 inner; };
struct D9 { D8 inner; }; //~ error[E0321]@8: the struct `D9` nests structs 9 deep; the limit is 8
struct Layer { //~ note@8: previous declaration here
  LtColor color;
  LtFloat weight;
};
struct Layer { //~ error[E0204]@8: `Layer` is already the name of a type
  LtFloat x;
};
struct Holder {
  Wide w; // refused above: no second message here
};
uniform Layer tint; //~ error[E0318]@9: a uniform must be a scalar, vector or matrix
LtColor main(LtVec2 currentPixel) {
  Layer l = Layer(LtVec4(1.0)); //~ error[E0307]@13: `Layer` takes 2 arguments, one per field, found 1
  //~^ note: its fields are `LtVec4 color`, `LtFloat weight`
  Layer m = Layer(LtVec4(1.0), true); //~ error[E0300]@32: field `weight` of `Layer`: expected `LtFloat`, found `LtBool`
  Layer n = Layer(LtVec4(1.0), 1);
  LtFloat w = n.wieght; //~ error[E0203]@17: `Layer` has no field `wieght`
  //~^ note: did you mean `weight`?
  LtFloat v = n.zzz; //~ error[E0203]@17: `Layer` has no field `zzz`
  //~^ note: its fields are `color`, `weight`
  n.color = 1; //~ error[E0300]@13: expected `LtVec4`, found `LtInt`
  return n.color * w * v + l.color + m.color;
}
