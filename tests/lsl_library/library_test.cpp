// The library written in LightShop (stdlib/lsl/) against references worked out here
// independently, run by the reference interpreter: the OSA/ANSI Zernike polynomials from their
// general formula, their gradients by central differences, the warps' matrices by Rodrigues'
// formula in double precision, the compositing helpers by their definitions.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "library_support.h"

namespace lsl_library_test {
namespace {

double factorial(int n) {
  double f = 1;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}

// OSA/ANSI single index j -> (n, m): n = ceil((-3 + sqrt(9 + 8j)) / 2), m = 2j - n(n + 2).
void osa_index(int j, int& n, int& m) {
  n = static_cast<int>(std::ceil((-3.0 + std::sqrt(9.0 + 8.0 * j)) / 2.0));
  m = 2 * j - n * (n + 2);
}

// Z_n^m(ρ, θ) = N R_n^|m|(ρ) cos(mθ) (m ≥ 0) or −N R_n^|m|(ρ) sin(mθ) (m < 0),
// N = sqrt((2 − δ_m0)(n + 1)), R by its factorial sum (Thibos et al. 2002, ANSI Z80.28).
double zernike(int j, double x, double y) {
  int n = 0, m = 0;
  osa_index(j, n, m);
  const int am = std::abs(m);
  const double rho = std::hypot(x, y), theta = std::atan2(y, x);
  double radial = 0;
  for (int s = 0; s <= (n - am) / 2; ++s)
    radial += (s % 2 ? -1.0 : 1.0) * factorial(n - s) /
              (factorial(s) * factorial((n + am) / 2 - s) * factorial((n - am) / 2 - s)) *
              std::pow(rho, n - 2 * s);
  const double norm = std::sqrt((m == 0 ? 1.0 : 2.0) * (n + 1));
  return m >= 0 ? norm * radial * std::cos(m * theta) : -norm * radial * std::sin(m * theta);
}

void zernike_gradient(int j, double x, double y, double& gx, double& gy) {
  const double h = 1e-5;
  gx = (zernike(j, x + h, y) - zernike(j, x - h, y)) / (2 * h);
  gy = (zernike(j, x, y + h) - zernike(j, x, y - h)) / (2 * h);
}

std::string vec2(double x, double y) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "LtVec2(%.9g, %.9g)", x, y);
  return buffer;
}

const std::vector<std::pair<double, double>> kPupilPoints = {
    {0.0, 0.0}, {0.5, 0.0}, {0.0, -0.7}, {0.31, 0.42}, {-0.6, 0.55}, {0.7, -0.69}, {-0.2, -0.9}};

TEST(LslLibrary, ZernikePolynomialsAreTheOsaAnsiOnes) {
  for (int j = 0; j < 15; ++j) {
    for (const auto& [x, y] : kPupilPoints) {
      auto v = evaluate("import \"lightshop/eye.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(lsZernike(" +
                        std::to_string(j) + ", " + vec2(x, y) + ")); }\n");
      EXPECT_NEAR(v[0], zernike(j, x, y), 2e-5 * (1 + std::abs(zernike(j, x, y))))
          << "j=" << j << " at " << x << "," << y;
    }
  }
  // Outside the modelled orders the polynomial is 0, not another term.
  EXPECT_EQ(evaluate("import \"lightshop/eye.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(lsZernike(15, "
                     "LtVec2(0.3, 0.2))); }\n")[0],
            0.0f);
}

TEST(LslLibrary, ZernikeGradientsAreTheDerivatives) {
  for (int j = 0; j < 15; ++j) {
    for (const auto& [x, y] : kPupilPoints) {
      auto v = evaluate(
          "import \"lightshop/eye.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(lsZernikeGradient(" +
          std::to_string(j) + ", " + vec2(x, y) + "), 0.0, 0.0); }\n");
      double gx = 0, gy = 0;
      zernike_gradient(j, x, y, gx, gy);
      EXPECT_NEAR(v[0], gx, 1e-4 * (1 + std::abs(gx))) << "j=" << j << " at " << x << "," << y;
      EXPECT_NEAR(v[1], gy, 1e-4 * (1 + std::abs(gy))) << "j=" << j << " at " << x << "," << y;
    }
  }
}

