// scene: ../paper/toy_scene.toml
LtColor main(LtVec2 currentPixel) {
  LtRay ray = LiGetRay(1, currentPixel, LtVec2(0)); //~ error[E0400]@24: camera id 1 does not exist; the scene has 1 camera //~ note: the scene's cameras: `camera0` = 0
  LtColor a = LiSampleLF(7, ray); //~ error[E0400]@26: light field id 7 does not exist; the scene has 4 light fields //~ note: the scene's light fields: `buddha` = 0, `flower` = 1, `glassBall` = 2, `highlight` = 3
  LtColor b = LiSampleLF(camera0, ray); //~ error[E0401]@26: `camera0` is a camera, but `LiSampleLF` expects a light field
  LtRay c = LiGetRay(buddha, currentPixel, LtVec2(0)); //~ error[E0401]@22: `buddha` is a light field
  LtColor d = LiSampleLF(bhudda, ray); //~ error[E0200]@26: unknown name `bhudda` //~ note: did you mean `buddha`?
  LtColor e = LiSampleLF(-1, c); //~ error[E0400]@26: light field id -1 does not exist //~ note: the scene's light fields: `buddha` = 0, `flower` = 1, `glassBall` = 2, `highlight` = 3
  return a + b + d + e;
}
