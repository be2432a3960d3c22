//! requires:
// Light fields (docs/lightfield-format.md, docs/glsl-interface.md "Light fields"). The first block of fields
// is the light field as the scene and its manifest describe it; the second is derived from it by
// the runtime so that a sample needs no divisions:
//   localToWorld = inverse(worldToLocal)
//   uvToView: view column = u * x + z, view row = v * y + w   (fractional, view centres at integers)
//   stToTex:  s' = s * x + z,           t' = t * y + w         (GL texture coordinates in [0, 1])
//   viewsF = vec2(views)
struct LsLightField {
  mat4 worldToLocal;
  vec4 uvRect;
  vec4 stRect;
  vec2 planeZ;
  ivec2 views;
  int sampling;
  int wrap;
  int kind;
  mat4 localToWorld;
  vec4 uvToView;
  vec4 stToTex;
  vec2 viewsF;
  // Sphere-plane light fields (kind 1; docs/lightfield-format.md, "Sphere-plane geometry"):
  vec4 sphere;      // centre xyz, radius
  vec4 angles;      // radians: longitude of column 0, longitude step, latitude of row 0, latitude step
  vec2 extent;      // image rectangle width, height
  int wrapsLongitude;  // 1 when the longitudes close the circle (columns always repeat)
};

// The two-plane coordinates of a world-space ray: xy = fractional view (column, row), zw = texture
// coordinate (s', t'). `ok` is false for rays parallel to the planes.
// `identity`: the scene transform is the identity (a constant when the runtime specialises the
// program, see docs/glsl-interface.md "Specialisation"), which saves the matrix products.
vec4 ls_lf_coords(LsLightField lf, LtRay ray, bool identity, out bool ok) {
  vec3 p = identity ? ray.pos : (lf.worldToLocal * vec4(ray.pos, 1.0)).xyz;
  vec3 d = identity ? ray.dir : mat3(lf.worldToLocal) * ray.dir;
  ok = d.z != 0.0;
  float invDz = ok ? 1.0 / d.z : 0.0;
  vec2 uv = p.xy + ((lf.planeZ.x - p.z) * invDz) * d.xy;
  vec2 st = p.xy + ((lf.planeZ.y - p.z) * invDz) * d.xy;
  return vec4(uv * lf.uvToView.xy + lf.uvToView.zw, st * lf.stToTex.xy + lf.stToTex.zw);
}

// sRGB-encoded premultiplied colour to linear (the exact sRGB curve). Used where the runtime
// stores 8-bit light fields as plain GL_RGBA8 bytes and the texture unit filters the encoded
// values (docs/glsl-interface.md, "Texel formats").
vec4 ls_srgb_decode(vec4 c) {
  vec3 e = clamp(c.rgb, 0.0, 1.0);
  vec3 lo = e * (1.0 / 12.92);
  vec3 hi = pow(e * (1.0 / 1.055) + vec3(0.055 / 1.055), vec3(2.4));
  return vec4(mix(lo, hi, step(vec3(0.04045), e)), c.a);
}

// What a fetch returns, per `decode` (a constant when the runtime specialises the program):
// 0 linear texels as they are, 1 sRGB-encoded texels, 2 square-root-encoded texels (squared).
vec4 ls_lf_texel(vec4 t, int decode) {
  return decode == @DECODE_SRGB@ ? ls_srgb_decode(t) : decode == @DECODE_SQUARE_ROOT@ ? vec4(t.rgb * t.rgb, t.a) : t;
}

// Blends the views around the fractional view index `view` (quadralinear: the 2×2 nearest views,
// each fetched bilinearly in s,t by the texture unit; nearest: the nearest view), applying the wrap
// mode to view indices. The texture's own wrap and filter do the s,t half of the contract.
vec4 ls_lf_blend(sampler2DArray tex, vec2 view, vec2 st, vec2 n, int sampling, int wrap, int decode) {
  // Nearest rounds the index and zeroes the fractions: one code path, no divergent branch.
  float q = sampling == @SAMPLING_QUADRALINEAR@ ? 1.0 : 0.0;
  vec2 base = view + vec2(0.5 - 0.5 * q);
  vec2 i0 = floor(base);
  vec2 f = (base - i0) * q;
  vec4 idx = vec4(i0, i0 + vec2(1.0));  // c0, r0, c1, r1
  vec4 nn = vec4(n, n);
  vec4 last = nn - vec4(1.0);
  // border: a view outside the data is transparent black (its weight is dropped, not renormalised)
  vec4 valid = wrap == @WRAP_BORDER@ ? step(vec4(0.0), idx) * step(idx, last) : vec4(1.0);
  // repeat: positive modulo, with +0.5 so that a rounded division cannot miss an exact multiple
  idx = wrap == @WRAP_REPEAT@ ? idx - nn * floor((idx + vec4(0.5)) / nn) : clamp(idx, vec4(0.0), last);
  float wc0 = (1.0 - f.x) * valid.x;
  float wc1 = f.x * valid.z;
  float wr0 = (1.0 - f.y) * valid.y;
  float wr1 = f.y * valid.w;
  float row0 = idx.y * n.x;
  float row1 = idx.w * n.x;
  vec4 top = ls_lf_texel(texture(tex, vec3(st, row0 + idx.x)), decode) * wc0 +
             ls_lf_texel(texture(tex, vec3(st, row0 + idx.z)), decode) * wc1;
  vec4 bottom = ls_lf_texel(texture(tex, vec3(st, row1 + idx.x)), decode) * wc0 +
                ls_lf_texel(texture(tex, vec3(st, row1 + idx.z)), decode) * wc1;
  return top * wr0 + bottom * wr1;
}

