//! Focusing: thin-lens refocus over lens samples, the multi-focal composite and all in focus
//! from a focal stack (the paper, §7.2).
//!
//! Every operator draws its lens samples from a scene camera (`LiGetRay`), so the lens is the
//! camera's (`lens_width`, `lens_height`) and the picture is the camera's. The lens samples are
//! the paper's loop: for a step `s`, the cell centres `-1 + s/2, -1 + 3s/2, …` below 1 on each
//! axis of the lens square [-1,1]² (`s = 0.25` gives 8×8 samples).

/// A camera's lens at one pixel, recovered from the camera's own rays: the lens centre, the
/// pinhole ray's unit direction through the pixel, the lens's half-extents along the camera's
/// right and up (`lens_width/2·r̂`, `lens_height/2·û`; zero for a pinhole camera) and the unit
/// normal of the image plane, pointing into the scene. `lsLensFrame` builds it.
struct LensFrame {
  LtVec3 position;
  LtVec3 pinhole;
  LtVec3 right;
  LtVec3 up;
  LtVec3 axis;
};

/// The lens frame of camera `camera` at pixel `pixel` (three `LiGetRay` calls): computed once
/// per pixel, it serves every lens sample of `lsFocusRay`.
LensFrame lsLensFrame(LtInt camera, LtVec2 pixel)
{
  LtRay centre = LiGetRay(camera, pixel, LtVec2(0.0, 0.0));
  LtVec3 right = LiGetRay(camera, pixel, LtVec2(1.0, 0.0)).pos - centre.pos;
  LtVec3 up = LiGetRay(camera, pixel, LtVec2(0.0, 1.0)).pos - centre.pos;
  // The focal plane is parallel to the image plane, whose normal the lens axes give.
  LtVec3 normal = cross(up, right);
  LtVec3 axis = centre.dir;
  if (length(normal) > 0.0) axis = normalize(normal);
  if (dot(axis, centre.dir) < 0.0) axis = -axis;
  return LensFrame(centre.pos, centre.dir, right, up, axis);
}

/// The thin-lens ray through lens sample `lensSample` (in [-1,1]²) focused at `focalDistance`
/// from the lens, measured along the camera's axis as the scene's `focal_distance` is: the ray
/// from the lens point `L` through the point where the pinhole ray meets that focal plane, unit
/// length. At the camera's own focal distance it is `LiGetRay`'s ray.
LtRay lsFocusRay(LensFrame frame, LtVec2 lensSample, LtFloat focalDistance)
{
  LtVec3 lens = frame.position + lensSample.x * frame.right + lensSample.y * frame.up;
  LtVec3 focus = frame.position + frame.pinhole * (focalDistance / dot(frame.pinhole, frame.axis));
  return LtRay(lens, normalize(focus - lens));
}

/// The paper's focusing loop (§7.2): light field `lightField` summed over the lens samples of
/// camera `camera` at pixel `pixel`, `step.x` and `step.y` apart on the lens square, focused at
/// the camera's `focal_distance`. A step that is not positive gives the pinhole ray's colour.
LtColor lsRefocus(LtInt lightField, LtInt camera, LtVec2 pixel, LtVec2 step)
{
  if (!(step.x > 0.0) || !(step.y > 0.0)) return LiSampleLF(lightField, LiGetRay(camera, pixel, LtVec2(0.0, 0.0)));
  LtColor sum = LtVec4(0.0, 0.0, 0.0, 0.0);
  LtFloat count = 0.0;
  for (LtFloat i = -1.0; i < 1.0; i += step.x) {
    for (LtFloat j = -1.0; j < 1.0; j += step.y) {
      sum += LiSampleLF(lightField, LiGetRay(camera, pixel, LtVec2(i + step.x / 2.0, j + step.y / 2.0)));
      count += 1.0;
    }
  }
  return sum / count;
}

