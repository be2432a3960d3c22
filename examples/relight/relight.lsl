// §7.1: relighting as a weighted sum of light fields lit differently. Light is additive, so in
// linear premultiplied colour the sum of the two lightings, each scaled and tinted, is the scene
// under both lights; the weights are uniforms (`--set keyWeight=0.3`), and their metadata says how
// a window offers them (sliders for the weights, colour pickers for the tints).
uniform LtFloat keyWeight = 1.0 [[float min = 0, float max = 2, float step = 0.01, string label = "Key light"]];
uniform LtVec3 keyColor = LtVec3(1, 1, 1) [[string widget = "color", string label = "Key colour"]];
uniform LtFloat specularWeight = 1.0 [[float min = 0, float max = 2, float step = 0.01, string label = "Highlight"]];
uniform LtVec3 specularColor = LtVec3(1, 1, 1) [[string widget = "color", string label = "Highlight colour"]];

LtColor main(LtVec2 currentPixel)
{
  LtRay ray = LiGetRay(0, currentPixel, LtVec2(0, 0));
  LtColor key = LiSampleLF(keyLit, ray);
  LtColor spec = LiSampleLF(specular, ray);
  LtColor col = key * LtVec4(keyColor * keyWeight, 1);
  // the specular light adds colour but no coverage
  col += LtVec4(spec.rgb * specularColor * specularWeight, 0);
  return col;
}
