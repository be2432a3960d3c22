#include "lightshop/lightfield/sampler.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lightshop/lightfield/synth.h"
#include "synthetic.h"
#include "test_util.h"

namespace lf = lightshop::lightfield;

namespace {
lf::LightField scene(const char* name, int cols, int rows, int w, int h,
                     lf::Parameterization p = lf::Parameterization::two_plane) {
  return lightshop::test_support::synthetic(name, cols, rows, w, h, 2, p);
}

void expect_near(const lf::Rgba& a, const lf::Rgba& b, float tol, const std::string& what) {
  EXPECT_NEAR(a.r, b.r, tol) << what;
  EXPECT_NEAR(a.g, b.g, tol) << what;
  EXPECT_NEAR(a.b, b.b, tol) << what;
  EXPECT_NEAR(a.a, b.a, tol) << what;
}

// Camera position of two-plane view (col, row) and the st point of pixel centre (x, y), straight
// from docs/lightfield-format.md.
lf::Vec3 camera(const lf::LightField& f, int c, int r) {
  const auto& t = f.geometry().two_plane;
  return {t.uv_min.x + c * (t.uv_max.x - t.uv_min.x) / (f.cols() - 1),
          t.uv_max.y - r * (t.uv_max.y - t.uv_min.y) / (f.rows() - 1), t.uv_z};
}
lf::Vec3 st_point(const lf::LightField& f, double x, double y) {
  const auto& t = f.geometry().two_plane;
  return {t.st_min.x + (x + 0.5) * (t.st_max.x - t.st_min.x) / f.width(),
          t.st_max.y - (y + 0.5) * (t.st_max.y - t.st_min.y) / f.height(), t.st_z};
}
}  // namespace

TEST(Sampler, PinholeAtAViewReturnsThatView) {
  lf::LightField f = scene("toy", 4, 3, 20, 16);
  for (auto sampling : {lf::Sampling::nearest, lf::Sampling::quadralinear})
    for (int r = 0; r < f.rows(); ++r)
      for (int c = 0; c < f.cols(); ++c)
        for (int y = 0; y < f.height(); y += 3)
          for (int x = 0; x < f.width(); x += 2) {
            lf::Rgba got = lf::sample(f, lf::ray_through(camera(f, c, r), st_point(f, x, y)), sampling);
            expect_near(got, f.texel(f.layer_index(c, r), x, y), 1e-5f,
                        "view " + std::to_string(c) + "," + std::to_string(r));
          }
}

TEST(Sampler, PlaneOnTheStPlaneRendersExactlyFromAnywhere) {
  lf::LightField f = scene("plane", 5, 5, 32, 32);
  // Every view of a plane lying on the st plane is the same image...
  for (int l = 1; l < f.layer_count(); ++l)
    for (int y = 0; y < f.height(); ++y)
      for (int x = 0; x < f.width(); ++x) ASSERT_EQ(f.texel(l, x, y), f.texel(0, x, y));
  // ...so any eye, inside the camera rectangle or (with clamped views) far outside it, sees the
  // bilinear interpolation of that image at the ray's st point.
  const lf::Vec3 eyes[] = {{0.1, -0.2, 0}, {0.37, 0.41, 0.3}, {-3, 2, 5}, {0.5, 0.5, -0.5}};
  for (const auto& eye : eyes)
    for (double y = -0.5; y < f.height(); y += 1.37)
      for (double x = -0.5; x < f.width(); x += 1.61) {
        lf::Vec3 p = st_point(f, x, y);
        lf::Rgba got = lf::sample(f, lf::ray_through(eye, p), lf::Sampling::quadralinear, lf::Wrap::clamp);
        // Expected: bilinear in view 0 with clamp-to-edge, texel centres at integers.
        double x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
        lf::Rgba e;
        for (int j = 0; j < 2; ++j)
          for (int i = 0; i < 2; ++i) {
            int xi = std::clamp(int(x0) + i, 0, f.width() - 1),
                yi = std::clamp(int(y0) + j, 0, f.height() - 1);
            double w = (i ? fx : 1 - fx) * (j ? fy : 1 - fy);
            lf::Rgba t = f.texel(0, xi, yi);
            e.r += float(w * t.r);
            e.g += float(w * t.g);
            e.b += float(w * t.b);
            e.a += float(w * t.a);
          }
        expect_near(got, e, 2e-5f, "eye");
      }
}

