#include "lightshop/lightfield/depth_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "lightshop/lightfield/depth.h"
#include "lightshop/lightfield/error.h"
#include "parallel.h"

namespace lightshop::lightfield {
namespace {

using Image = std::vector<float>;

// Tuned on the HCI scene (docs/depth.md, "Estimating depth"): each was varied alone around the
// others and kept where BadPix(0.07) and MSE were lowest together.
constexpr int kGuidedRadius = 4;            // guided filter window (2r+1 pixels a side)
constexpr float kGuidedEps = 1e-4f;         // its regulariser, in grey-value variance
constexpr float kOcclusionMargin = 0.003f;  // grey-value difference a half-arm must win by
constexpr int kMedianRadius = 6;            // weighted median window (2r+1 a side)
constexpr float kMedianSigma = 0.05f;       // its grey-difference weight scale

// One view of the cross: its image and its offset from the centre in camera steps.
struct ArmView {
  const float* image;
  int dc, dr;
};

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

// He, Sun and Tang's guided filter (ECCV 2010) with a grey guide: the cost slice `p` smoothed
// where the guide is smooth, kept apart across its edges.
struct GuidedFilter {
  int w, h, r;
  float eps;
  Image mean_i, var_i;
  GuidedFilter(const Image& guide, int w_, int h_, int r_, float eps_) : w(w_), h(h_), r(r_), eps(eps_) {
    const std::size_t n = static_cast<std::size_t>(w) * h;
    std::vector<float> tmp;
    Image ii(n);
    for (std::size_t i = 0; i < n; ++i) ii[i] = guide[i] * guide[i];
    mean_i.resize(n);
    var_i.resize(n);
    box_filter(guide.data(), mean_i.data(), w, h, r, tmp);
    box_filter(ii.data(), var_i.data(), w, h, r, tmp);
    for (std::size_t i = 0; i < n; ++i) var_i[i] -= mean_i[i] * mean_i[i];
  }
  struct Scratch {
    Image ip, mean_p, mean_ip, a, b;
    std::vector<float> tmp;
  };
  void apply(const Image& guide, Image& p, Scratch& s) const {
    const std::size_t n = static_cast<std::size_t>(w) * h;
    s.ip.resize(n);
    s.mean_p.resize(n);
    s.mean_ip.resize(n);
    s.a.resize(n);
    s.b.resize(n);
    for (std::size_t i = 0; i < n; ++i) s.ip[i] = guide[i] * p[i];
    box_filter(p.data(), s.mean_p.data(), w, h, r, s.tmp);
    box_filter(s.ip.data(), s.mean_ip.data(), w, h, r, s.tmp);
    for (std::size_t i = 0; i < n; ++i) {
      const float cov = s.mean_ip[i] - mean_i[i] * s.mean_p[i];
      s.a[i] = cov / (var_i[i] + eps);
      s.b[i] = s.mean_p[i] - s.a[i] * mean_i[i];
    }
    box_filter(s.a.data(), s.mean_p.data(), w, h, r, s.tmp);
    box_filter(s.b.data(), s.mean_ip.data(), w, h, r, s.tmp);
    for (std::size_t i = 0; i < n; ++i) p[i] = s.mean_p[i] * guide[i] + s.mean_ip[i];
  }
};

// Grey value of a stored texel: the sRGB-encoded luma, so contrast is perceptual.
Image grey_view(const LightField& lf, int view) {
  const int w = lf.width(), h = lf.height();
  Image out(static_cast<std::size_t>(w) * h);
  std::span<const std::uint8_t> px = lf.rgba8();
  const std::uint8_t* p = px.data() + static_cast<std::size_t>(view) * w * h * 4;
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = (0.299f * p[4 * i] + 0.587f * p[4 * i + 1] + 0.114f * p[4 * i + 2]) / 255.0f;
  return out;
}

// Sum over the views of |I_v(p + shift) - I_c(p)|, the shift -d (dc, ratio dr) along one axis:
// the fractional part is the same for every pixel, so each row is a linear blend of two
// shifted rows.
void arm_cost(const Image& centre, const std::vector<ArmView>& views, double d, double ratio, int w, int h,
              float* out) {
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::fill(out, out + n, 0.0f);
  for (const ArmView& v : views) {
    if (v.dr == 0) {
      const double s = -d * v.dc;
      const int i0 = static_cast<int>(std::floor(s));
      const float f = static_cast<float>(s - i0);
      for (int y = 0; y < h; ++y) {
        const float* src = v.image + static_cast<std::size_t>(y) * w;
        const float* c = centre.data() + static_cast<std::size_t>(y) * w;
        float* o = out + static_cast<std::size_t>(y) * w;
        for (int x = 0; x < w; ++x) {
          const int xa = std::clamp(x + i0, 0, w - 1), xb = std::clamp(x + i0 + 1, 0, w - 1);
          o[x] += std::abs((1 - f) * src[xa] + f * src[xb] - c[x]);
        }
      }
    } else {
      const double s = -d * ratio * v.dr;
      const int i0 = static_cast<int>(std::floor(s));
      const float f = static_cast<float>(s - i0);
      for (int y = 0; y < h; ++y) {
        const float* ra = v.image + static_cast<std::size_t>(std::clamp(y + i0, 0, h - 1)) * w;
        const float* rb = v.image + static_cast<std::size_t>(std::clamp(y + i0 + 1, 0, h - 1)) * w;
        const float* c = centre.data() + static_cast<std::size_t>(y) * w;
        float* o = out + static_cast<std::size_t>(y) * w;
        for (int x = 0; x < w; ++x) o[x] += std::abs((1 - f) * ra[x] + f * rb[x] - c[x]);
      }
    }
  }
  const float inv = 1.0f / static_cast<float>(std::max<std::size_t>(1, views.size()));
  for (std::size_t i = 0; i < n; ++i) out[i] *= inv;
}

// Median of `values` weighted by `weights` (the value where the running weight passes half).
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
  const int centre_view = r0 * cols + c0;
  if (cols * rows < 2)
    throw Error(ErrorKind::data, codes::depth_estimate, "", "one view: nothing to compare it with");

