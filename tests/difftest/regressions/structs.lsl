// Structs, GL against the interpreter per pixel: constructors with conversions, fields of
// arrays and arrays of structs indexed at run time, copies, inout and out parameters, equality.
struct Layer {
  LtColor color;
  LtFloat weight;
};
struct Stack {
  Layer layers[3];
  LtInt ids[3];
  LtInt count;
};
const Layer kClear = Layer(LtVec4(0.0), 0.0);

Layer scaled(Layer l, LtFloat k)
{
  Layer r = l;
  r.weight = l.weight * k;
  r.color.rgb *= k;
  return r;
}

void push(inout Stack s, Layer l)
{
  s.layers[s.count] = l;
  s.ids[s.count] = s.count * 2 + 1;
  s.count += 1;
}

void split(Layer l, out Layer a, out Layer b)
{
  a = Layer(LtVec4(l.color.rg, 0.0, 1.0), l.weight);
  b = Layer(LtVec4(0.0, 0.0, l.color.b, 1.0), 1);
}

LtColor main(LtVec2 currentPixel)
{
  Stack s = Stack(Layer[3](kClear, kClear, kClear), LtInt[3](0, 0, 0), 0);
  LtVec2 p = currentPixel / 8.0;
  push(s, Layer(LtVec4(p, 0.25, 1.0), 1));
  push(s, scaled(s.layers[0], p.x));
  Layer a;
  Layer b;
  split(s.layers[1], a, b);
  if (p.y > 0.5) push(s, b);
  Stack copy = s;
  copy.layers[0].weight = 3.0;
  LtColor c = LtVec4(0.0);
  for (LtInt i = 0; i < s.count; ++i) {
    c += s.layers[i].color * s.layers[i].weight + LtVec4(LtFloat(s.ids[i]) * 0.125);
  }
  LtFloat flags = (copy != s ? 0.5 : 0.0) + (s.layers[2] == kClear ? 0.25 : 0.0) + (a == a ? 0.125 : 0.0);
  return c * 0.25 + LtVec4(flags);
}
