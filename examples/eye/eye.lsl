// The light field as a human eye sees it: the eye's wavefront aberration, from an aberrometer's
// Zernike coefficients (µm, OSA/ANSI single index j, over a pupil `pupil` mm wide), bends each
// ray leaving the eye through the pupil by the wavefront's slope there (lightshop/eye.lsl).
// The scene's camera is the eye; its focal distance is what the eye is accommodated to.
import "lightshop/eye.lsl";

uniform LtFloat pupil = 6.0 [[float min = 1, float max = 8, string label = "Pupil (mm)"]];
uniform LtFloat c3 = 0.0 [[float min = -2, float max = 2, string label = "Oblique astigmatism Z(2,-2)"]];
uniform LtFloat c4 = 0.0 [[float min = -5, float max = 5, string label = "Defocus Z(2,0)"]];
uniform LtFloat c5 = 0.0 [[float min = -2, float max = 2, string label = "Astigmatism Z(2,2)"]];
uniform LtFloat c6 = 0.0 [[float min = -1, float max = 1, string label = "Trefoil Z(3,-3)"]];
uniform LtFloat c7 = 0.0 [[float min = -1, float max = 1, string label = "Vertical coma Z(3,-1)"]];
uniform LtFloat c8 = 0.0 [[float min = -1, float max = 1, string label = "Horizontal coma Z(3,1)"]];
uniform LtFloat c9 = 0.0 [[float min = -1, float max = 1, string label = "Trefoil Z(3,3)"]];
uniform LtFloat c12 = 0.0 [[float min = -1, float max = 1, string label = "Spherical aberration Z(4,0)"]];
uniform LtInt samples = 8 [[int min = 1, int max = 16, string label = "Pupil samples per axis"]];

LtColor main(LtVec2 currentPixel)
{
  Eye patient = lsEye(pupil, LtVec4(0.0, 0.0, 0.0, c3), LtVec4(c4, c5, c6, c7), LtVec4(c8, c9, 0.0, 0.0),
                      LtVec3(c12, 0.0, 0.0));
  return lsEyeView(cards, eye, currentPixel, patient, samples);
}
