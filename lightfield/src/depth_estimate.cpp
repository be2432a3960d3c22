#include "lightshop/lightfield/depth_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <thread>

#include "lightshop/lightfield/depth.h"
#include "lightshop/lightfield/error.h"
#include "parallel.h"

namespace lightshop::lightfield {
namespace {

using Image = std::vector<float>;

// Tuned on the HCI scene (docs/depth.md, "Estimating depth"): each was varied around the others
// and kept where BadPix(0.07) and MSE were lowest together.
constexpr float kGradientWeight = 0.9f;    // of the gradient term; the colour term has the rest
constexpr float kColourTruncation = 0.1f;  // mean |dRGB| at which a view's colour cost stops growing
// |d gradient| at which the gradient cost stops growing: the centre's 75th percentile of
// |horizontal gradient|, at least this (the HCI scene's is 0.0045).
constexpr float kGradientTruncation = 0.005f;
constexpr float kOcclusionMargin = 0.001f;    // a half must match better by this to be taken alone
constexpr int kGuidedRadius = 2;              // guided filter window (2r+1 pixels a side)
constexpr float kGuidedEps = 1e-4f;           // its regulariser, in colour variance
constexpr float kPenaltyStep = 0.00025f;      // semi-global P1: a one-label change between neighbours
constexpr float kPenaltyJump = 0.0025f;       // P2: a larger jump (a quarter of it across colour edges)
constexpr float kPenaltyEdge = 0.05f;         // mean |dRGB| between neighbours that makes a colour edge
constexpr float kVisibilityTolerance = 0.3f;  // how much nearer a first-pass occluder must be
constexpr double kRangePadding = 0.3;         // added to either end of the first pass's 0.1..99.9 %
constexpr int kMedianRadius = 4;              // weighted median window (2r+1 a side)
constexpr float kMedianSigma = 0.05f;         // its colour-difference weight scale

// Mean over a (2r+1) square window, clamped at the borders (each pixel divides by its own
// count), by running sums: O(1) per pixel whatever r.
void box_filter(const float* in, float* out, int w, int h, int r, std::vector<float>& tmp) {
  tmp.resize(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    const float* row = in + static_cast<std::size_t>(y) * w;
    float* t = tmp.data() + static_cast<std::size_t>(y) * w;
    double s = 0;
    for (int x = 0; x <= std::min(r, w - 1); ++x) s += row[x];
    for (int x = 0; x < w; ++x) {
      const int lo = std::max(0, x - r), hi = std::min(w - 1, x + r);
      t[x] = static_cast<float>(s / (hi - lo + 1));
      if (x + r + 1 < w) s += row[x + r + 1];
      if (x - r >= 0) s -= row[x - r];
    }
  }
  std::vector<double> col(static_cast<std::size_t>(w), 0.0);
  for (int y = 0; y <= std::min(r, h - 1); ++y)
    for (int x = 0; x < w; ++x) col[x] += tmp[static_cast<std::size_t>(y) * w + x];
  for (int y = 0; y < h; ++y) {
    const int lo = std::max(0, y - r), hi = std::min(h - 1, y + r);
    const double inv = 1.0 / (hi - lo + 1);
    float* o = out + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) o[x] = static_cast<float>(col[x] * inv);
    if (y + r + 1 < h)
      for (int x = 0; x < w; ++x) col[x] += tmp[static_cast<std::size_t>(y + r + 1) * w + x];
    if (y - r >= 0)
      for (int x = 0; x < w; ++x) col[x] -= tmp[static_cast<std::size_t>(y - r) * w + x];
  }
}

// He, Sun and Tang's guided filter (ECCV 2010, section 3.5) with a colour guide: the cost slice
// `p` becomes, in each window, the affine function of the guide's three channels that fits it
// best, averaged over the windows covering a pixel, so costs spread within surfaces of one
// colour and stop at colour edges.
struct ColourGuidedFilter {
  int w, h, r;
  const float* guide[3];
  Image mean[3], inv[6];  // the guide's window means, and (Σ + εI)⁻¹ as xx, xy, xz, yy, yz, zz
  ColourGuidedFilter(const float* g0, const float* g1, const float* g2, int w_, int h_, int r_, float eps)
      : w(w_), h(h_), r(r_), guide{g0, g1, g2} {
    const std::size_t n = static_cast<std::size_t>(w) * h;
    std::vector<float> tmp;
    Image prod(n), cov[6];
    for (int c = 0; c < 3; ++c) {
      mean[c].resize(n);
      box_filter(guide[c], mean[c].data(), w, h, r, tmp);
    }
    const int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    for (int k = 0; k < 6; ++k) {
      const auto [a, b] = pairs[k];
      for (std::size_t i = 0; i < n; ++i) prod[i] = guide[a][i] * guide[b][i];
      cov[k].resize(n);
      box_filter(prod.data(), cov[k].data(), w, h, r, tmp);
      for (std::size_t i = 0; i < n; ++i) cov[k][i] -= mean[a][i] * mean[b][i];
      inv[k].resize(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double xx = cov[0][i] + eps, xy = cov[1][i], xz = cov[2][i], yy = cov[3][i] + eps, yz = cov[4][i],
                   zz = cov[5][i] + eps;
      const double c00 = yy * zz - yz * yz, c01 = xz * yz - xy * zz, c02 = xy * yz - xz * yy;
      const double det = xx * c00 + xy * c01 + xz * c02;
      const double k = 1.0 / det;
      inv[0][i] = static_cast<float>(c00 * k);
      inv[1][i] = static_cast<float>(c01 * k);
      inv[2][i] = static_cast<float>(c02 * k);
      inv[3][i] = static_cast<float>((xx * zz - xz * xz) * k);
      inv[4][i] = static_cast<float>((xy * xz - xx * yz) * k);
      inv[5][i] = static_cast<float>((xx * yy - xy * xy) * k);
    }
  }
  struct Scratch {
    Image mp, prod, mip[3], a[3];
    std::vector<float> tmp;
  };
  void apply(float* p, Scratch& s) const {
    const std::size_t n = static_cast<std::size_t>(w) * h;
    s.mp.resize(n);
    s.prod.resize(n);
    box_filter(p, s.mp.data(), w, h, r, s.tmp);
    for (int c = 0; c < 3; ++c) {
      for (std::size_t i = 0; i < n; ++i) s.prod[i] = guide[c][i] * p[i];
      s.mip[c].resize(n);
      s.a[c].resize(n);
      box_filter(s.prod.data(), s.mip[c].data(), w, h, r, s.tmp);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const float c0 = s.mip[0][i] - mean[0][i] * s.mp[i], c1 = s.mip[1][i] - mean[1][i] * s.mp[i],
                  c2 = s.mip[2][i] - mean[2][i] * s.mp[i];
      const float a0 = inv[0][i] * c0 + inv[1][i] * c1 + inv[2][i] * c2;
      const float a1 = inv[1][i] * c0 + inv[3][i] * c1 + inv[4][i] * c2;
      const float a2 = inv[2][i] * c0 + inv[4][i] * c1 + inv[5][i] * c2;
      s.a[0][i] = a0;
      s.a[1][i] = a1;
      s.a[2][i] = a2;
      s.prod[i] = s.mp[i] - a0 * mean[0][i] - a1 * mean[1][i] - a2 * mean[2][i];
    }
    for (int c = 0; c < 3; ++c) box_filter(s.a[c].data(), s.mip[c].data(), w, h, r, s.tmp);
    box_filter(s.prod.data(), s.mp.data(), w, h, r, s.tmp);
    for (std::size_t i = 0; i < n; ++i)
      p[i] = s.mip[0][i] * guide[0][i] + s.mip[1][i] * guide[1][i] + s.mip[2][i] * guide[2][i] + s.mp[i];
  }
};

// A view's planes: R, G, B (sRGB-encoded, 0..1) and the grey gradient along the direction the
// view's shift follows (its baseline to the centre).
struct MatchView {
  int dc, dr;
  int direction;  // index into the centre's directional gradients
  Image planes;   // 4 planes of w*h
};

// The colour planes of a view, box-averaged over factor × factor blocks (1: as stored).
Image colour_planes(const LightField& lf, int view, int factor) {
  const int W = lf.width(), H = lf.height(), w = W / factor, h = H / factor;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const std::uint8_t* p = lf.rgba8().data() + static_cast<std::size_t>(view) * W * H * 4;
  Image out(3 * n, 0.0f);
  const float k = 1.0f / (255.0f * static_cast<float>(factor * factor));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int j = 0; j < factor; ++j)
          for (int i = 0; i < factor; ++i)
            sum += p[4 * (static_cast<std::size_t>(y * factor + j) * W + x * factor + i) + c];
        out[c * n + static_cast<std::size_t>(y) * w + x] = static_cast<float>(sum) * k;
      }
  return out;
}