  // Memory, before any is spent: the cross's grey views, and per thread the four half-arm costs,
  // two slices, the best-label records and the guided filter's scratch (about 16 maps).
  const int threads = detail::thread_count(o.threads, labels);
  {
    const double maps = (cols + rows + 4) + 16.0 * threads;
    const double bytes = maps * static_cast<double>(w) * h * sizeof(float);
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0 && bytes > static_cast<double>(pages) * static_cast<double>(page))
      throw Error(ErrorKind::data, codes::limit, "",
                  "estimating depth needs about " +
                      std::to_string(static_cast<long long>(bytes / (1 << 20))) +
                      " MiB, more than this machine's memory (fewer --threads need less)");
  }
  // The cross: the centre row and the centre column, split into four half-arms.
  Image centre = grey_view(lf, centre_view);
  std::vector<Image> images;
  images.reserve(static_cast<std::size_t>(cols + rows));
  std::vector<ArmView> arms[4];  // left, right, up, down
  for (int c = 0; c < cols; ++c)
    if (c != c0) {
      images.push_back(grey_view(lf, r0 * cols + c));
      arms[c < c0 ? 0 : 1].push_back({images.back().data(), c - c0, 0});
    }
  for (int r = 0; r < rows; ++r)
    if (r != r0) {
      images.push_back(grey_view(lf, r * cols + c0));
      arms[r < r0 ? 2 : 3].push_back({images.back().data(), 0, r - r0});
    }
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const GuidedFilter gf(centre, w, h, kGuidedRadius, kGuidedEps);