// An aberrometer's report: W = Σ c_j Z_j in µm, its slope per mm of pupil (µm/mm = mrad), and
// defocus in dioptres, ΔD = 4√3·c₄/R².
TEST(LslLibrary, EyeWavefrontAndSlopeSumTheTermsOverThePupil) {
  const std::vector<double> c = {0.1,   -0.05, 0.08, 0.3,   1.2,  -0.4, 0.06, 0.15,
                                 -0.12, 0.05,  0.02, -0.03, 0.09, 0.01, -0.02};
  const double diameter = 5.0;
  std::string eye =
      "lsEye(5.0, LtVec4(0.1, -0.05, 0.08, 0.3), LtVec4(1.2, -0.4, 0.06, 0.15), "
      "LtVec4(-0.12, 0.05, 0.02, -0.03), LtVec3(0.09, 0.01, -0.02))";
  for (const auto& [x, y] : kPupilPoints) {
    double w = 0, gx = 0, gy = 0;
    for (int j = 0; j < 15; ++j) {
      double dx = 0, dy = 0;
      zernike_gradient(j, x, y, dx, dy);
      w += c[j] * zernike(j, x, y);
      gx += c[j] * dx / (diameter / 2);
      gy += c[j] * dy / (diameter / 2);
    }
    auto v = evaluate("import \"lightshop/eye.lsl\";\nLtColor main(LtVec2 p) { Eye e = " + eye +
                      "; return LtVec4(lsWavefront(e, " + vec2(x, y) + "), lsWavefrontSlope(e, " +
                      vec2(x, y) + "), 0.0); }\n");
    EXPECT_NEAR(v[0], w, 1e-4) << x << "," << y;
    EXPECT_NEAR(v[1], gx, 1e-4) << x << "," << y;
    EXPECT_NEAR(v[2], gy, 1e-4) << x << "," << y;
  }
  auto d = evaluate(
      "import \"lightshop/eye.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(lsDefocusDioptres(1.0, "
      "6.0), lsEyeEquivalentFocus(1.0, 1.0, 6.0, 0.003), lsEyeEquivalentFocus(2.0, 0.0, 6.0, 0.5), 0.0); "
      "}\n");
  EXPECT_NEAR(d[0], 4 * std::sqrt(3.0) / 9, 1e-6);            // 0.770 D for 1 µm over a 6 mm pupil
  EXPECT_NEAR(d[1], 1 / (1 + 4 * std::sqrt(3.0) / 9), 1e-6);  // metres, lens = pupil
  EXPECT_NEAR(d[2], 2.0, 1e-6);                               // no defocus, no change
}

// Rodrigues' rotation in double precision.
void rotate(const double k0[3], double angle, const double v[3], double out[3]) {
  const double n = std::sqrt(k0[0] * k0[0] + k0[1] * k0[1] + k0[2] * k0[2]);
  const double k[3] = {k0[0] / n, k0[1] / n, k0[2] / n};
  const double c = std::cos(angle), s = std::sin(angle), kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  const double cross[3] = {k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]};
  for (int i = 0; i < 3; ++i) out[i] = v[i] * c + cross[i] * s + k[i] * kv * (1 - c);
}