TEST(Sampler, WrapModesAndDegenerateRays) {
  lf::LightField f = scene("plane", 3, 3, 8, 8);
  // Parallel to the planes: transparent black.
  EXPECT_EQ(lf::sample(f, {{0, 0, 0}, {1, 0, 0}}), lf::Rgba{});
  EXPECT_EQ(lf::sample(f, {{0, 0, 0}, {0, 0, 0}}), lf::Rgba{});
  // Through the st plane outside its rectangle: border is transparent black, clamp the edge.
  lf::Vec3 eye = camera(f, 1, 1);
  lf::Vec3 outside = {5, 0.1, -1};
  EXPECT_EQ(lf::sample(f, lf::ray_through(eye, outside), lf::Sampling::nearest, lf::Wrap::border),
            lf::Rgba{});
  lf::Rgba clamped = lf::sample(f, lf::ray_through(eye, outside), lf::Sampling::nearest, lf::Wrap::clamp);
  EXPECT_EQ(clamped, f.texel(f.layer_index(1, 1), 7, 3));
  // Repeat: one st period to the right is the same texel.
  lf::Vec3 p = st_point(f, 2, 5), q = st_point(f, 2 + 8, 5);
  EXPECT_EQ(lf::sample(f, lf::ray_through(eye, q), lf::Sampling::nearest, lf::Wrap::repeat),
            lf::sample(f, lf::ray_through(eye, p), lf::Sampling::nearest, lf::Wrap::repeat));
  // Eye outside the camera rectangle with border: no views, transparent black.
  EXPECT_EQ(lf::sample(f, lf::ray_through({3, 0, 0}, p), lf::Sampling::quadralinear, lf::Wrap::border),
            lf::Rgba{});
  // Huge coordinates stay finite and harmless.
  lf::Rgba huge = lf::sample(f, {{1e300, 1e300, 0}, {1, 1, 1e-300}});
  EXPECT_TRUE(std::isfinite(huge.r));
}

TEST(Sampler, QuadralinearBlendsNeighbouringViews) {
  lf::LightField f = scene("refocus", 3, 3, 24, 24);
  lf::Vec3 a = camera(f, 0, 1), b = camera(f, 1, 1);
  lf::Vec3 mid = {(a.x + b.x) / 2, a.y, a.z};
  for (int x = 0; x < 24; x += 5) {
    lf::Vec3 p = st_point(f, x, 7);
    lf::Rgba got = lf::sample(f, lf::ray_through(mid, p));
    lf::Rgba ta = f.texel(f.layer_index(0, 1), x, 7), tb = f.texel(f.layer_index(1, 1), x, 7);
    expect_near(got, {(ta.r + tb.r) / 2, (ta.g + tb.g) / 2, (ta.b + tb.b) / 2, (ta.a + tb.a) / 2}, 1e-5f,
                "mid");
  }
}

TEST(Sampler, SpherePlanePinholeAtACameraReturnsItsView) {
  lf::LightField f = scene("statue", 8, 3, 16, 16, lf::Parameterization::sphere_plane);
  const auto& s = f.geometry().sphere;
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      lf::SphereCamera cam = lf::sphere_camera(s, f.cols(), f.rows(), c, r);
      for (int y = 0; y < 16; y += 3)
        for (int x = 0; x < 16; x += 3) {
          double a = ((x + 0.5) / 16 - 0.5) * s.image_extent.x, b = (0.5 - (y + 0.5) / 16) * s.image_extent.y;
          lf::Vec3 target = {s.center.x + a * cam.right.x + b * cam.up.x,
                             s.center.y + a * cam.right.y + b * cam.up.y,
                             s.center.z + a * cam.right.z + b * cam.up.z};
          lf::Ray ray = lf::ray_through(cam.position, target);
          lf::Rgba want = f.texel(f.layer_index(c, r), x, y);
          expect_near(lf::sample(f, ray, lf::Sampling::nearest), want, 1e-6f, "nearest");
          expect_near(lf::sample(f, ray, lf::Sampling::quadralinear), want, 1e-4f, "quadralinear");
        }
    }
  // A ray that misses the camera sphere sees nothing.
  EXPECT_EQ(lf::sample(f, {{100, 100, 100}, {1, 0, 0}}), lf::Rgba{});
}

TEST(Sampler, GlassBallTableRefracts) {
  lf::SphereWarpOptions o;
  o.cols = o.rows = 3;
  o.width = o.height = 33;
  o.ior = 1.5;
  lf::LightField t = lf::warp_sphere(o);
  const auto& g = t.geometry().two_plane;
  lf::Vec3 eye = {0, 0, g.uv_z};  // the centre camera
  // The axial ray passes straight through and leaves at the far pole.
  lf::RayLookup hit = lf::lookup_ray(t, lf::ray_through(eye, {0, 0, 0}), lf::Sampling::nearest);
  ASSERT_GE(hit.valid, 0.5f);
  EXPECT_NEAR(hit.ray.pos.z, -1.0, 1e-5);
  EXPECT_NEAR(hit.ray.dir.z, -1.0, 1e-5);
  // An off-axis ray bends toward the axis behind the ball (a converging lens).
  lf::RayLookup off = lf::lookup_ray(t, lf::ray_through(eye, {0.5, 0, 0}), lf::Sampling::nearest);
  ASSERT_GE(off.valid, 0.5f);
  EXPECT_LT(off.ray.dir.x, 0);
  // A ray that misses the ball: no ray.
  lf::RayLookup miss = lf::lookup_ray(t, lf::ray_through(eye, {1.2, 1.2, 0}), lf::Sampling::nearest);
  EXPECT_LT(miss.valid, 0.5f);
  EXPECT_EQ(miss.ray.dir.x, 0);
}