// Grey gradient (central differences, one-sided at the borders) projected on (ux, uy).
void directional_gradient(const float* rgb, int w, int h, double ux, double uy, float* out) {
  const std::size_t n = static_cast<std::size_t>(w) * h;
  auto grey = [&](int x, int y) {
    const std::size_t i = static_cast<std::size_t>(y) * w + x;
    return 0.299f * rgb[i] + 0.587f * rgb[n + i] + 0.114f * rgb[2 * n + i];
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int xa = std::max(0, x - 1), xb = std::min(w - 1, x + 1);
      const int ya = std::max(0, y - 1), yb = std::min(h - 1, y + 1);
      const float gx = (grey(xb, y) - grey(xa, y)) / static_cast<float>(std::max(1, xb - xa));
      const float gy = (grey(x, yb) - grey(x, ya)) / static_cast<float>(std::max(1, yb - ya));
      out[static_cast<std::size_t>(y) * w + x] = static_cast<float>(ux * gx + uy * gy);
    }
}

// The matching input at one resolution: the centre's colour and directional gradients, and the
// views matched against it.
struct Level {
  int w = 0, h = 0;
  double scale = 1;  // this level's pixels per full-resolution pixel
  double row_ratio = 1;
  Image centre;  // R, G, B planes
  std::vector<Image> centre_grad;
  std::vector<MatchView> views;
  int half_count[4] = {0, 0, 0, 0};  // left, right, up, down
};

