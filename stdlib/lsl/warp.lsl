//! Ray warps: matrices for `LiWarpRay` and two deformations built from them, twist and bend.
//! A warp moves the rays that sample a light field, so the picture moves the opposite way: a
//! ray moved left sees what lies left of it.

/// The translation by `offset`, as a matrix for `LiWarpRay` (column-major: the last column).
LtMat4 lsTranslate(LtVec3 offset)
{
  return LtMat4(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, offset.x, offset.y, offset.z, 1.0);
}

/// The scaling by `factors` about the origin.
LtMat4 lsScale(LtVec3 factors)
{
  return LtMat4(factors.x, 0.0, 0.0, 0.0, 0.0, factors.y, 0.0, 0.0, 0.0, 0.0, factors.z, 0.0, 0.0, 0.0, 0.0, 1.0);
}

/// The rotation by `angle` radians about the unit axis `axis` through the origin,
/// counter-clockwise looking down the axis (Rodrigues' formula).
LtMat4 lsRotate(LtVec3 axis, LtFloat angle)
{
  LtVec3 k = normalize(axis);
  LtFloat c = cos(angle);
  LtFloat s = sin(angle);
  LtFloat t = 1.0 - c;
  return LtMat4(t * k.x * k.x + c, t * k.x * k.y + s * k.z, t * k.x * k.z - s * k.y, 0.0,
                t * k.x * k.y - s * k.z, t * k.y * k.y + c, t * k.y * k.z + s * k.x, 0.0,
                t * k.x * k.z + s * k.y, t * k.y * k.z - s * k.x, t * k.z * k.z + c, 0.0,
                0.0, 0.0, 0.0, 1.0);
}

/// `m` applied about the point `centre` instead of the origin: translate(centre) · m ·
/// translate(−centre).
LtMat4 lsAbout(LtMat4 m, LtVec3 centre)
{
  return lsTranslate(centre) * m * lsTranslate(-centre);
}

/// The height along the line through `centre` with unit direction `axis` at which `ray` passes
/// closest to that line (the ray's own start where it runs parallel to it).
LtFloat lsAxisHeight(LtRay ray, LtVec3 centre, LtVec3 axis)
{
  LtVec3 k = normalize(axis);
  LtVec3 w = ray.pos - centre;
  LtVec3 d = ray.dir;
  LtFloat a = dot(d, d);
  LtFloat b = dot(d, k);
  LtFloat denom = a - b * b;
  LtFloat t = 0.0;
  if (denom > 1e-8 * a) t = (b * dot(w, k) - dot(d, w)) / denom;
  return dot(w + t * d, k);
}

/// A twist about the line through `centre` along `axis`: each ray is rotated about that line by
/// `rate · h` radians, where `h` is the height along the axis at which the ray passes closest to
/// it (`lsAxisHeight`), so what the light field holds looks turned more the higher it is.
LtRay lsTwist(LtRay ray, LtVec3 centre, LtVec3 axis, LtFloat rate)
{
  LtFloat h = lsAxisHeight(ray, centre, axis);
  return LiWarpRay(lsAbout(lsRotate(axis, rate * h), centre), ray);
}

/// A bend of the line through `centre` along `axis` toward `direction`: each ray is moved by
/// `−rate · h² · direction`, `h` as in `lsTwist`, so the content looks bent into a parabola
/// toward `direction`, untouched at the centre's height.
LtRay lsBend(LtRay ray, LtVec3 centre, LtVec3 axis, LtVec3 direction, LtFloat rate)
{
  LtFloat h = lsAxisHeight(ray, centre, axis);
  return LiWarpRay(lsTranslate(-rate * h * h * direction), ray);
}
