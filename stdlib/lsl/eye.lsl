//! An eye: the light field seen through a human optical system, from the eye's wavefront
//! aberration as a Shack–Hartmann aberrometer reports it — Zernike coefficients in the OSA/ANSI
//! single-index ordering (ANSI Z80.28; Thibos et al., "Standards for reporting the optical
//! aberrations of eyes", 2002) over a pupil of a given diameter.
//!
//! **Model.** The camera is the eye: its lens is the pupil (the disc inscribed in the lens square,
//! so lens sample `(a, b)` with a² + b² ≤ 1 is the normalised pupil point), and its
//! `focal_distance` is the distance the eye is accommodated to, where an aberration-free eye
//! sees sharply. An aberration W(x, y) bends the ray that leaves the eye through pupil point
//! (x, y) by the wavefront's slope: rays are normal to the wavefront, so the ray's direction,
//! written with a unit component along the camera's axis, gains the transverse part
//! −(∂W/∂x, ∂W/∂y) — in radians, W in µm and x, y in mm giving µm/mm = mrad, so the factor
//! 10⁻³. This is the paraxial (small-angle) ray aberration of the wavefront, exact for the
//! direction's transverse slope.
//!
//! **Units and signs.** Coefficients `c_j` in µm, the pupil diameter in mm; Z_j are the
//! orthonormal OSA/ANSI polynomials over the unit disc (Z₄ = √3(2ρ² − 1)). Pupil coordinates
//! follow the standard: origin at the pupil centre, y up, z along the line of sight out of the
//! eye toward the scene, x = y × z, which is the camera's −right (the examiner's right, facing
//! the eye). W is the wavefront of the light leaving the eye, positive where it leads: positive
//! defocus c₄ is myopia, an eye with too much power, which focuses nearer than it is
//! accommodated.
//!
//! **Defocus and dioptres.** W = c₄·√3(2ρ² − 1) with ρ = r_p/R (R the pupil radius in mm) has
//! slope ∂W/∂x = 4√3·c₄·x/R², so a ray at x mm from the centre is bent by −x·ΔD mrad toward the
//! axis with ΔD = 4√3·c₄/R² dioptres (µm/mm² = 1/m): exactly the change of a thin lens's power,
//! 1/f' = 1/f + ΔD (metres). With the scene in metres and the camera's lens the pupil's size
//! (`lens_width = lens_height` = diameter/1000), defocus c₄ renders as the camera focused at
//! f'; with another scale, 1/f' = 1/f + ΔD·(R/1000)/(lens_width/2) in scene units
//! (`lsEyeEquivalentFocus`). Only terms j = 0 … 14 (radial orders 0 to 4: piston, tilt, defocus,
//! astigmatism, coma, trefoil, spherical aberration, secondary astigmatism, quadrafoil) are
//! modelled; piston (j = 0) moves no ray.

import "focus.lsl";

/// An eye: the pupil diameter in mm and the Zernike coefficients c₀ … c₁₄ of its wavefront
/// aberration in µm (OSA/ANSI single index j; `lsEye` builds one from vectors).
struct Eye {
  LtFloat pupilDiameter;
  LtFloat zernike[15];
};

/// An eye of pupil diameter `pupilDiameter` (mm) and coefficients `c0_3` = (c₀, c₁, c₂, c₃),
/// `c4_7` = (c₄ … c₇), `c8_11` = (c₈ … c₁₁), `c12_14` = (c₁₂, c₁₃, c₁₄) in µm: vectors, so that
/// uniforms can carry an aberrometer's report.
Eye lsEye(LtFloat pupilDiameter, LtVec4 c0_3, LtVec4 c4_7, LtVec4 c8_11, LtVec3 c12_14)
{
  return Eye(pupilDiameter, LtFloat[15](c0_3.x, c0_3.y, c0_3.z, c0_3.w, c4_7.x, c4_7.y, c4_7.z, c4_7.w, c8_11.x,
                                        c8_11.y, c8_11.z, c8_11.w, c12_14.x, c12_14.y, c12_14.z));
}

