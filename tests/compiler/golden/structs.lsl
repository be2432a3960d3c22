// Structs: a layer with its weight, a stack of layers, passed, returned, compared.
struct Layer {
  LtColor color;
  LtFloat weight;
};
struct Stack {
  Layer layers[2];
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
  s.count += 1;
}

LtColor main(LtVec2 currentPixel)
{
  Stack s = Stack(Layer[2](kClear, kClear), 0);
  push(s, Layer(LtVec4(1.0, 0.0, 0.0, 1.0), 1));
  push(s, scaled(s.layers[0], 0.5));
  LtColor c = LtVec4(0.0);
  for (LtInt i = 0; i < s.count; ++i) {
    c += s.layers[i].color * s.layers[i].weight;
  }
  return s.layers[1] != kClear ? c : LtVec4(0.0);
}