TEST(LslLibrary, WarpMatricesRotateTranslateAndScale) {
  const double axis[3] = {0.3, -1.0, 0.4}, v[3] = {0.7, 0.2, -1.1};
  double r[3];
  rotate(axis, 0.8, v, r);
  auto m = evaluate(
      "import \"lightshop/warp.lsl\";\nLtColor main(LtVec2 p) { return lsRotate(LtVec3(0.3, -1.0, "
      "0.4), 0.8) * LtVec4(0.7, 0.2, -1.1, 1.0); }\n");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m[i], r[i], 1e-5) << i;
  EXPECT_NEAR(m[3], 1.0, 1e-6);
  // About a centre: the centre stays, the rest turns about it; translation and scale.
  auto a = evaluate(
      "import \"lightshop/warp.lsl\";\nLtColor main(LtVec2 p) { LtMat4 m = "
      "lsAbout(lsRotate(LtVec3(0.0, 1.0, 0.0), 1.2), LtVec3(0.5, 0.0, -1.0)); return LtVec4((m * "
      "LtVec4(0.5, 0.3, -1.0, 1.0)).xyz, (m * LtVec4(1.5, 0.0, -1.0, 1.0)).z); }\n");
  EXPECT_NEAR(a[0], 0.5, 1e-6);
  EXPECT_NEAR(a[1], 0.3, 1e-6);
  EXPECT_NEAR(a[2], -1.0, 1e-6);
  EXPECT_NEAR(a[3], -1.0 - std::sin(1.2), 1e-5);  // (1, 0, 0) from the centre turned about +y
  auto t = evaluate(
      "import \"lightshop/warp.lsl\";\nLtColor main(LtVec2 p) { return lsScale(LtVec3(2.0, 3.0, "
      "4.0)) * (lsTranslate(LtVec3(1.0, -2.0, 0.5)) * LtVec4(1.0, 1.0, 1.0, 1.0)); }\n");
  EXPECT_FLOAT_EQ(t[0], 4.0f);
  EXPECT_FLOAT_EQ(t[1], -3.0f);
  EXPECT_FLOAT_EQ(t[2], 6.0f);
  EXPECT_FLOAT_EQ(t[3], 1.0f);
}

// A twist turns a ray about the axis by rate × the height where it passes the axis closest; a
// bend moves it by −rate·h²·direction. The reference finds that height by the closest points of
// two lines, in double precision.
TEST(LslLibrary, TwistAndBendMoveRaysByTheirHeightAlongTheAxis) {
  const double pos[3] = {0.2, -0.1, 0.5}, dir[3] = {0.1, 0.35, -1.0}, centre[3] = {0.0, 0.0, -1.0},
               axis[3] = {0.0, 1.0, 0.0}, rate = 0.9;
  // Closest approach of pos + t·dir to the line centre + s·axis (axis unit).
  const double w[3] = {pos[0] - centre[0], pos[1] - centre[1], pos[2] - centre[2]};
  const double dd = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2], da = dir[1], wa = w[1],
               dw = dir[0] * w[0] + dir[1] * w[1] + dir[2] * w[2];
  const double t = (da * wa - dw) / (dd - da * da), h = w[1] + t * dir[1];
  double p0[3] = {w[0], w[1], w[2]}, p1[3], d1[3];
  rotate(axis, rate * h, p0, p1);
  rotate(axis, rate * h, dir, d1);
  const std::string ray = "LtRay(LtVec3(0.2, -0.1, 0.5), LtVec3(0.1, 0.35, -1.0))";
  auto tp = evaluate("import \"lightshop/warp.lsl\";\nLtColor main(LtVec2 p) { LtRay r = lsTwist(" + ray +
                     ", LtVec3(0.0, 0.0, -1.0), LtVec3(0.0, 1.0, 0.0), 0.9); return LtVec4(r.pos, "
                     "lsAxisHeight(" +
                     ray + ", LtVec3(0.0, 0.0, -1.0), LtVec3(0.0, 1.0, 0.0))); }\n");
  auto td = evaluate("import \"lightshop/warp.lsl\";\nLtColor main(LtVec2 p) { LtRay r = lsTwist(" + ray +
                     ", LtVec3(0.0, 0.0, -1.0), LtVec3(0.0, 1.0, 0.0), 0.9); return LtVec4(r.dir, 0.0); }\n");
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(tp[i], p1[i] + centre[i], 1e-5) << i;
    EXPECT_NEAR(td[i], d1[i], 1e-5) << i;
  }
  EXPECT_NEAR(tp[3], h, 1e-5);
  auto b = evaluate("import \"lightshop/warp.lsl\";\nLtColor main(LtVec2 p) { LtRay r = lsBend(" + ray +
                    ", LtVec3(0.0, 0.0, -1.0), LtVec3(0.0, 1.0, 0.0), LtVec3(1.0, 0.0, 0.0), 0.9); return "
                    "LtVec4(r.pos - LtVec3(0.2, -0.1, 0.5), length(r.dir - LtVec3(0.1, 0.35, -1.0))); }\n");
  EXPECT_NEAR(b[0], -rate * h * h, 1e-5);
  EXPECT_NEAR(b[1], 0.0, 1e-6);
  EXPECT_NEAR(b[2], 0.0, 1e-6);
  EXPECT_NEAR(b[3], 0.0, 1e-6);
}