Level make_level(const LightField& lf, const std::vector<std::pair<int, int>>& offsets, double row_ratio,
                 int factor) {
  Level L;
  L.w = lf.width() / factor;
  L.h = lf.height() / factor;
  L.scale = 1.0 / factor;
  L.row_ratio = row_ratio;
  const std::size_t n = static_cast<std::size_t>(L.w) * L.h;
  const int c0 = lf.cols() / 2, r0 = lf.rows() / 2;
  L.centre = colour_planes(lf, r0 * lf.cols() + c0, factor);
  std::vector<std::pair<int, int>> dirs;
  for (auto [dc, dr] : offsets) {
    const int g = std::gcd(std::abs(dc), std::abs(dr));
    int a = dc / g, b = dr / g;
    if (a < 0 || (a == 0 && b < 0)) a = -a, b = -b;
    const double ux = a, uy = b * row_ratio, len = std::hypot(ux, uy);
    int k = 0;
    while (k < static_cast<int>(dirs.size()) && dirs[static_cast<std::size_t>(k)] != std::pair{a, b}) ++k;
    if (k == static_cast<int>(dirs.size())) {
      dirs.emplace_back(a, b);
      L.centre_grad.emplace_back(n);
      directional_gradient(L.centre.data(), L.w, L.h, ux / len, uy / len, L.centre_grad.back().data());
    }
    MatchView v{dc, dr, k, colour_planes(lf, (r0 + dr) * lf.cols() + c0 + dc, factor)};
    v.planes.resize(4 * n);
    directional_gradient(v.planes.data(), L.w, L.h, ux / len, uy / len, v.planes.data() + 3 * n);
    if (dc != 0) ++L.half_count[dc < 0 ? 0 : 1];
    if (dr != 0) ++L.half_count[dr < 0 ? 2 : 3];
    L.views.push_back(std::move(v));
  }
  return L;
}

// Median of the values weighted by the weights (the value where the running weight passes half).
float weighted_median(std::vector<std::pair<float, float>>& vw) {
  std::sort(vw.begin(), vw.end());
  double total = 0;
  for (auto& p : vw) total += p.second;
  double run = 0;
  for (auto& p : vw) {
    run += p.second;
    if (run >= total / 2) return p.first;
  }
  return vw.back().first;
}

}  // namespace

