// Two spheres, one nearer the cameras than the focus plane and one farther, over a smooth pattern
// on the plane z = -1: every view sees them in another place.
LtFloat hit_sphere(LtRay r, LtVec3 c, LtFloat radius)
{
  LtVec3 o = r.pos - c;
  LtFloat b = dot(o, r.dir);
  LtFloat d = b * b - (dot(o, o) - radius * radius);
  if (d < 0.0) {
    return -1.0;
  }
  return -b - sqrt(d);
}

LtColor main(LtVec2 p)
{
  LtRay r = LiGetRay(0, p, LtVec2(0, 0));
  LtFloat near = hit_sphere(r, LtVec3(-0.2, 0.05, 0.5), 0.18);
  LtFloat far = hit_sphere(r, LtVec3(0.3, -0.1, -0.5), 0.3);
  if (near > 0.0) {
    LtVec3 n = normalize(r.pos + near * r.dir - LtVec3(-0.2, 0.05, 0.5));
    return LtVec4(0.9, 0.3 + 0.3 * n.y, 0.2, 1);
  }
  if (far > 0.0) {
    LtVec3 n = normalize(r.pos + far * r.dir - LtVec3(0.3, -0.1, -0.5));
    return LtVec4(0.2, 0.4 + 0.3 * n.x, 0.9, 1);
  }
  LtFloat t = (-1.0 - r.pos.z) / r.dir.z;
  LtVec3 h = r.pos + t * r.dir;
  return LtVec4(0.5 + 0.3 * sin(h.x * 6.0), 0.5 + 0.3 * cos(h.y * 5.0), 0.5, 1);
}