TEST(LslLibrary, LayersAreWeightedAndCompositedByTheirDefinitions) {
  const std::string layers =
      "Layer l[4] = Layer[4](Layer(LtVec4(0.4, 0.2, 0.0, 0.5), 0.5), Layer(LtVec4(0.0, 0.3, 0.6, 0.6), 1.0), "
      "Layer(LtVec4(0.9, 0.9, 0.9, 1.0), 2.0), Layer(LtVec4(1.0, 0.0, 0.0, 1.0), 7.0));";
  auto w = evaluate("import \"lightshop/composite.lsl\";\nLtColor main(LtVec2 p) { " + layers +
                    " return lsWeighted(l, 3); }\n");
  const double sum = 0.5 + 1.0 + 2.0;
  EXPECT_NEAR(w[0], (0.4 * 0.5 + 0.0 + 0.9 * 2.0) / sum, 1e-6);
  EXPECT_NEAR(w[2], (0.0 + 0.6 * 1.0 + 0.9 * 2.0) / sum, 1e-6);
  EXPECT_NEAR(w[3], (0.5 * 0.5 + 0.6 * 1.0 + 1.0 * 2.0) / sum, 1e-6);
  // Over, front to back, each colour times its weight: a + (1 - αa)·b, three times.
  auto o = evaluate("import \"lightshop/composite.lsl\";\nLtColor main(LtVec2 p) { " + layers +
                    " return lsOverLayers(l, 3); }\n");
  double acc[4] = {0, 0, 0, 0};
  const double colours[3][4] = {{0.4, 0.2, 0.0, 0.5}, {0.0, 0.3, 0.6, 0.6}, {0.9, 0.9, 0.9, 1.0}};
  const double weights[3] = {0.5, 1.0, 2.0};
  for (int k = 0; k < 3; ++k) {
    const double alpha = acc[3];
    for (int i = 0; i < 4; ++i) acc[i] += (1 - alpha) * colours[k][i] * weights[k];
  }
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(o[i], acc[i], 1e-6) << i;
  auto zero = evaluate(
      "import \"lightshop/composite.lsl\";\nLtColor main(LtVec2 p) { Layer l[4]; for (LtInt k = 0; "
      "k < 4; k++) l[k] = Layer(LtVec4(1.0), 0.0); return lsWeighted(l, 4); }\n");
  EXPECT_EQ(zero[3], 0.0f);
}

TEST(LslLibrary, FocalStackSlicesAreEvenInDioptres) {
  auto v = evaluate(
      "import \"lightshop/focus.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(lsFocalStackDistance(0, "
      "5, 0.5, 2.0), lsFocalStackDistance(2, 5, 0.5, 2.0), lsFocalStackDistance(4, 5, 0.5, 2.0), 0.0); }\n");
  EXPECT_NEAR(v[0], 0.5, 1e-6);
  EXPECT_NEAR(v[1], 1.0 / ((2.0 + 0.5) / 2), 1e-6);  // halfway in 1/f: 2 D and 0.5 D
  EXPECT_NEAR(v[2], 2.0, 1e-6);
}

}  // namespace
}  // namespace lsl_library_test
