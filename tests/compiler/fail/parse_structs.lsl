// Malformed struct declarations: one message each, and no second one where the struct is used.
struct { LtFloat a; }; //~ error[E0100]@8: expected the struct's name after `struct`, found `{`
struct A { LtFloat }; //~ error[E0100]@20: expected the field's name, found `}`
struct B { LtFloat b; } //~ error[E0100]@24: expected `;` after the struct's `}`, found keyword `struct`
struct C { 3; LtFloat c; }; //~ error[E0100]@12: expected a field such as `LtFloat weight;`, found number `3`
struct D LtFloat d; //~ error[E0100]@10: expected `{` to open the struct's fields, found type `LtFloat`
LtColor main(LtVec2 p)
{
  C c = C(1.0);
  A a;
  return LtVec4(c.c);
}