// The same blend on the volume layout (docs/glsl-interface.md, "Texture layouts"): each row of
// views is a run of depth slices [pad, column 0 … column Nu-1, pad] whose pads realise the wrap
// mode at the row's ends, so one trilinear fetch blends two neighbouring columns and a
// quadralinear sample costs two fetches instead of four.
vec4 ls_lf_blend_volume(sampler3D tex, vec2 view, vec2 st, vec2 n, int sampling, int wrap, int decode) {
  float q = sampling == @SAMPLING_QUADRALINEAR@ ? 1.0 : 0.0;
  // Column: wrapped into the padded run; the texture unit interpolates (or, nearest, rounds).
  float c = wrap == @WRAP_REPEAT@ ? view.x - n.x * floor(view.x / n.x) : clamp(view.x, -1.0, n.x);
  // Row: as in ls_lf_blend.
  float rb = view.y + 0.5 - 0.5 * q;
  float r0 = floor(rb);
  float fr = (rb - r0) * q;
  vec2 rows = vec2(r0, r0 + 1.0);
  vec2 valid = wrap == @WRAP_BORDER@ ? step(vec2(0.0), rows) * step(rows, vec2(n.y - 1.0)) : vec2(1.0);
  rows = wrap == @WRAP_REPEAT@ ? rows - n.y * floor((rows + vec2(0.5)) / n.y) : clamp(rows, vec2(0.0), vec2(n.y - 1.0));
  float run = n.x + 2.0;
  vec2 z = (rows * run + vec2(c + 1.5)) / (n.y * run);
  return ls_lf_texel(texture(tex, vec3(st, z.x)), decode) * ((1.0 - fr) * valid.x) +
         ls_lf_texel(texture(tex, vec3(st, z.y)), decode) * (fr * valid.y);
}

// The cameras of a sphere-plane light field that a ray blends: the ray's line enters the camera
// sphere at a point whose longitude and latitude give fractional camera indices, and the 2×2 (or,
// nearest, the one) cameras around it are chosen with the wrap mode (columns always repeat where
// the longitudes close the circle). lightfield::sample and sample_depth choose the same on the CPU.
struct LsSphereCameras {
  bool hit;       // false where the ray's line misses the sphere
  vec3 o;         // the ray in the light field's frame
  vec3 d;
  vec4 idx;       // the cameras' columns and rows: c0, r0, c1, r1
  vec4 weights;   // of column c0, c1, row r0, r1 (zero for one outside the data with the border wrap)
};

