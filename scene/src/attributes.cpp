// The modeling API's attributes and the scene writer (scene.h): what the C API, the Python
// package and scene files share, so that an attribute means one thing everywhere.
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <sstream>

#include "lightshop/scene/camera_attributes.h"
#include "lightshop/scene/scene.h"

namespace lightshop::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;

Mat4 axis_angle(const Vec3& a, double angle) {
  double c = std::cos(angle), s = std::sin(angle), k = 1.0 - c;
  return {c + a[0] * a[0] * k,
          a[0] * a[1] * k - a[2] * s,
          a[0] * a[2] * k + a[1] * s,
          0,
          a[1] * a[0] * k + a[2] * s,
          c + a[1] * a[1] * k,
          a[1] * a[2] * k - a[0] * s,
          0,
          a[2] * a[0] * k - a[1] * s,
          a[2] * a[1] * k + a[0] * s,
          c + a[2] * a[2] * k,
          0,
          0,
          0,
          0,
          1};
}

bool finite(std::span<const double> v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// A mode set by its GLSL integer (LiAttributeLF's numbers): one value of the table's.
template <modes::Mode E>
bool mode_number(std::span<const double> v, E& out) {
  if (v.size() != 1 || v[0] != std::floor(v[0]) || !(std::abs(v[0]) < 1e6)) return false;
  std::optional<E> m = modes::from_value<E>(static_cast<int>(v[0]));
  if (m) out = *m;
  return m.has_value();
}

// `0 (nearest) or 1 (quadralinear)`, from the table.
template <modes::Mode E>
std::string mode_numbers() {
  std::string out;
  const auto all = modes::options<E>();
  for (std::size_t i = 0; i < all.size(); ++i)
    out += (i == 0                ? ""
            : i + 1 == all.size() ? " or "
                                  : ", ") +
           std::to_string(modes::value(all[i].second)) + " (" + std::string(all[i].first) + ")";
  return out;
}

// A rotation matrix as `rotate`'s [angle, axis_x, axis_y, axis_z] in degrees.
std::array<double, 4> axis_angle_degrees(const Mat4& r) {
  const double cosine = std::clamp((r[0] + r[5] + r[10] - 1.0) / 2.0, -1.0, 1.0);
  const double angle = std::acos(cosine);
  Vec3 axis{r[9] - r[6], r[2] - r[8], r[4] - r[1]};
  double l = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (l < 1e-9) {
    // A half turn (or none): the axis from the diagonal, its signs from the symmetric part.
    axis = {std::sqrt(std::max(0.0, (r[0] + 1) / 2)), std::sqrt(std::max(0.0, (r[5] + 1) / 2)),
            std::sqrt(std::max(0.0, (r[10] + 1) / 2))};
    if (axis[0] >= axis[1] && axis[0] >= axis[2]) {
      if (r[1] < 0) axis[1] = -axis[1];
      if (r[2] < 0) axis[2] = -axis[2];
    } else if (axis[1] >= axis[2]) {
      if (r[1] < 0) axis[0] = -axis[0];
      if (r[6] < 0) axis[2] = -axis[2];
    } else {
      if (r[2] < 0) axis[0] = -axis[0];
      if (r[6] < 0) axis[1] = -axis[1];
    }
    l = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    if (l == 0) axis = {0, 0, 1}, l = 1;
  }
  return {angle * 180.0 / kPi, axis[0] / l, axis[1] / l, axis[2] / l};
}

}  // namespace

std::optional<Mat4> rotation(std::span<const double> v) {
  if (v.size() == 4) {
    const double l = std::sqrt(v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
    if (l == 0.0) return std::nullopt;
    return axis_angle({v[1] / l, v[2] / l, v[3] / l}, v[0] * kPi / 180.0);
  }
  if (v.size() != 3) return std::nullopt;
  // Euler angles about x, then y, then z (R = Rz·Ry·Rx).
  return multiply(
      axis_angle({0, 0, 1}, v[2] * kPi / 180.0),
      multiply(axis_angle({0, 1, 0}, v[1] * kPi / 180.0), axis_angle({1, 0, 0}, v[0] * kPi / 180.0)));
}

// The scene file's camera keys (camera_attributes(), the one table the parser, `lsrender --set` and
// the live window use) and the modeling API's one key more, a host's inverse view-projection.
const std::vector<std::string_view>& camera_attribute_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n = camera_attribute_keys();
    n.push_back("inverse_view_projection");
    return n;
  }();
  return names;
}

const std::vector<std::string_view>& lightfield_attribute_names() {
  static const std::vector<std::string_view> names = {"transform", "translate", "rotate",
                                                      "scale",     "sampling",  "wrap"};
  return names;
}