namespace {

struct Params {
  float alpha, tau_c, tau_g, margin;
  int gf_radius;
  float gf_eps, p1, p2, p2_edge;
  float vis_tol;
};

// One label range matched at one level: the cost volume, its guided aggregation, semi-global
// smoothing and the winner with its sub-label refinement. `visibility`, when given, holds per
// view the largest disparity a first estimate puts at each of the view's pixels. The result is
// in full-resolution disparity units, at the level's size.
Image match(const Level& L, double dmin, double step, int labels, const Params& P,
            const std::vector<Image>* visibility, int threads, const std::string& stage,
            const std::function<void(const std::string&, int, int)>& progress) {
  const int w = L.w, h = L.h;
  const std::size_t n = static_cast<std::size_t>(w) * h, nl = static_cast<std::size_t>(labels);
  const Image& centre = L.centre;
  const ColourGuidedFilter gf(centre.data(), centre.data() + n, centre.data() + 2 * n, w, h, P.gf_radius,
                              P.gf_eps);
  int max_dc = 0;
  for (const MatchView& v : L.views) max_dc = std::max(max_dc, std::abs(v.dc));
  const double dmax = dmin + (labels - 1) * step;
  const int pad =
      static_cast<int>(std::ceil(std::max(std::abs(dmin), std::abs(dmax)) * L.scale * max_dc)) + 2;
  const int nv = static_cast<int>(L.views.size());

  // The cost volume, a pixel's labels contiguous (the aggregation walks pixels).
  std::vector<float> volume(n * nl);
  struct Scratch {
    std::vector<float> rows[4], acc[7], cost, slice;
    ColourGuidedFilter::Scratch gs;
  };
  std::vector<std::unique_ptr<Scratch>> pool;
  std::mutex pool_mutex;
  auto slice = [&](int l) {
    std::unique_ptr<Scratch> s;
    {
      std::lock_guard lock(pool_mutex);
      if (!pool.empty()) {
        s = std::move(pool.back());
        pool.pop_back();
      }
    }
    if (!s) s = std::make_unique<Scratch>();
    const double d = dmin + l * step;
    for (auto& r : s->rows) r.assign(static_cast<std::size_t>(w + 2 * pad), 0.0f);
    for (auto& a : s->acc) a.resize(static_cast<std::size_t>(w));
    s->cost.resize(static_cast<std::size_t>(w));
    s->slice.resize(n);
    const float fd = static_cast<float>(d);
    for (int y = 0; y < h; ++y) {
      for (auto& a : s->acc) std::fill(a.begin(), a.end(), 0.0f);
      const std::size_t yo = static_cast<std::size_t>(y) * w;
      for (int vi = 0; vi < nv; ++vi) {
        const MatchView& v = L.views[static_cast<std::size_t>(vi)];
        const double sx = -d * L.scale * v.dc, sy = -d * L.scale * L.row_ratio * v.dr;
        const int x0 = static_cast<int>(std::floor(sx)), y0 = static_cast<int>(std::floor(sy));
        const float fx = static_cast<float>(sx - x0), fy = static_cast<float>(sy - y0);
        const std::size_t ya = static_cast<std::size_t>(std::clamp(y + y0, 0, h - 1)) * w;
        const std::size_t yb = static_cast<std::size_t>(std::clamp(y + y0 + 1, 0, h - 1)) * w;
        for (int c = 0; c < 4; ++c) {
          const float* pa = v.planes.data() + c * n + ya;
          const float* pb = v.planes.data() + c * n + yb;
          float* t = s->rows[c].data() + pad;
          if (fy == 0.0f)
            std::copy(pa, pa + w, t);
          else
            for (int x = 0; x < w; ++x) t[x] = pa[x] + fy * (pb[x] - pa[x]);
          for (int k = 1; k <= pad; ++k) t[-k] = t[0], t[w - 1 + k] = t[w - 1];
        }
        const float* tr = s->rows[0].data() + pad + x0;
        const float* tg = s->rows[1].data() + pad + x0;
        const float* tb = s->rows[2].data() + pad + x0;
        const float* td = s->rows[3].data() + pad + x0;
        const float* cr = centre.data() + yo;
        const float* cg = centre.data() + n + yo;
        const float* cb = centre.data() + 2 * n + yo;
        const float* cd = L.centre_grad[static_cast<std::size_t>(v.direction)].data() + yo;
        float* cost = s->cost.data();
        const float alpha = P.alpha, tau_c = P.tau_c, tau_g = P.tau_g;
        for (int x = 0; x < w; ++x) {
          const float r = tr[x] + fx * (tr[x + 1] - tr[x]);
          const float g = tg[x] + fx * (tg[x + 1] - tg[x]);
          const float b = tb[x] + fx * (tb[x + 1] - tb[x]);
          const float gd = td[x] + fx * (td[x + 1] - td[x]);
          const float cc =
              std::min((std::abs(r - cr[x]) + std::abs(g - cg[x]) + std::abs(b - cb[x])) * (1.0f / 3), tau_c);
          const float cgd = std::min(std::abs(gd - cd[x]), tau_g);
          cost[x] = (1 - alpha) * cc + alpha * cgd;
        }
        float* all = s->acc[0].data();
        for (int x = 0; x < w; ++x) all[x] += cost[x];
        if (v.dc != 0) {
          float* hz = s->acc[v.dc < 0 ? 1 : 2].data();
          for (int x = 0; x < w; ++x) hz[x] += cost[x];
        }
        if (v.dr != 0) {
          float* vt = s->acc[v.dr < 0 ? 3 : 4].data();
          for (int x = 0; x < w; ++x) vt[x] += cost[x];
        }
        if (visibility) {
          // Seen from this view unless the first estimate puts something nearer where it looks.
          const int xz = static_cast<int>(std::lround(sx)), yz = static_cast<int>(std::lround(sy));
          const float* z = (*visibility)[static_cast<std::size_t>(vi)].data() +
                           static_cast<std::size_t>(std::clamp(y + yz, 0, h - 1)) * w;
          float* vs = s->acc[5].data();
          float* vc = s->acc[6].data();
          const int lo = std::clamp(-xz, 0, w), hi = std::clamp(w - xz, 0, w);
          for (int x = 0; x < w; ++x) {
            const float zz = z[std::clamp(x + xz, 0, w - 1)];
            const float seen = x >= lo && x < hi && fd >= zz - P.vis_tol ? 1.0f : 0.0f;
            vs[x] += seen * cost[x];
            vc[x] += seen;
          }
        }
      }
      // Occlusion: a point hidden from one side of the views is seen from the other. With a first
      // estimate, the cost is the mean over the views that see the point when at least a
      // quarter do, and the mean over all views where fewer do. (Most such labels lie well behind
      // the first estimate, where the surface hides its own farther points; the half-arm
      // minimum, the least of five means, would be biased low there and win over the labels
      // the views do see.) Without one it is the mean over all views, unless one half (left,
      // right, upper, lower) matches clearly better (by more than the margin): then the point is
      // taken to be occluded in the rest.
      float* out = s->slice.data() + yo;
      const float inv_all = 1.0f / static_cast<float>(nv);
      const float min_seen = 0.25f * static_cast<float>(nv);
      for (int x = 0; x < w; ++x) {
        if (visibility) {
          out[x] = s->acc[6][x] >= min_seen ? s->acc[5][x] / s->acc[6][x] : s->acc[0][x] * inv_all;
          continue;
        }
        float best = std::numeric_limits<float>::infinity();
        for (int k = 0; k < 4; ++k)
          if (L.half_count[k] > 0)
            best = std::min(best,
                            s->acc[static_cast<std::size_t>(k + 1)][x] / static_cast<float>(L.half_count[k]));
        out[x] = std::min(s->acc[0][x] * inv_all, best + P.margin);
      }
    }
    gf.apply(s->slice.data(), s->gs);
    for (std::size_t i = 0; i < n; ++i) volume[i * nl + static_cast<std::size_t>(l)] = s->slice[i];
    std::lock_guard lock(pool_mutex);
    pool.push_back(std::move(s));
  };
  detail::parallel_for(labels, threads, slice, [&](int done, int total) {
    if (progress) progress(stage, done, total);
  });
  pool.clear();

  // Semi-global aggregation (Hirschmüller, PAMI 2008) along 8 directions: each path adds P1 for
  // a one-label step and P2 for a larger jump, P2 lowered across colour edges. The paths of one
  // direction are independent lines; directions are summed in a fixed order.
  std::vector<float> total(n * nl, 0.0f);
  const int path_dirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  for (const auto& pd : path_dirs) {
    const int dx = pd[0], dy = pd[1];
    std::vector<std::pair<int, int>> starts;
    auto consider = [&](int x, int y) {
      const int px = x - dx, py = y - dy;
      if (px < 0 || py < 0 || px >= w || py >= h) starts.emplace_back(x, y);
    };
    for (int x = 0; x < w; ++x) {
      consider(x, 0);
      if (h > 1) consider(x, h - 1);
    }
    for (int y = 1; y + 1 < h; ++y) {
      consider(0, y);
      if (w > 1) consider(w - 1, y);
    }
    std::sort(starts.begin(), starts.end());
    starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
    detail::parallel_for(static_cast<int>(starts.size()), threads, [&](int li) {
      int x = starts[static_cast<std::size_t>(li)].first, y = starts[static_cast<std::size_t>(li)].second;
      std::vector<float> prev(nl), cur(nl);
      std::size_t p = static_cast<std::size_t>(y) * w + x;
      std::copy_n(volume.data() + p * nl, nl, prev.data());
      for (std::size_t l = 0; l < nl; ++l) total[p * nl + l] += prev[l];
      for (;;) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) break;
        const std::size_t q = static_cast<std::size_t>(ny) * w + nx;
        const float edge = (std::abs(centre[q] - centre[p]) + std::abs(centre[n + q] - centre[n + p]) +
                            std::abs(centre[2 * n + q] - centre[2 * n + p])) *
                           (1.0f / 3);
        const float pen2 = std::max(P.p1, edge > P.p2_edge ? P.p2 * 0.25f : P.p2);
        float mprev = prev[0];
        for (std::size_t l = 1; l < nl; ++l) mprev = std::min(mprev, prev[l]);
        const float* c = volume.data() + q * nl;
        float* t = total.data() + q * nl;
        for (std::size_t l = 0; l < nl; ++l) {
          float m = std::min(prev[l], mprev + pen2);
          if (l > 0) m = std::min(m, prev[l - 1] + P.p1);
          if (l + 1 < nl) m = std::min(m, prev[l + 1] + P.p1);
          cur[l] = c[l] + m - mprev;
          t[l] += cur[l];
        }
        std::swap(prev, cur);
        x = nx, y = ny, p = q;
      }
    });
  }
  volume = {};

  Image out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float* t = total.data() + i * nl;
    std::size_t b = 0;
    for (std::size_t l = 1; l < nl; ++l)
      if (t[l] < t[b]) b = l;
    double l = static_cast<double>(b);
    // The parabola through the best label and its neighbours: its vertex, within half a label.
    if (b > 0 && b + 1 < nl) {
      const double den = t[b - 1] - 2.0 * t[b] + t[b + 1];
      if (den > 1e-12) l += std::clamp(0.5 * (t[b - 1] - t[b + 1]) / den, -0.5, 0.5);
    }
    out[i] = static_cast<float>(dmin + l * step);
  }
  return out;
}

}  // namespace

