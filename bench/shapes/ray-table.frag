#version 450
// Hand-written counterpart of ray-table.lsl: every lens ray looked up in the glass ball's table of
// refracted rays (2×2 views, position and direction layers, weighted by the stored existence
// flag); the figure is sampled along the refracted ray, tinted, where one exists, else along the
// lens ray.
uniform sampler2DArray ls_lf_tex_0;  // the seated figure
uniform sampler2DArray ls_rt_tex_1;  // the glass ball's rays (GL_RGBA32F, premultiplied by w)
uniform vec2 resolution;
uniform vec3 camPos;
uniform vec3 lowerLeft;
uniform vec3 rightVec;
uniform vec3 upVec;
uniform vec2 lensSize;
uniform float focalDistance;
uniform vec4 uvRect;
uniform vec4 stRect;
uniform vec2 planeZ;
uniform ivec2 grid;
uniform vec4 tableUvRect;
uniform vec4 tableStRect;
uniform vec2 tablePlaneZ;
uniform ivec2 tableGrid;
uniform int lensSide;
uniform vec4 tint;
out vec4 fragColor;

vec4 sampleLF(vec3 pos, vec3 dir) {
  vec2 uv = pos.xy + (planeZ.x - pos.z) / dir.z * dir.xy;
  vec2 st = pos.xy + (planeZ.y - pos.z) / dir.z * dir.xy;
  vec2 view = vec2((uv.x - uvRect.x) / (uvRect.z - uvRect.x) * float(grid.x - 1),
                   (uvRect.w - uv.y) / (uvRect.w - uvRect.y) * float(grid.y - 1));
  vec2 tc = vec2((st.x - stRect.x) / (stRect.z - stRect.x), (stRect.w - st.y) / (stRect.w - stRect.y));
  vec2 v0 = floor(view);
  vec2 f = view - v0;
  vec4 sum = vec4(0.0);
  for (int b = 0; b < 2; ++b) {
    for (int a = 0; a < 2; ++a) {
      ivec2 v = ivec2(v0) + ivec2(a, b);
      if (v.x < 0 || v.y < 0 || v.x >= grid.x || v.y >= grid.y) continue;
      float w = (a == 1 ? f.x : 1.0 - f.x) * (b == 1 ? f.y : 1.0 - f.y);
      sum += w * texture(ls_lf_tex_0, vec3(tc, float(v.y * grid.x + v.x)));
    }
  }
  return sum;
}

// The refracted ray for (pos, dir), or false where the table holds none.
bool lookupRay(vec3 pos, vec3 dir, out vec3 outPos, out vec3 outDir) {
  vec2 uv = pos.xy + (tablePlaneZ.x - pos.z) / dir.z * dir.xy;
  vec2 st = pos.xy + (tablePlaneZ.y - pos.z) / dir.z * dir.xy;
  vec2 view = vec2((uv.x - tableUvRect.x) / (tableUvRect.z - tableUvRect.x) * float(tableGrid.x - 1),
                   (tableUvRect.w - uv.y) / (tableUvRect.w - tableUvRect.y) * float(tableGrid.y - 1));
  vec2 tc = vec2((st.x - tableStRect.x) / (tableStRect.z - tableStRect.x),
                 (tableStRect.w - st.y) / (tableStRect.w - tableStRect.y));
  vec2 v0 = floor(view);
  vec2 f = view - v0;
  vec4 p = vec4(0.0);
  vec4 d = vec4(0.0);
  for (int b = 0; b < 2; ++b) {
    for (int a = 0; a < 2; ++a) {
      ivec2 v = ivec2(v0) + ivec2(a, b);
      if (v.x < 0 || v.y < 0 || v.x >= tableGrid.x || v.y >= tableGrid.y) continue;
      float w = (a == 1 ? f.x : 1.0 - f.x) * (b == 1 ? f.y : 1.0 - f.y);
      float layer = float(2 * (v.y * tableGrid.x + v.x));
      p += w * texture(ls_rt_tex_1, vec3(tc, layer));
      d += w * texture(ls_rt_tex_1, vec3(tc, layer + 1.0));
    }
  }
  if (d.w < 0.5) return false;
  outPos = p.xyz / d.w;
  outDir = normalize(d.xyz);
  return true;
}

void main() {
  vec2 xy = gl_FragCoord.xy / resolution;
  vec3 P = lowerLeft + xy.x * rightVec + xy.y * upVec;
  vec3 n = normalize(cross(rightVec, upVec));
  float imageDistance = abs(dot(lowerLeft - camPos, n));
  vec3 F = camPos + (P - camPos) * (focalDistance / imageDistance);
  vec3 rHat = normalize(rightVec);
  vec3 uHat = normalize(upVec);
  vec4 sum = vec4(0.0);
  for (int j = 0; j < lensSide; ++j) {
    for (int i = 0; i < lensSide; ++i) {
      vec2 l = (vec2(float(i), float(j)) + 0.5) / float(lensSide) * 2.0 - 1.0;
      vec3 L = camPos + l.x * 0.5 * lensSize.x * rHat + l.y * 0.5 * lensSize.y * uHat;
      vec3 d = normalize(F - L);
      vec3 bentPos, bentDir;
      if (lookupRay(L, d, bentPos, bentDir)) {
        sum += sampleLF(bentPos, bentDir) * tint;
      } else {
        sum += sampleLF(L, d);
      }
    }
  }
  fragColor = sum / float(lensSide * lensSide);
}
