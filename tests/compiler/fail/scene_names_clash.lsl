// scene: ../paper/toy_scene.toml
const LtFloat flower = 1.0; //~ error[E0204]@15: `flower` is already the name of an object in the scene
LtColor main(LtVec2 currentPixel) {
  return LtVec4(flower);
}