DisparityMap estimate_disparity(const LightField& lf, const DepthEstimateOptions& o) {
  if (lf.content() != Content::color)
    throw Error(ErrorKind::data, codes::depth_estimate, "",
                "a ray table has no views to estimate depth from");
  const DisparityGeometry dg = disparity_geometry(lf.geometry(), lf.width(), lf.height());
  if (!(o.step > 0) || !std::isfinite(o.step) || !std::isfinite(o.disparity_min) ||
      !std::isfinite(o.disparity_max) || !(o.disparity_max > o.disparity_min))
    throw Error(ErrorKind::io, codes::usage, "",
                "the disparity range must be MIN < MAX and the step positive");
  const double span = (o.disparity_max - o.disparity_min) / o.step;
  if (span + 1 > kMaxDepthLabels)
    throw Error(ErrorKind::io, codes::usage, "",
                "the disparity range over the step gives " +
                    std::to_string(static_cast<long long>(span + 1)) + " labels, more than " +
                    std::to_string(kMaxDepthLabels));
  const int labels = static_cast<int>(std::floor(span + 1e-9)) + 1;
  const int w = lf.width(), h = lf.height();
  const int cols = lf.cols(), rows = lf.rows();
  const int c0 = cols / 2, r0 = rows / 2;
  if (cols * rows < 2)
    throw Error(ErrorKind::data, codes::depth_estimate, "", "one view: nothing to compare it with");

  Params P{kGradientWeight, kColourTruncation, kGradientTruncation, kOcclusionMargin, kGuidedRadius,
           kGuidedEps,      kPenaltyStep,      kPenaltyJump,        kPenaltyEdge,     kVisibilityTolerance};
  {
    // The gradient truncation follows the scene's contrast (a strongly textured scene needs a
    // larger one than a natural photograph).
    Image c = colour_planes(lf, r0 * cols + c0, 1), gx(static_cast<std::size_t>(w) * h);
    directional_gradient(c.data(), w, h, 1, 0, gx.data());
    for (float& v : gx) v = std::abs(v);
    auto q = gx.begin() + static_cast<std::ptrdiff_t>(0.75 * static_cast<double>(gx.size() - 1));
    std::nth_element(gx.begin(), q, gx.end());
    P.tau_g = std::max(kGradientTruncation, *q);
  }
  const int med_r = kMedianRadius;
  const float med_sigma = kMedianSigma;

  std::vector<std::pair<int, int>> offsets;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int dc = c - c0, dr = r - r0;
      if (dc == 0 && dr == 0) continue;
      if (dc == 0 || dr == 0) offsets.emplace_back(dc, dr);
    }
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const int threads = detail::thread_count(o.threads, labels);
  const double nv = static_cast<double>(offsets.size());
  // Memory, before any is spent: per view four planes and a visibility map, the centre's
  // planes, the cost volume and its aggregate (a float per pixel and label each), and per thread
  // the slice's scratch (about 24 maps).
  {
    const double maps = 5.0 * nv + 16 + 24.0 * threads + 2.0 * labels;
    const double bytes = maps * static_cast<double>(n) * sizeof(float);
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0 && bytes > static_cast<double>(pages) * static_cast<double>(page))
      throw Error(ErrorKind::data, codes::limit, "",
                  "estimating depth needs about " +
                      std::to_string(static_cast<long long>(bytes / (1 << 20))) +
                      " MiB, more than this machine's memory (fewer --threads need less)");
  }

  double lo = o.disparity_min, hi = o.disparity_max;
  std::vector<Image> visibility;
  {
    // First pass, at half resolution and twice the step: the range the scene occupies and what
    // occludes what.
    const int factor = w >= 64 && h >= 64 ? 2 : 1;
    const double coarse_step = 2 * o.step;
    const int coarse_labels = static_cast<int>(std::floor((hi - lo) / coarse_step + 1e-9)) + 1;
    Image first;
    int fw = 0, fh = 0;
    {
      Level coarse = make_level(lf, offsets, dg.row_ratio, factor);
      fw = coarse.w;
      fh = coarse.h;
      Params pc = P;
      pc.gf_radius = std::max(1, P.gf_radius / factor);
      first = match(coarse, lo, coarse_step, std::max(2, coarse_labels), pc, nullptr, threads, "first pass",
                    o.progress);
    }
    {
      Image sorted = first;
      std::sort(sorted.begin(), sorted.end());
      const double q_lo = sorted[static_cast<std::size_t>(0.001 * static_cast<double>(sorted.size() - 1))];
      const double q_hi = sorted[static_cast<std::size_t>(0.999 * static_cast<double>(sorted.size() - 1))];
      const double margin_d = kRangePadding;
      lo = std::max(o.disparity_min, q_lo - margin_d);
      hi = std::min(o.disparity_max, q_hi + margin_d);
      if (hi - lo < 2 * o.step)
        lo = std::max(o.disparity_min, lo - o.step), hi = std::min(o.disparity_max, hi + o.step);
    }
    // Per view, the nearest disparity the first estimate projects onto each pixel. A transparent
    // centre pixel (alpha 0) holds nothing: its first-pass disparity is a guess and occludes
    // nothing.
    const std::uint8_t* centre_rgba =
        lf.rgba8().data() + static_cast<std::size_t>(r0 * cols + c0) * static_cast<std::size_t>(w) * h * 4;
    visibility.assign(offsets.size(), Image(n, -std::numeric_limits<float>::infinity()));
    detail::parallel_for(static_cast<int>(offsets.size()), threads, [&](int vi) {
      const auto [dc, dr] = offsets[static_cast<std::size_t>(vi)];
      Image& z = visibility[static_cast<std::size_t>(vi)];
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          if (centre_rgba[4 * (static_cast<std::size_t>(y) * w + x) + 3] == 0) continue;
          const float d = first[static_cast<std::size_t>(std::min(y / factor, fh - 1)) * fw +
                                std::min(x / factor, fw - 1)];
          const long tx = std::lround(x - d * dc), ty = std::lround(y - d * dg.row_ratio * dr);
          if (tx < 0 || ty < 0 || tx >= w || ty >= h) continue;
          float& t = z[static_cast<std::size_t>(ty) * w + static_cast<std::size_t>(tx)];
          t = std::max(t, d);
        }
    });
  }
  const int fine_labels = std::max(2, static_cast<int>(std::floor((hi - lo) / o.step + 1e-9)) + 1);
  Level full = make_level(lf, offsets, dg.row_ratio, 1);
  DisparityMap out;
  out.width = w;
  out.height = h;
  out.values = match(full, lo, o.step, fine_labels, P, &visibility, threads, "cost", o.progress);
  visibility = {};
  const Image& centre = full.centre;

  // Edge-aware smoothing: a weighted median over a window, weights from the centre view's
  // colour differences, keeps depth edges on colour edges and removes isolated wrong labels.
  if (med_r > 0) {
    const int r = med_r;
    const float sigma = med_sigma;
    Image smoothed(n);
    detail::parallel_for(
        h, o.threads,
        [&](int y) {
          std::vector<std::pair<float, float>> vw;
          vw.reserve(static_cast<std::size_t>((2 * r + 1) * (2 * r + 1)));
          for (int x = 0; x < w; ++x) {
            vw.clear();
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); ++yy)
              for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); ++xx) {
                const std::size_t j = static_cast<std::size_t>(yy) * w + xx;
                const float dc = (std::abs(centre[j] - centre[i]) + std::abs(centre[n + j] - centre[n + i]) +
                                  std::abs(centre[2 * n + j] - centre[2 * n + i])) *
                                 (1.0f / 3);
                vw.emplace_back(out.values[j], std::exp(-dc * dc / (2 * sigma * sigma)));
              }
            smoothed[i] = weighted_median(vw);
          }
        },
        [&](int done, int total_rows) {
          if (o.progress) o.progress("smooth", done, total_rows);
        });
    out.values.swap(smoothed);
  }
  return out;
}

