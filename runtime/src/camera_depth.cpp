#include "lightshop/runtime/camera_depth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bindings.h"
#include "camera_ray.h"
#include "lightshop/input/write_file.h"
#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/depth.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/image_codec.h"
#include "lightshop/lightfield/sampler.h"
#include "lightshop/runtime/error.h"

namespace lightshop::runtime {
namespace {

using detail::camera_ray;
using detail::CameraRay;
constexpr double kNone = std::numeric_limits<double>::infinity();

const scene::Camera& camera_of(const scene::Scene& scene, int camera) {
  static const scene::Camera fallback;
  return camera >= 0 && camera < static_cast<int>(scene.cameras.size()) ? scene.cameras[size_t(camera)]
                                                                        : fallback;
}

scene::CameraFrame frame_of(const scene::Camera& camera, int width, int height) {
  return scene::camera_frame(camera, static_cast<double>(width) / height);
}

lightfield::Vec3 apply(const scene::Mat4& m, const scene::Vec3& v, double w) {
  double o[3];
  for (int r = 0; r < 3; ++r)
    o[r] = m[r * 4] * v[0] + m[r * 4 + 1] * v[1] + m[r * 4 + 2] * v[2] + m[r * 4 + 3] * w;
  return {o[0], o[1], o[2]};
}

}  // namespace

std::optional<CameraDepth> CameraDepth::load(const scene::Scene& scene, const std::vector<int>& ids,
                                             DiagnosticList& diagnostics) {
  CameraDepth out;
  bool loaded_all = true;
  for (int id : ids) {
    std::optional<lightfield::LightField> lf = bindings::load_lightfield(&scene, id, diagnostics);
    if (!lf) {
      loaded_all = false;
      continue;
    }
    if (!bindings::depth_problem(*lf).empty()) continue;
    Source s;
    s.data = std::move(*lf);
    if (id >= 0 && id < static_cast<int>(scene.lightfields.size())) {
      const scene::LightFieldRef& ref = scene.lightfields[size_t(id)];
      s.to_local = scene::inverse(ref.transform).value_or(scene::identity());
      s.sampling = ref.sampling;
      s.wrap = ref.wrap;
    } else {
      s.to_local = scene::identity();
    }
    out.sources_.push_back(std::move(s));
  }
  if (!loaded_all) return std::nullopt;
  if (out.sources_.empty()) {
    Diagnostic& d = diagnostics.error(codes::lightfield_depth, Span{},
                                      "no light field the program samples has depth, so there is no depth to "
                                      "focus at or write");
    d.notes.push_back({Span{}, false, bindings::kDepthHelp});
    return std::nullopt;
  }
  return out;
}

double CameraDepth::at(const scene::Scene& scene, int camera, int width, int height, int x, int y) const {
  return at(camera_of(scene, camera), width, height, x, y);
}

double CameraDepth::at(const scene::Camera& camera, int width, int height, int x, int y) const {
  const CameraRay r = camera_ray(frame_of(camera, width, height), width, height, x, y);
  double nearest = kNone;
  for (const Source& s : sources_) {
    const lightfield::Ray local{apply(s.to_local, r.pos, 1), apply(s.to_local, r.dir, 0)};
    const double t = lightfield::sample_depth(s.data, local, s.sampling, s.wrap);
    if (t > 0 && t < nearest) nearest = t;
  }
  return nearest;
}

DepthImage CameraDepth::image(const scene::Scene& scene, int camera, int width, int height) const {
  DepthImage out;
  out.width = width;
  out.height = height;
  out.depth.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  for (int row = 0; row < height; ++row)
    for (int x = 0; x < width; ++x)
      out.depth[static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(x)] =
          static_cast<float>(at(scene, camera, width, height, x, height - 1 - row));
  return out;
}

double CameraDepth::focal_distance(const scene::Scene& scene, int camera, int width, int height, int x, int y,
                                   double depth) {
  return focal_distance(camera_of(scene, camera), width, height, x, y, depth);
}

std::optional<CameraDepth::Focus> CameraDepth::focus(scene::Camera& camera, int width, int height, int x,
                                                     int y) const {
  const double t = at(camera, width, height, x, y);
  if (!std::isfinite(t)) return std::nullopt;
  const Focus f{t, focal_distance(camera, width, height, x, y, t)};
  set_focal_distance(camera, f.distance);
  return f;
}

void set_focal_distance(scene::Camera& camera, double distance) {
  if (camera.form == scene::Camera::Form::LookAt)
    camera.focus_distance = distance;
  else
    camera.focal_distance = distance;
}

void write_depth_image(const DepthImage& depth, const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (std::string why = input::output_problem(path); !why.empty())
    throw Error(codes::image_write, path.string() + ": " + why, 2);
  if (ext == ".pfm") {
    try {
      lightfield::write_pfm(path, depth.width, depth.height, depth.depth);
    } catch (const lightfield::Error& e) {
      throw Error(codes::image_write, path.string() + ": cannot write the depth: " + e.what(), 2);
    }
    return;
  }
  if (ext != ".exr")
    throw Error(codes::image_write, path.string() + ": a depth map is written as .exr or .pfm", 2);
  const std::filesystem::path destination = input::output_destination(path);
  const std::filesystem::path tmp = input::temporary_sibling(destination);
  namespace codec = lightfield::codec;
  codec::WriteSpec spec;
  spec.width = depth.width;
  spec.height = depth.height;
  spec.channels = 1;
  spec.sample = codec::Sample::f32;
  spec.pixels = codec::Sample::f32;
  spec.attributes.emplace_back("compression", "zip");
  const codec::Outcome done = codec::write(tmp, spec, depth.depth.data());
  std::error_code ec;
  if (done.status != codec::Status::ok) {
    std::filesystem::remove(tmp, ec);
    throw Error(
        codes::image_write,
        path.string() + ": cannot write the depth" + (done.message.empty() ? "" : ": " + done.message), 2);
  }
  std::filesystem::rename(tmp, destination, ec);
  if (const std::error_code renamed = ec) {
    std::filesystem::remove(tmp, ec);
    throw Error(codes::image_write, path.string() + ": cannot write the depth: " + renamed.message(), 2);
  }
}

Image rgbd_image(const Image& colour, const DepthImage& depth) {
  Image out;
  out.width = colour.width * 2;
  out.height = colour.height;
  out.rgba.assign(static_cast<size_t>(out.width) * static_cast<size_t>(out.height) * 4, 0.0f);
  double near = kNone, far = 0;
  for (float d : depth.depth)
    if (std::isfinite(d)) near = std::min(near, double(d)), far = std::max(far, double(d));
  for (int y = 0; y < colour.height; ++y)
    for (int x = 0; x < colour.width; ++x) {
      const float* c = colour.pixel(x, y);
      float* left =
          &out.rgba[(static_cast<size_t>(y) * static_cast<size_t>(out.width) + static_cast<size_t>(x)) * 4];
      // Premultiplied colour over black: the same colour, opaque.
      left[0] = c[0], left[1] = c[1], left[2] = c[2], left[3] = 1.0f;
      const float d =
          depth.depth[static_cast<size_t>(y) * static_cast<size_t>(depth.width) + static_cast<size_t>(x)];
      double v = 0;
      if (std::isfinite(d)) v = far > near ? (1.0 / d - 1.0 / far) / (1.0 / near - 1.0 / far) : 1.0;
      // The code value in the file; the image holds linear colour, which the writer encodes.
      const auto code = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
      const float linear = lightfield::srgb8_to_linear(code);
      float* right = left + static_cast<size_t>(colour.width) * 4;
      right[0] = right[1] = right[2] = linear;
      right[3] = 1.0f;
    }
  return out;
}

}  // namespace lightshop::runtime