  struct Best {
    Image cost, before, after;
    std::vector<int> label;
  };
  std::vector<Best> best(static_cast<std::size_t>(threads));
  std::mutex progress_mutex;
  int done = 0;
  auto slice = [&](int l, Image& out, std::vector<Image>& arm_buf, GuidedFilter::Scratch& scratch) {
    const double d = o.disparity_min + l * o.step;
    for (int a = 0; a < 4; ++a) {
      arm_buf[static_cast<std::size_t>(a)].resize(n);
      if (!arms[a].empty())
        arm_cost(centre, arms[a], d, dg.row_ratio, w, h, arm_buf[static_cast<std::size_t>(a)].data());
    }
    out.resize(n);
    // Occlusion: a point hidden from one side of the cross is seen from the other. The cost is
    // the mean over the whole cross, unless the better half of each axis matches clearly better
    // (by more than kOcclusionMargin): then the point is taken to be occluded in the other half.
    const bool hv = !arms[0].empty() || !arms[1].empty(), vv = !arms[2].empty() || !arms[3].empty();
    for (std::size_t i = 0; i < n; ++i) {
      auto axis = [&](int a, int b, bool& any) {
        const bool ha = !arms[a].empty(), hb = !arms[b].empty();
        any = ha || hb;
        const float ca = arm_buf[static_cast<std::size_t>(a)][i],
                    cb = arm_buf[static_cast<std::size_t>(b)][i];
        const float mean = ha && hb ? 0.5f * (ca + cb) : ha ? ca : cb;
        const float better = ha && hb ? std::min(ca, cb) : mean;
        return std::pair{mean, better};
      };
      bool any_h = false, any_v = false;
      auto [mh, bh] = axis(0, 1, any_h);
      auto [mv, bv] = axis(2, 3, any_v);
      const float k = hv && vv ? 0.5f : 1.0f;
      const float all = k * ((any_h ? mh : 0) + (any_v ? mv : 0));
      const float halves = k * ((any_h ? bh : 0) + (any_v ? bv : 0));
      out[i] = std::min(all, halves + kOcclusionMargin);
    }
    gf.apply(centre, out, scratch);
  };
  auto worker = [&](int t) {
    const int lo = labels * t / threads, hi = labels * (t + 1) / threads;
    Best& b = best[static_cast<std::size_t>(t)];
    b.cost.assign(n, std::numeric_limits<float>::infinity());
    b.before.assign(n, std::numeric_limits<float>::infinity());
    b.after.assign(n, std::numeric_limits<float>::infinity());
    b.label.assign(n, -1);
    std::vector<Image> arm_buf(4);
    GuidedFilter::Scratch scratch;
    Image prev, cur;
    if (lo > 0) slice(lo - 1, prev, arm_buf, scratch);
    for (int l = lo; l < hi + (hi < labels ? 1 : 0); ++l) {
      slice(l, cur, arm_buf, scratch);
      for (std::size_t i = 0; i < n; ++i) {
        if (b.label[i] == l - 1) b.after[i] = cur[i];
        if (l < hi && cur[i] < b.cost[i]) {
          b.cost[i] = cur[i];
          b.label[i] = l;
          b.before[i] = prev.empty() ? std::numeric_limits<float>::infinity() : prev[i];
          b.after[i] = std::numeric_limits<float>::infinity();
        }
      }
      std::swap(prev, cur);
      if (o.progress && l < hi) {
        std::lock_guard lock(progress_mutex);
        o.progress("cost", ++done, labels);
      }
    }
  };
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
    worker(0);
    for (auto& t : pool) t.join();
  }
  DisparityMap out;
  out.width = w;
  out.height = h;
  out.values.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Best* b = &best[0];
    for (const Best& c : best)
      if (c.cost[i] < b->cost[i]) b = &c;
    double l = b->label[i];
    const double c0v = b->before[i], c1 = b->cost[i], c2 = b->after[i];
    // The parabola through the best label and its neighbours: its vertex, within half a label.
    if (std::isfinite(c0v) && std::isfinite(c2)) {
      const double den = c0v - 2 * c1 + c2;
      if (den > 1e-12) l += std::clamp(0.5 * (c0v - c2) / den, -0.5, 0.5);
    }
    out.values[i] = static_cast<float>(o.disparity_min + l * o.step);
  }

  // Edge-aware smoothing: a weighted median over a window, weights from the centre view's grey
  // differences, keeps depth edges on colour edges and removes isolated wrong labels.
  {
    const int r = kMedianRadius;
    const float sigma = kMedianSigma;
    Image smoothed(n);
    std::mutex pm;
    int rows_done = 0;
    detail::parallel_for(h, o.threads, [&](int y) {
      std::vector<std::pair<float, float>> vw;
      vw.reserve(static_cast<std::size_t>((2 * r + 1) * (2 * r + 1)));
      for (int x = 0; x < w; ++x) {
        vw.clear();
        const float g = centre[static_cast<std::size_t>(y) * w + x];
        for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); ++yy)
          for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); ++xx) {
            const std::size_t j = static_cast<std::size_t>(yy) * w + xx;
            const float dgrey = centre[j] - g;
            vw.emplace_back(out.values[j], std::exp(-dgrey * dgrey / (2 * sigma * sigma)));
          }
        smoothed[static_cast<std::size_t>(y) * w + x] = weighted_median(vw);
      }
      if (o.progress) {
        std::lock_guard lock(pm);
        o.progress("smooth", ++rows_done, h);
      }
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
