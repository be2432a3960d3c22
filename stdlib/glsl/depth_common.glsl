//! requires: lf_common
// What LiSampleDepth returns where a ray meets nothing: LI_NO_DEPTH of library.def (GLSL has no
// infinity every driver keeps, so the library's is a large finite value; docs/language.md, "Depth").
const float ls_no_depth = 1.0e30;

// LiSampleDepth on a sphere-plane light field: the cameras ls_lf_sphere blends, each with its
// texels' (depth · e, e) fetched where the ray meets its image plane. A camera's depth is along
// its own axis, so each gives the t where the ray meets the plane at that depth,
// (depth + dot(position - o, forward)) / dot(d, forward), and those are blended with the colour
// weights over the known depths (lightfield::sample_depth does the same on the CPU).
float ls_lf_sphere_depth(sampler2DArray tex, LsLightField lf, LtRay ray, int sampling, int wrap) {
  vec3 o = (lf.worldToLocal * vec4(ray.pos, 1.0)).xyz;
  vec3 d = mat3(lf.worldToLocal) * ray.dir;
  vec3 oc = o - lf.sphere.xyz;
  float a = dot(d, d);
  float b = dot(oc, d);
  float disc = b * b - a * (dot(oc, oc) - lf.sphere.w * lf.sphere.w);
  if (a == 0.0 || disc < 0.0) return ls_no_depth;
  vec3 n = normalize(oc + ((-b - sqrt(disc)) / a) * d);
  float lat = asin(clamp(n.y, -1.0, 1.0));
  float lon = atan(n.x, n.z);
  float n0 = lf.viewsF.x;
  float n1 = lf.viewsF.y;
  float span = lf.wrapsLongitude == 1 ? 6.28318530718 : lf.angles.y * max(n0 - 1.0, 0.0);
  float mid = lf.angles.x + 0.5 * span;
  lon = mid + (lon - mid) - 6.28318530718 * floor((lon - mid) / 6.28318530718 + 0.5);
  vec2 f = vec2(lf.angles.y > 0.0 ? (lon - lf.angles.x) / lf.angles.y : 0.0,
                lf.angles.w > 0.0 ? (lf.angles.z - lat) / lf.angles.w : 0.0);
  float q = sampling == 1 ? 1.0 : 0.0;
  vec2 base = f + vec2(0.5 - 0.5 * q);
  vec2 i0 = floor(base);
  vec2 w = (base - i0) * q;
  vec4 idx = vec4(i0, i0 + vec2(1.0));
  vec4 nn = vec4(n0, n1, n0, n1);
  vec4 last = nn - vec4(1.0);
  bvec4 repeat = bvec4(wrap == 2 || lf.wrapsLongitude == 1, wrap == 2, wrap == 2 || lf.wrapsLongitude == 1, wrap == 2);
  bvec4 border = bvec4(wrap == 0 && lf.wrapsLongitude == 0, wrap == 0, wrap == 0 && lf.wrapsLongitude == 0, wrap == 0);
  vec4 valid = mix(vec4(1.0), step(vec4(0.0), idx) * step(idx, last), border);
  idx = mix(clamp(idx, vec4(0.0), last), idx - nn * floor((idx + vec4(0.5)) / nn), repeat);
  vec4 weights = vec4((1.0 - w.x) * valid.x, w.x * valid.z, (1.0 - w.y) * valid.y, w.y * valid.w);
  float tSum = 0.0;
  float known = 0.0;
  for (int k = 0; k < 4; ++k) {
    float col = (k == 0 || k == 2) ? idx.x : idx.z;
    float row = k < 2 ? idx.y : idx.w;
    float weight = ((k == 0 || k == 2) ? weights.x : weights.y) * (k < 2 ? weights.z : weights.w);
    float lc = lf.angles.x + col * lf.angles.y;
    float pc = lf.angles.z - row * lf.angles.w;
    vec3 out_n = vec3(cos(pc) * sin(lc), sin(pc), cos(pc) * cos(lc));
    vec3 forward = -out_n;
    vec3 right = vec3(cos(lc), 0.0, -sin(lc));
    vec3 up = cross(right, forward);
    float denom = dot(d, forward);
    if (weight == 0.0 || denom == 0.0) continue;
    vec3 x = o + (dot(lf.sphere.xyz - o, forward) / denom) * d - lf.sphere.xyz;
    vec2 st = vec2(dot(x, right) / lf.extent.x + 0.5, 0.5 - dot(x, up) / lf.extent.y);
    vec2 t = textureLod(tex, vec3(st, row * n0 + col), 0.0).xy;
    vec3 position = lf.sphere.xyz + lf.sphere.w * out_n;
    tSum += weight * (t.x + t.y * dot(position - o, forward)) / denom;
    known += weight * t.y;
  }
  return known >= 0.5 ? tSum / known : ls_no_depth;
}
