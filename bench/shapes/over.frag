#version 450
// Hand-written counterpart of over.lsl: two light fields of one two-plane geometry, each moved by
// a translation, sampled along every lens ray and composited front over back.
uniform sampler2DArray ls_lf_tex_0;  // the seated figure (behind)
uniform sampler2DArray ls_lf_tex_1;  // the flower (in front)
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
uniform int lensSide;
uniform vec3 backOffset;
uniform vec3 frontOffset;
out vec4 fragColor;

vec4 sampleLF(sampler2DArray tex, vec3 pos, vec3 dir) {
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
      sum += w * texture(tex, vec3(tc, float(v.y * grid.x + v.x)));
    }
  }
  return sum;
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
      vec4 front = sampleLF(ls_lf_tex_1, L - frontOffset, d);
      vec4 back = sampleLF(ls_lf_tex_0, L - backOffset, d);
      sum += front + (1.0 - front.a) * back;
    }
  }
  fragColor = sum / float(lensSide * lensSide);
}
