//! Compositing helpers: weighted layers and composites ordered by depth. Colours are linear and
//! premultiplied, as everywhere in LightShop; the Porter–Duff operators themselves (`LiOver`, …)
//! and `LiOverByDepth` are built in.

/// A layer: a premultiplied colour and its weight (a blend weight for `lsWeighted`, a matte for
/// `lsOverLayers`).
struct Layer {
  LtColor color;
  LtFloat weight;
};

/// The weighted mean of the first `count` layers (at most 4): Σ wᵢ·cᵢ / Σ wᵢ, transparent black
/// where the weights sum to 0.
LtColor lsWeighted(Layer layers[4], LtInt count)
{
  LtColor sum = LtVec4(0.0, 0.0, 0.0, 0.0);
  LtFloat total = 0.0;
  for (LtInt k = 0; k < min(count, 4); k += 1) {
    sum += layers[k].color * layers[k].weight;
    total += layers[k].weight;
  }
  return total != 0.0 ? sum / total : LtVec4(0.0, 0.0, 0.0, 0.0);
}

/// The first `count` layers (at most 4), each colour multiplied by its weight, composited front
/// to back with `LiOver`: layer 0 on top.
LtColor lsOverLayers(Layer layers[4], LtInt count)
{
  LtColor col = LtVec4(0.0, 0.0, 0.0, 0.0);
  for (LtInt k = 0; k < min(count, 4); k += 1) {
    col = LiOver(col, layers[k].color * layers[k].weight);
  }
  return col;
}

/// Light fields `a` and `b` seen along `ray`, the nearer over the farther by the depth each
/// carries (`LiSampleDepth`, `LiOverByDepth`): the per-pixel sort of light fields whose order
/// changes with the view. Both light fields must have depth (docs/depth.md).
LtColor lsOverByDepth(LtInt a, LtInt b, LtRay ray)
{
  return LiOverByDepth(LiSampleLF(a, ray), LiSampleDepth(a, ray), LiSampleLF(b, ray), LiSampleDepth(b, ray));
}

/// `lsOverByDepth` for three light fields, sorted nearest first per ray.
LtColor lsOverByDepth(LtInt a, LtInt b, LtInt c, LtRay ray)
{
  return LiOverByDepth(LiSampleLF(a, ray), LiSampleDepth(a, ray), LiSampleLF(b, ray), LiSampleDepth(b, ray),
                       LiSampleLF(c, ray), LiSampleDepth(c, ray));
}