/// The OSA/ANSI Zernike polynomial Z_j (j = 0 … 14; 0 otherwise) at the pupil point `rho` (unit
/// disc, OSA x and y).
LtFloat lsZernike(LtInt j, LtVec2 rho)
{
  LtFloat x = rho.x;
  LtFloat y = rho.y;
  LtFloat r2 = x * x + y * y;
  if (j == 0) return 1.0;
  if (j == 1) return 2.0 * y;
  if (j == 2) return 2.0 * x;
  if (j == 3) return 2.4494897 * 2.0 * x * y;
  if (j == 4) return 1.7320508 * (2.0 * r2 - 1.0);
  if (j == 5) return 2.4494897 * (x * x - y * y);
  if (j == 6) return 2.8284271 * (3.0 * x * x * y - y * y * y);
  if (j == 7) return 2.8284271 * (3.0 * r2 - 2.0) * y;
  if (j == 8) return 2.8284271 * (3.0 * r2 - 2.0) * x;
  if (j == 9) return 2.8284271 * (x * x * x - 3.0 * x * y * y);
  if (j == 10) return 3.1622777 * 4.0 * (x * x * x * y - x * y * y * y);
  if (j == 11) return 3.1622777 * (4.0 * r2 - 3.0) * 2.0 * x * y;
  if (j == 12) return 2.2360680 * (6.0 * r2 * r2 - 6.0 * r2 + 1.0);
  if (j == 13) return 3.1622777 * (4.0 * r2 - 3.0) * (x * x - y * y);
  if (j == 14) return 3.1622777 * (x * x * x * x - 6.0 * x * x * y * y + y * y * y * y);
  return 0.0;
}

/// The gradient (∂Z_j/∂ρx, ∂Z_j/∂ρy) of `lsZernike(j, rho)`, worked out term by term.
LtVec2 lsZernikeGradient(LtInt j, LtVec2 rho)
{
  LtFloat x = rho.x;
  LtFloat y = rho.y;
  LtFloat r2 = x * x + y * y;
  if (j == 1) return LtVec2(0.0, 2.0);
  if (j == 2) return LtVec2(2.0, 0.0);
  if (j == 3) return 2.4494897 * LtVec2(2.0 * y, 2.0 * x);
  if (j == 4) return 1.7320508 * LtVec2(4.0 * x, 4.0 * y);
  if (j == 5) return 2.4494897 * LtVec2(2.0 * x, -2.0 * y);
  if (j == 6) return 2.8284271 * LtVec2(6.0 * x * y, 3.0 * x * x - 3.0 * y * y);
  if (j == 7) return 2.8284271 * LtVec2(6.0 * x * y, 3.0 * x * x + 9.0 * y * y - 2.0);
  if (j == 8) return 2.8284271 * LtVec2(9.0 * x * x + 3.0 * y * y - 2.0, 6.0 * x * y);
  if (j == 9) return 2.8284271 * LtVec2(3.0 * x * x - 3.0 * y * y, -6.0 * x * y);
  if (j == 10) return 3.1622777 * LtVec2(12.0 * x * x * y - 4.0 * y * y * y, 4.0 * x * x * x - 12.0 * x * y * y);
  if (j == 11)
      return 3.1622777 * LtVec2(24.0 * x * x * y + 8.0 * y * y * y - 6.0 * y, 8.0 * x * x * x + 24.0 * x * y * y - 6.0 * x);
  if (j == 12) return 2.2360680 * (24.0 * r2 - 12.0) * LtVec2(x, y);
  if (j == 13) return 3.1622777 * LtVec2(16.0 * x * x * x - 6.0 * x, 6.0 * y - 16.0 * y * y * y);
  if (j == 14) return 3.1622777 * LtVec2(4.0 * x * x * x - 12.0 * x * y * y, 4.0 * y * y * y - 12.0 * x * x * y);
  return LtVec2(0.0, 0.0);
}

/// The wavefront aberration W of `eye` at the normalised pupil point `rho` (OSA x, y), in µm.
LtFloat lsWavefront(Eye eye, LtVec2 rho)
{
  LtFloat w = 0.0;
  for (LtInt j = 0; j < 15; j += 1) w += eye.zernike[j] * lsZernike(j, rho);
  return w;
}

/// The wavefront's slope (∂W/∂x, ∂W/∂y) at the normalised pupil point `rho`, with x and y in
/// mm: µm/mm, which is mrad.
LtVec2 lsWavefrontSlope(Eye eye, LtVec2 rho)
{
  LtVec2 g = LtVec2(0.0, 0.0);
  for (LtInt j = 1; j < 15; j += 1) {
    if (eye.zernike[j] != 0.0) g += eye.zernike[j] * lsZernikeGradient(j, rho);
  }
  return g / (0.5 * eye.pupilDiameter);
}