std::vector<float> depth_from_centre_disparity(const LightField& lf, const DisparityMap& centre) {
  const DisparityGeometry dg = disparity_geometry(lf.geometry(), lf.width(), lf.height());
  const int w = lf.width(), h = lf.height(), cols = lf.cols(), rows = lf.rows();
  const int c0 = cols / 2, r0 = rows / 2;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<float> depth(n * static_cast<std::size_t>(cols * rows));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  detail::parallel_for(cols * rows, 0, [&](int v) {
    const int dc = v % cols - c0, dr = v / cols - r0;
    // Forward projection of every centre pixel; the nearer (larger disparity) wins a target.
    std::vector<float> disp(n, nan);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float d = centre.values[static_cast<std::size_t>(y) * w + x];
        const int tx = static_cast<int>(std::lround(x - d * dc));
        const int ty = static_cast<int>(std::lround(y - d * dg.row_ratio * dr));
        if (tx < 0 || ty < 0 || tx >= w || ty >= h) continue;
        float& t = disp[static_cast<std::size_t>(ty) * w + tx];
        if (std::isnan(t) || d > t) t = d;
      }
    // Holes are what the centre does not see: background revealed beside a near edge. Each
    // takes the farther of its nearest neighbours along the row.
    for (int y = 0; y < h; ++y) {
      float* row = disp.data() + static_cast<std::size_t>(y) * w;
      for (int x = 0; x < w; ++x) {
        if (!std::isnan(row[x])) continue;
        int l = x - 1, r = x + 1;
        while (l >= 0 && std::isnan(row[l])) --l;
        while (r < w && std::isnan(row[r])) ++r;
        float a = l >= 0 ? row[l] : nan, b = r < w ? row[r] : nan;
        float fill = std::isnan(a) ? b : std::isnan(b) ? a : std::min(a, b);
        for (int k = x; k < (r < w ? r : w); ++k) row[k] = fill;
        x = r - 1;
      }
    }
    float* out = depth.data() + static_cast<std::size_t>(v) * n;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isnan(disp[i])) {
        out[i] = nan;
        continue;
      }
      const double z = depth_from_disparity(dg, disp[i]);
      // Beyond infinity (behind the cameras) is no depth this geometry can hold: unknown.
      out[i] = z > 0 ? static_cast<float>(z) : (std::isinf(z) ? std::numeric_limits<float>::infinity() : nan);
    }
  });
  return depth;
}

}  // namespace lightshop::lightfield