/// `lsRefocus` focused at `focalDistance` (scene units from the lens, along the camera's axis)
/// instead of the camera's `focal_distance`: one camera makes a whole focal stack.
LtColor lsRefocusAt(LtInt lightField, LtInt camera, LtVec2 pixel, LtVec2 step, LtFloat focalDistance)
{
  LensFrame frame = lsLensFrame(camera, pixel);
  if (!(step.x > 0.0) || !(step.y > 0.0)) return LiSampleLF(lightField, lsFocusRay(frame, LtVec2(0.0, 0.0), focalDistance));
  LtColor sum = LtVec4(0.0, 0.0, 0.0, 0.0);
  LtFloat count = 0.0;
  for (LtFloat i = -1.0; i < 1.0; i += step.x) {
    for (LtFloat j = -1.0; j < 1.0; j += step.y) {
      sum += LiSampleLF(lightField, lsFocusRay(frame, LtVec2(i + step.x / 2.0, j + step.y / 2.0), focalDistance));
      count += 1.0;
    }
  }
  return sum / count;
}

/// The multi-focal composite (§7.2): up to four refocused layers, focused at `focus.x`,
/// `focus.y`, `focus.z`, `focus.w`, each multiplied by its matte (`matte.x` … `matte.w`, e.g. a
/// band of the image) and composited front to back with `LiOver`, the first on top. A layer
/// whose focal distance is not positive is left out.
LtColor lsMultifocal(LtInt lightField, LtInt camera, LtVec2 pixel, LtVec2 step, LtVec4 focus, LtVec4 matte)
{
  LtColor col = LtVec4(0.0, 0.0, 0.0, 0.0);
  for (LtInt k = 0; k < 4; k += 1) {
    if (focus[k] > 0.0) col = LiOver(col, lsRefocusAt(lightField, camera, pixel, step, focus[k]) * matte[k]);
  }
  return col;
}

/// The focal distance of slice `slice` of a focal stack of `slices` slices from `nearest` to
/// `farthest`, spaced evenly in dioptres (1/distance), as a lens's depth of field is.
LtFloat lsFocalStackDistance(LtInt slice, LtInt slices, LtFloat nearest, LtFloat farthest)
{
  if (slices < 2) return nearest;
  LtFloat t = LtFloat(slice) / LtFloat(slices - 1);
  return 1.0 / mix(1.0 / nearest, 1.0 / farthest, t);
}

/// All in focus from a focal stack: the stack of `slices` refocused images from `nearest` to
/// `farthest` (`lsFocalStackDistance`), and at each pixel the slice whose lens samples agree
/// best — the least variance of their luminance, where the focal plane passes through what the
/// pixel sees — whose mean it returns. Needs no depth; a surface without texture may pick any
/// slice (they all agree there).
LtColor lsAllInFocus(LtInt lightField, LtInt camera, LtVec2 pixel, LtVec2 step, LtFloat nearest, LtFloat farthest,
                     LtInt slices)
{
  LensFrame frame = lsLensFrame(camera, pixel);
  LtColor best = LiSampleLF(lightField, LiGetRay(camera, pixel, LtVec2(0.0, 0.0)));
  if (!(step.x > 0.0) || !(step.y > 0.0)) return best;
  LtFloat bestVariance = 1e30;
  for (LtInt k = 0; k < slices; k += 1) {
    LtFloat f = lsFocalStackDistance(k, slices, nearest, farthest);
    LtColor sum = LtVec4(0.0, 0.0, 0.0, 0.0);
    LtFloat sumY = 0.0;
    LtFloat sumYY = 0.0;
    LtFloat count = 0.0;
    for (LtFloat i = -1.0; i < 1.0; i += step.x) {
      for (LtFloat j = -1.0; j < 1.0; j += step.y) {
        LtColor c = LiSampleLF(lightField, lsFocusRay(frame, LtVec2(i + step.x / 2.0, j + step.y / 2.0), f));
        LtFloat y = dot(c.rgb, LtVec3(0.2126, 0.7152, 0.0722));
        sum += c;
        sumY += y;
        sumYY += y * y;
        count += 1.0;
      }
    }
    LtFloat mean = sumY / count;
    LtFloat variance = sumYY / count - mean * mean;
    if (variance < bestVariance) {
      bestVariance = variance;
      best = sum / count;
    }
  }
  return best;
}