/// The eye's power error from defocus alone: ΔD = 4√3·c₄/R² dioptres for c₄ in µm and the
/// pupil radius R = `pupilDiameter`/2 in mm (positive: myopia).
LtFloat lsDefocusDioptres(LtFloat c4, LtFloat pupilDiameter)
{
  LtFloat r = 0.5 * pupilDiameter;
  return 4.0 * 1.7320508 * c4 / (r * r);
}

/// The focal distance, in scene units, at which a thin lens of half-width `lensHalfWidth` (scene
/// units) focused at `focalDistance` sees what an eye of pupil `pupilDiameter` (mm) with defocus
/// `c4` (µm) sees accommodated there: 1/f' = 1/f + ΔD·(R/1000)/lensHalfWidth (a scene in metres
/// with the lens as large as the pupil: 1/f' = 1/f + ΔD).
LtFloat lsEyeEquivalentFocus(LtFloat focalDistance, LtFloat c4, LtFloat pupilDiameter, LtFloat lensHalfWidth)
{
  LtFloat r = 0.5 * pupilDiameter;
  return 1.0 / (1.0 / focalDistance + lsDefocusDioptres(c4, pupilDiameter) * (r / 1000.0) / lensHalfWidth);
}

/// The eye's ray warp: `ray`, leaving the eye through the lens point of lens sample `lensSample`
/// (the normalised pupil point in the camera's right/up axes, inside the unit disc), bent by the
/// wavefront slope there (the model above). `frame` gives the camera's axes (`lsLensFrame`).
/// With every coefficient 0 it is `ray`, renormalised.
LtRay lsEyeWarp(LtRay ray, LensFrame frame, LtVec2 lensSample, Eye eye)
{
  // OSA x is the camera's -right: the pupil seen from the scene, as the standard's examiner does.
  LtVec2 slope = lsWavefrontSlope(eye, LtVec2(-lensSample.x, lensSample.y)) * 0.001;
  LtVec3 right = length(frame.right) > 0.0 ? normalize(frame.right) : LtVec3(0.0, 0.0, 0.0);
  LtVec3 up = length(frame.up) > 0.0 ? normalize(frame.up) : LtVec3(0.0, 0.0, 0.0);
  LtVec3 dir = ray.dir / dot(ray.dir, frame.axis);
  // -(slope.x · x̂ + slope.y · ŷ) with x̂ = -right, ŷ = up.
  return LtRay(ray.pos, normalize(dir + slope.x * right - slope.y * up));
}

/// The ray that leaves eye `eye`, which camera `camera` stands for, through lens sample
/// `lensSample` for pixel `pixel`: the camera's thin-lens ray (`LiGetRay`) bent by `lsEyeWarp`.
LtRay lsEyeRay(LtInt camera, LtVec2 pixel, LtVec2 lensSample, Eye eye)
{
  return lsEyeWarp(LiGetRay(camera, pixel, lensSample), lsLensFrame(camera, pixel), lensSample, eye);
}

/// Light field `lightField` as eye `eye` sees it through camera `camera` at pixel `pixel`: the
/// mean of the eye's rays (`lsEyeWarp`) over the pupil, sampled at the centres of an
/// `samples`×`samples` grid over the lens square that lie in the unit disc.
LtColor lsEyeView(LtInt lightField, LtInt camera, LtVec2 pixel, Eye eye, LtInt samples)
{
  LensFrame frame = lsLensFrame(camera, pixel);
  LtColor sum = LtVec4(0.0, 0.0, 0.0, 0.0);
  LtFloat count = 0.0;
  LtFloat step = 2.0 / LtFloat(max(samples, 1));
  for (LtInt i = 0; i < samples; i += 1) {
    for (LtInt j = 0; j < samples; j += 1) {
      LtVec2 s = LtVec2(-1.0 + (LtFloat(i) + 0.5) * step, -1.0 + (LtFloat(j) + 0.5) * step);
      if (dot(s, s) <= 1.0) {
        sum += LiSampleLF(lightField, lsEyeWarp(LiGetRay(camera, pixel, s), frame, s, eye));
        count += 1.0;
      }
    }
  }
  return count > 0.0 ? sum / count : LiSampleLF(lightField, LiGetRay(camera, pixel, LtVec2(0.0, 0.0)));
}
