// A name no scene declares, checked without a scene: the note says where scene names come from.
LtColor main(LtVec2 currentPixel) {
  return LiSampleLF(knights, LiGetRay(0, currentPixel, LtVec2(0, 0))); //~ error[E0200]@21: unknown name `knights` //~ note: names of cameras and light fields come from a scene, and this program was checked without one
}