namespace {

// A host's inverse view-projection matrix (column-major, as GL keeps it) as an image-plane camera:
// the near plane's corners in world space, NDC (x, y, -1) through the inverse matrix.
std::string set_inverse_view_projection(Camera& camera, std::span<const double> v) {
  if (v.size() != 16) return "camera attribute `inverse_view_projection` needs 16 numbers";
  bool ok = true;
  auto unproject = [&](double x, double y) {
    double p[4];
    for (int row = 0; row < 4; ++row)
      p[row] = v[0 * 4 + row] * x + v[1 * 4 + row] * y + v[2 * 4 + row] * -1.0 + v[3 * 4 + row];
    if (p[3] == 0 || !std::isfinite(p[3])) ok = false;
    return Vec3{p[0] / p[3], p[1] / p[3], p[2] / p[3]};
  };
  Vec3 ll = unproject(-1, -1), lr = unproject(1, -1), ul = unproject(-1, 1);
  if (!ok) return "camera attribute `inverse_view_projection` maps the near plane to infinity";
  camera.form = Camera::Form::ImagePlane;
  camera.lower_left = ll;
  camera.right = {lr[0] - ll[0], lr[1] - ll[1], lr[2] - ll[2]};
  camera.up = {ul[0] - ll[0], ul[1] - ll[1], ul[2] - ll[2]};
  return "";
}

}  // namespace

std::string set_camera_attribute(Camera& camera, std::string_view a, std::span<const double> v) {
  if (!finite(v)) return "values of camera attribute `" + std::string(a) + "` must be finite";
  if (a == "inverse_view_projection") return set_inverse_view_projection(camera, v);
  const CameraAttribute* attribute = find_camera_attribute(a);
  if (!attribute) {
    std::string known;
    for (std::string_view n : camera_attribute_names()) known += (known.empty() ? "" : ", ") + std::string(n);
    return "unknown camera attribute `" + std::string(a) + "` (known: " + known + ")";
  }
  if (std::string problem = check_camera_value(*attribute, v); !problem.empty())
    return "camera attribute " + problem;
  // Setting a key of one form makes the camera that form, as writing it in a scene file does.
  if (attribute->form) camera.form = *attribute->form;
  // Both forms have `up` (an extent on the image plane, a direction for look-at): it is kept for
  // both, so that it means the same whether it is set before or after the form's other keys.
  if (a == "up") {
    camera.up = camera.up_direction = {v[0], v[1], v[2]};
    return "";
  }
  set_camera_value(camera, *attribute, v);
  return "";
}

std::string set_lightfield_attribute(LightFieldRef& lf, std::string_view a, std::span<const double> v) {
  const std::string name(a);
  if (!finite(v)) return "values of light-field attribute `" + name + "` must be finite";
  const std::string count = " (" + std::to_string(v.size()) + " numbers given)";
  Mat4 m = identity();
  if (a == "transform") {
    if (v.size() != 16) return "light-field attribute `transform` needs 16 numbers" + count;
    for (int i = 0; i < 16; ++i) m[i] = v[i];
    if (!inverse(m)) return "the transform is singular (it has no inverse)";
    lf.transform = m;
    lf.parts.reset();  // a matrix: no parts for tracks to animate
  } else if (a == "translate") {
    if (v.size() != 3) return "light-field attribute `translate` needs 3 numbers" + count;
    m[3] = v[0], m[7] = v[1], m[11] = v[2];
    lf.transform = multiply(m, lf.transform);
    if (lf.parts) lf.parts->t = multiply(m, lf.parts->t);  // T' · T · R · S: still its parts
  } else if (a == "scale") {
    if (v.size() != 1 && v.size() != 3) return "light-field attribute `scale` needs 1 or 3 numbers" + count;
    double x = v[0], y = v.size() == 3 ? v[1] : v[0], z = v.size() == 3 ? v[2] : v[0];
    if (x == 0 || y == 0 || z == 0) return "`scale` must not be zero (the transform would be singular)";
    m[0] = x, m[5] = y, m[10] = z;
    lf.transform = multiply(m, lf.transform);
    lf.parts.reset();
  } else if (a == "rotate") {
    std::optional<Mat4> r = rotation(v);
    if (!r)
      return "`rotate` needs [x, y, z] Euler angles or [angle, axis_x, axis_y, axis_z] with a non-zero axis, "
             "in degrees" +
             count;
    lf.transform = multiply(*r, lf.transform);
    lf.parts.reset();
  } else if (a == "sampling") {
    if (!mode_number(v, lf.sampling)) return "`sampling` is " + mode_numbers<Sampling>();
  } else if (a == "wrap") {
    if (!mode_number(v, lf.wrap)) return "`wrap` is " + mode_numbers<Wrap>();
  } else {
    std::string known;
    for (std::string_view n : lightfield_attribute_names())
      known += (known.empty() ? "" : ", ") + std::string(n);
    return "unknown light-field attribute `" + name + "` (known: " + known + ")";
  }
  return "";
}