LsSphereCameras ls_sphere_cameras(LsLightField lf, LtRay ray, int sampling, int wrap) {
  LsSphereCameras c;
  c.o = (lf.worldToLocal * vec4(ray.pos, 1.0)).xyz;
  c.d = mat3(lf.worldToLocal) * ray.dir;
  c.idx = vec4(0.0);
  c.weights = vec4(0.0);
  vec3 oc = c.o - lf.sphere.xyz;
  float a = dot(c.d, c.d);
  float b = dot(oc, c.d);
  float disc = b * b - a * (dot(oc, oc) - lf.sphere.w * lf.sphere.w);
  c.hit = !(a == 0.0 || disc < 0.0);
  if (!c.hit) return c;
  vec3 n = normalize(oc + ((-b - sqrt(disc)) / a) * c.d);
  float lat = asin(clamp(n.y, -1.0, 1.0));
  float lon = atan(n.x, n.z);
  // Within half a turn of the longitude range's middle, so ranges that cross ±180° work.
  float n0 = lf.viewsF.x;
  float n1 = lf.viewsF.y;
  float span = lf.wrapsLongitude == 1 ? 6.28318530718 : lf.angles.y * max(n0 - 1.0, 0.0);
  float mid = lf.angles.x + 0.5 * span;
  lon = mid + (lon - mid) - 6.28318530718 * floor((lon - mid) / 6.28318530718 + 0.5);
  vec2 f = vec2(lf.angles.y > 0.0 ? (lon - lf.angles.x) / lf.angles.y : 0.0,
                lf.angles.w > 0.0 ? (lf.angles.z - lat) / lf.angles.w : 0.0);
  float q = sampling == @SAMPLING_QUADRALINEAR@ ? 1.0 : 0.0;
  vec2 base = f + vec2(0.5 - 0.5 * q);
  vec2 i0 = floor(base);
  vec2 w = (base - i0) * q;
  vec4 idx = vec4(i0, i0 + vec2(1.0));
  vec4 nn = vec4(n0, n1, n0, n1);
  vec4 last = nn - vec4(1.0);
  bvec4 repeat = bvec4(wrap == @WRAP_REPEAT@ || lf.wrapsLongitude == 1, wrap == @WRAP_REPEAT@, wrap == @WRAP_REPEAT@ || lf.wrapsLongitude == 1, wrap == @WRAP_REPEAT@);
  bvec4 border = bvec4(wrap == @WRAP_BORDER@ && lf.wrapsLongitude == 0, wrap == @WRAP_BORDER@, wrap == @WRAP_BORDER@ && lf.wrapsLongitude == 0, wrap == @WRAP_BORDER@);
  vec4 valid = mix(vec4(1.0), step(vec4(0.0), idx) * step(idx, last), border);
  c.idx = mix(clamp(idx, vec4(0.0), last), idx - nn * floor((idx + vec4(0.5)) / nn), repeat);
  c.weights = vec4((1.0 - w.x) * valid.x, w.x * valid.z, (1.0 - w.y) * valid.y, w.y * valid.w);
  return c;
}

// Camera k (0 … 3: columns c0, c1 by rows r0, r1) of those ls_sphere_cameras chose. Its frame:
// n = (cos φ sin λ, sin φ, cos φ cos λ), forward -n, right the longitude tangent, up = right ×
// forward; its image plane passes through the sphere's centre, facing the camera.
struct LsSphereCamera {
  float weight;  // 0 for one that does not count (the ray parallel to its image plane included)
  float layer;   // in the texture
  vec3 normal;   // n
  float denom;   // dot(d, forward)
  vec2 st;       // the texture coordinate where the ray meets its image plane
};

LsSphereCamera ls_sphere_camera(LsLightField lf, LsSphereCameras c, int k) {
  float col = (k == 0 || k == 2) ? c.idx.x : c.idx.z;
  float row = k < 2 ? c.idx.y : c.idx.w;
  LsSphereCamera cam;
  cam.weight = ((k == 0 || k == 2) ? c.weights.x : c.weights.y) * (k < 2 ? c.weights.z : c.weights.w);
  cam.layer = row * lf.viewsF.x + col;
  float lc = lf.angles.x + col * lf.angles.y;
  float pc = lf.angles.z - row * lf.angles.w;
  cam.normal = vec3(cos(pc) * sin(lc), sin(pc), cos(pc) * cos(lc));
  vec3 forward = -cam.normal;
  vec3 right = vec3(cos(lc), 0.0, -sin(lc));
  vec3 up = cross(right, forward);
  cam.denom = dot(c.d, forward);
  cam.st = vec2(0.0);
  if (cam.weight == 0.0 || cam.denom == 0.0) {
    cam.weight = 0.0;
    return cam;
  }
  vec3 x = c.o + (dot(lf.sphere.xyz - c.o, forward) / cam.denom) * c.d - lf.sphere.xyz;
  cam.st = vec2(dot(x, right) / lf.extent.x + 0.5, 0.5 - dot(x, up) / lf.extent.y);
  return cam;
}

// Sphere-plane sampling: each camera ls_sphere_cameras chooses is sampled where the ray meets
// that camera's image plane.
vec4 ls_lf_sphere(sampler2DArray tex, LsLightField lf, LtRay ray, int sampling, int wrap, int decode) {
  LsSphereCameras c = ls_sphere_cameras(lf, ray, sampling, wrap);
  if (!c.hit) return vec4(0.0);
  vec4 color = vec4(0.0);
  for (int k = 0; k < 4; ++k) {
    LsSphereCamera cam = ls_sphere_camera(lf, c, k);
    if (cam.weight == 0.0) continue;
    // explicit level: implicit derivatives are undefined in this non-uniform loop
    color += cam.weight * ls_lf_texel(textureLod(tex, vec3(cam.st, cam.layer), 0.0), decode);
  }
  return color;
}