std::string to_toml(const Scene& scene, const std::filesystem::path& folder) {
  auto array = [](std::span<const double> v) {
    toml::array a;
    for (double x : v) a.push_back(x);
    return a;
  };
  toml::array cameras;
  for (const Camera& c : scene.cameras) {
    toml::table t;
    if (!c.name.empty()) t.insert("name", c.name);
    // The keys of the camera's form, from the one table of camera attributes.
    for (const CameraAttribute& a : camera_attributes()) {
      if (a.form && *a.form != c.form) continue;  // no form: `up`, which both forms have
      std::optional<std::vector<double>> v = written_camera_value(c, a);
      if (!v) continue;
      if (a.components == 3)
        t.insert(a.key, array(*v));
      else
        t.insert(a.key, v->front());
    }
    cameras.push_back(std::move(t));
  }
  toml::array lightfields;
  for (const LightFieldRef& lf : scene.lightfields) {
    toml::table t;
    if (!lf.name.empty()) t.insert("name", lf.name);
    std::filesystem::path path = lf.path.empty() ? std::filesystem::path(lf.path_text) : lf.path;
    if (path.is_absolute() && !folder.empty()) {
      std::error_code ec;
      std::filesystem::path relative = std::filesystem::relative(path, std::filesystem::absolute(folder), ec);
      if (!ec && !relative.empty()) path = relative;
    }
    t.insert("path", path.generic_string());
    if (lf.format != ImportFormat::None) t.insert("format", std::string(to_string(lf.format)));
    t.insert("sampling", std::string(modes::name(lf.sampling)));
    t.insert("wrap", std::string(modes::name(lf.wrap)));
    if (lf.parts && multiply(lf.parts->t, multiply(lf.parts->r, lf.parts->s)) == lf.transform) {
      // As translate, rotate and scale, which tracks animate.
      if (lf.parts->t != identity())
        t.insert("translate", array(std::array{lf.parts->t[3], lf.parts->t[7], lf.parts->t[11]}));
      if (lf.parts->r != identity()) t.insert("rotate", array(axis_angle_degrees(lf.parts->r)));
      if (lf.parts->s != identity())
        t.insert("scale", array(std::array{lf.parts->s[0], lf.parts->s[5], lf.parts->s[10]}));
    } else if (lf.transform != identity()) {
      t.insert("transform", array(lf.transform));
    }
    lightfields.push_back(std::move(t));
  }
  toml::table uniforms;
  for (const UniformValue& u : scene.uniforms) {
    if (u.is_bool && u.values.size() == 1) {
      uniforms.insert(u.name, u.values[0] != 0.0);
    } else if (u.values.size() == 1) {
      if (u.all_integers)
        uniforms.insert(u.name, static_cast<int64_t>(std::llround(u.values[0])));
      else
        uniforms.insert(u.name, u.values[0]);
    } else {
      toml::array a;
      for (double x : u.values) {
        if (u.all_integers)
          a.push_back(static_cast<int64_t>(std::llround(x)));
        else
          a.push_back(x);
      }
      uniforms.insert(u.name, std::move(a));
    }
  }
  toml::array tracks;
  for (const Track& track : scene.tracks) {
    const TrackSpec& spec = track.spec;
    toml::table t;
    if (spec.camera) t.insert("camera", *spec.camera);
    if (spec.lightfield) t.insert("lightfield", *spec.lightfield);
    if (spec.uniform) t.insert("uniform", *spec.uniform);
    if (!spec.attribute.empty()) t.insert("attribute", spec.attribute);
    if (!spec.path.empty()) t.insert("path", spec.path);
    if (!spec.interpolation.empty()) t.insert("interpolation", spec.interpolation);
    for (const auto& [name, value] : spec.parameters) {
      if (value.first.size() == 1)
        t.insert(name, value.first.front());
      else
        t.insert(name, array(value.first));
    }
    if (!spec.keys.empty()) {
      toml::array keys;
      for (const TrackSpec::Key& k : spec.keys) {
        toml::table key;
        key.insert("time", k.time);
        if (k.value.size() == 1)
          key.insert("value", k.value.front());
        else
          key.insert("value", array(k.value));
        keys.push_back(std::move(key));
      }
      t.insert("keys", std::move(keys));
    }
    tracks.push_back(std::move(t));
  }
  toml::table root;
  if (!cameras.empty()) root.insert("camera", std::move(cameras));
  if (!lightfields.empty()) root.insert("lightfield", std::move(lightfields));
  if (!uniforms.empty()) root.insert("uniforms", std::move(uniforms));
  if (!tracks.empty()) root.insert("track", std::move(tracks));
  std::ostringstream out;
  out << root << "\n";
  return out.str();
}

}  // namespace lightshop::scene
