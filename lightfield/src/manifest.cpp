#include "lightshop/lightfield/manifest.h"

#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "lightshop/input/read_file.h"
#include "lightshop/input/toml_bounds.h"
#include "lightshop/lightfield/error.h"

namespace lightshop::lightfield {
namespace {

class Reader {
 public:
  Reader(const toml::table& t, const std::string& file) : table_(t), file_(file) {}

  [[noreturn]] void fail(const char* code, const toml::node* node, const std::string& msg) const {
    int line = 0, col = 0;
    if (node) {
      line = static_cast<int>(node->source().begin.line);
      col = static_cast<int>(node->source().begin.column);
    }
    throw Error(ErrorKind::data, code, file_, msg, line, col);
  }

  const toml::node* get(const char* key) {
    seen_.insert(key);
    return table_.get(key);
  }

  std::string string(const char* key, const std::string& def, bool required = false) {
    const toml::node* n = get(key);
    if (!n) {
      if (required) fail(codes::manifest_key, nullptr, std::string("missing key `") + key + "`");
      return def;
    }
    if (!n->is_string()) fail(codes::manifest_type, n, std::string("`") + key + "` must be a string");
    return n->as_string()->get();
  }

  double number(const char* key, double def) {
    const toml::node* n = get(key);
    if (!n) return def;
    return as_number(n, key);
  }

  double as_number(const toml::node* n, const std::string& key) const {
    double v = 0;
    if (n->is_floating_point())
      v = n->as_floating_point()->get();
    else if (n->is_integer())
      v = static_cast<double>(n->as_integer()->get());
    else
      fail(codes::manifest_type, n, "`" + key + "` must be a number");
    if (!std::isfinite(v)) fail(codes::manifest_value, n, "`" + key + "` must be finite");
    return v;
  }

  const toml::array* array(const char* key, std::size_t size, bool required) {
    const toml::node* n = get(key);
    if (!n) {
      if (required) fail(codes::manifest_key, nullptr, std::string("missing key `") + key + "`");
      return nullptr;
    }
    const toml::array* a = n->as_array();
    if (!a || a->size() != size)
      fail(codes::manifest_type, n,
           std::string("`") + key + "` must be an array of " + std::to_string(size) + " numbers");
    return a;
  }

  Vec2 vec2(const char* key, Vec2 def) {
    const toml::array* a = array(key, 2, false);
    if (!a) return def;
    return {as_number(a->get(0), key), as_number(a->get(1), key)};
  }

  Vec3 vec3(const char* key, Vec3 def) {
    const toml::array* a = array(key, 3, false);
    if (!a) return def;
    return {as_number(a->get(0), key), as_number(a->get(1), key), as_number(a->get(2), key)};
  }

  void check_unknown() const {
    for (auto&& [k, v] : table_) {
      if (!seen_.count(std::string(k.str())))
        fail(codes::manifest_key, &v, "unknown key `" + std::string(k.str()) + "`");
    }
  }

  const toml::table& table() const { return table_; }

 private:
  const toml::table& table_;
  const std::string& file_;
  std::set<std::string> seen_;
};

std::string fmt_double(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string fmt_vec2(Vec2 v) {
  return "[" + fmt_double(v.x) + ", " + fmt_double(v.y) + "]";
}
std::string fmt_vec3(Vec3 v) {
  return "[" + fmt_double(v.x) + ", " + fmt_double(v.y) + ", " + fmt_double(v.z) + "]";
}
std::string fmt_string(const std::string& s) {
  std::ostringstream os;
  os << toml::value<std::string>(s);
  return os.str();
}

}  // namespace

// The view-count rule (lightfield.h); here for the same reason as geometry_problem below.
std::string view_count_problem(long long cols, long long rows, int layers_per_view) {
  if (cols < 1 || rows < 1 || cols > kMaxViewsPerSide || rows > kMaxViewsPerSide)
    return "view counts " + std::to_string(cols) + "x" + std::to_string(rows) + " outside 1.." +
           std::to_string(kMaxViewsPerSide);
  if (cols * rows * layers_per_view <= kMaxViews) return "";
  if (layers_per_view == 1)
    return std::to_string(cols * rows) + " views exceed the limit of " + std::to_string(kMaxViews);
  return std::to_string(cols * rows) + " views of a ray table (" + std::to_string(layers_per_view) +
         " layers each, " + std::to_string(cols * rows * layers_per_view) + " in all) exceed the limit of " +
         std::to_string(kMaxViews) + " layers: a ray table holds at most " +
         std::to_string(kMaxViews / layers_per_view) + " views";
}

// The geometry rule every reader and writer applies (lightfield.h); here, with the manifest, because
// the page's WebAssembly build compiles the manifest reader and not the rest of the library.
std::optional<GeometryProblem> geometry_problem(const Geometry& g) {
  auto finite = [](std::initializer_list<double> v) {
    for (double x : v)
      if (!std::isfinite(x)) return false;
    return true;
  };
  if (g.parameterization == Parameterization::two_plane) {
    const TwoPlane& t = g.two_plane;
    const std::pair<const char*, bool> values[] = {{"uv_min", finite({t.uv_min.x, t.uv_min.y})},
                                                   {"uv_max", finite({t.uv_max.x, t.uv_max.y})},
                                                   {"uv_z", finite({t.uv_z})},
                                                   {"st_min", finite({t.st_min.x, t.st_min.y})},
                                                   {"st_max", finite({t.st_max.x, t.st_max.y})},
                                                   {"st_z", finite({t.st_z})}};
    for (const auto& [key, ok] : values)
      if (!ok) return GeometryProblem{key, "`" + std::string(key) + "` must be finite"};
    if (!(t.st_max.x > t.st_min.x) || !(t.st_max.y > t.st_min.y))
      return GeometryProblem{"st_max", "`st_max` must exceed `st_min` in x and y"};
    if (t.uv_max.x < t.uv_min.x || t.uv_max.y < t.uv_min.y)
      return GeometryProblem{"uv_max", "`uv_max` must not be below `uv_min`"};
    // Camera positions are spread from uv_min to uv_max: with several views along an axis the
    // span must be positive (the view spacing is divided by it), one view may sit at a point.
    if ((g.cols > 1 && !(t.uv_max.x > t.uv_min.x)) || (g.rows > 1 && !(t.uv_max.y > t.uv_min.y)))
      return GeometryProblem{
          "uv_max", "`uv_max` must exceed `uv_min` along every axis with more than one view (views are " +
                        std::to_string(g.cols) + "x" + std::to_string(g.rows) + ")"};
    if (t.uv_z == t.st_z) return GeometryProblem{"st_z", "`st_z` must differ from `uv_z`"};
    return std::nullopt;
  }
  const SpherePlane& s = g.sphere;
  if (!finite({s.center.x, s.center.y, s.center.z}))
    return GeometryProblem{"center", "`center` must be finite"};
  if (!(s.radius > 0) || !std::isfinite(s.radius))
    return GeometryProblem{"radius", "`radius` must be positive"};
  if (!(s.longitude.y > s.longitude.x) || s.longitude.y - s.longitude.x > 360 ||
      !finite({s.longitude.x, s.longitude.y}))
    return GeometryProblem{"longitude", "`longitude` must be [min, max] with 0 < max - min <= 360"};
  if (!(s.latitude.y >= s.latitude.x) || s.latitude.x < -90 || s.latitude.y > 90)
    return GeometryProblem{"latitude", "`latitude` must be [min, max] within -90..90"};
  if (!(s.image_extent.x > 0 && s.image_extent.y > 0) || !finite({s.image_extent.x, s.image_extent.y}))
    return GeometryProblem{"image_extent", "`image_extent` must be positive"};
  return std::nullopt;
}

Manifest parse_manifest(const std::string& text, const std::string& file, bool require_images) {
  if (auto deep = input::check_toml_depth(text))
    throw Error(ErrorKind::data, codes::limit, file, deep->message, static_cast<int>(deep->line),
                static_cast<int>(deep->column));
  toml::table table;
  try {
    table = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw Error(ErrorKind::data, codes::manifest_syntax, file, std::string(e.description()),
                static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column));
  }
  Reader r(table, file);
  Manifest m;
  Geometry& g = m.geometry;

  const toml::node* pnode = r.get("parameterization");
  if (!pnode) r.fail(codes::manifest_key, nullptr, "missing key `parameterization`");
  if (!pnode->is_string()) r.fail(codes::manifest_type, pnode, "`parameterization` must be a string");
  std::string p = pnode->as_string()->get();
  if (p == "two-plane")
    g.parameterization = Parameterization::two_plane;
  else if (p == "sphere-plane")
    g.parameterization = Parameterization::sphere_plane;
  else
    r.fail(codes::manifest_value, pnode,
           "`parameterization` must be \"two-plane\" or \"sphere-plane\", found \"" + p + "\"");

  if (const toml::node* c = r.get("content")) {
    if (!c->is_string()) r.fail(codes::manifest_type, c, "`content` must be a string");
    std::string v = c->as_string()->get();
    if (std::optional<Content> content = modes::parse<Content>(v))
      m.content = *content;
    else
      r.fail(codes::manifest_value, c, "`content` must be " + modes::choices<Content>());
  }

  const toml::array* views = r.array("views", 2, true);
  long long vc[2];
  for (int i = 0; i < 2; ++i) {
    const toml::node* n = views->get(static_cast<std::size_t>(i));
    if (!n->is_integer()) r.fail(codes::manifest_type, n, "`views` must hold two integers");
    vc[i] = n->as_integer()->get();
    if (vc[i] < 1 || vc[i] > kMaxViewsPerSide)
      r.fail(codes::manifest_value, n,
             "`views` " + std::string(i == 0 ? "columns" : "rows") + " = " + std::to_string(vc[i]) +
                 " outside 1.." + std::to_string(kMaxViewsPerSide));
  }
  if (std::string problem = view_count_problem(vc[0], vc[1], m.content == Content::color ? 1 : 2);
      !problem.empty())
    r.fail(codes::manifest_value, views,
           "`views` " + std::to_string(vc[0]) + "x" + std::to_string(vc[1]) + ": " + problem);
  g.cols = static_cast<int>(vc[0]);
  g.rows = static_cast<int>(vc[1]);

  m.images = r.string("images", "", require_images);
  if (require_images && m.images.empty())
    r.fail(codes::manifest_value, table.get("images"), "`images` must not be empty");

  // Every placeholder must be known, and the names must tell the views apart.
  auto check_pattern = [&](const std::string& pattern, const char* key, bool allow_layer) {
    const toml::node* in = table.get(key);
    const std::string k = std::string("`") + key + "`";
    // Views live in the light field's folder (or below it): a pattern may not leave it.
    if (input::has_nul(pattern)) r.fail(codes::manifest_value, in, k + " must not contain a NUL character");
    if (pattern.front() == '/')
      r.fail(codes::manifest_value, in, k + " must be relative to the light field's folder, not absolute");
    for (std::size_t start = 0; start <= pattern.size();) {
      std::size_t slash = pattern.find('/', start);
      if (slash == std::string::npos) slash = pattern.size();
      if (pattern.compare(start, slash - start, "..") == 0 && slash - start == 2)
        r.fail(codes::manifest_value, in, k + " must stay inside the light field's folder (no `..`)");
      start = slash + 1;
    }
    bool has_row = false, has_col = false, has_index = false, has_layer = false;
    for (std::size_t i = pattern.find('{'); i != std::string::npos; i = pattern.find('{', i + 1)) {
      std::size_t close = pattern.find('}', i);
      if (close == std::string::npos) r.fail(codes::manifest_value, in, k + " has an unclosed `{`");
      std::string field = pattern.substr(i + 1, close - i - 1);
      std::string name = field.substr(0, field.find(':'));
      if (field.size() > name.size()) {
        std::string spec = field.substr(name.size() + 1);
        if (spec.size() < 2 || spec.size() > 3 || spec[0] != '0' ||
            spec.find_first_not_of("0123456789") != std::string::npos)
          r.fail(codes::manifest_value, in, k + ": the format of `{" + field + "}` must be `:0N`");
      }
      if (name == "row")
        has_row = true;
      else if (name == "col")
        has_col = true;
      else if (name == "index")
        has_index = true;
      else if (name == "layer")
        has_layer = true;
      else
        r.fail(codes::manifest_value, in,
               k + ": unknown placeholder `{" + field + "}` (row, col, index, layer)");
    }
    bool distinct = has_index || ((has_row || g.rows == 1) && (has_col || g.cols == 1));
    if (!distinct)
      r.fail(codes::manifest_value, in, k + " must contain {index}, or {row} and {col}, to name each view");
    if (allow_layer && m.content == Content::ray_table && !has_layer)
      r.fail(codes::manifest_value, in, k + " of a ray table must contain {layer} (pos, dir)");
    if (!allow_layer && has_layer)
      r.fail(codes::manifest_value, in, k + " names one map per view: no {layer}");
  };
  if (!m.images.empty()) check_pattern(m.images, "images", true);
  m.depth = r.string("depth", "");
  if (const toml::node* dn = table.get("depth")) {
    if (m.depth.empty()) r.fail(codes::manifest_value, dn, "`depth` must not be empty");
    if (m.content != Content::color) r.fail(codes::manifest_value, dn, "a ray table carries no depth");
    check_pattern(m.depth, "depth", false);
  }
  if (const toml::node* sn = r.get("depth_scale")) {
    m.depth_scale = r.as_number(sn, "depth_scale");
    if (!(m.depth_scale > 0)) r.fail(codes::manifest_value, sn, "`depth_scale` must be positive");
    if (m.depth.empty()) r.fail(codes::manifest_key, sn, "`depth_scale` without `depth`");
  }

  if (g.parameterization == Parameterization::two_plane) {
    TwoPlane& t = g.two_plane;
    t.uv_min = r.vec2("uv_min", t.uv_min);
    t.uv_max = r.vec2("uv_max", t.uv_max);
    t.uv_z = r.number("uv_z", t.uv_z);
    t.st_min = r.vec2("st_min", t.st_min);
    t.st_max = r.vec2("st_max", t.st_max);
    t.st_z = r.number("st_z", t.st_z);
  } else {
    SpherePlane& s = g.sphere;
    s.center = r.vec3("center", s.center);
    const toml::node* rn = r.get("radius");
    if (!rn) r.fail(codes::manifest_key, nullptr, "missing key `radius`");
    s.radius = r.as_number(rn, "radius");
    s.longitude = r.vec2("longitude", s.longitude);
    s.latitude = r.vec2("latitude", s.latitude);
    s.image_extent = r.vec2("image_extent", {s.radius, s.radius});
  }
  // The values one by one are checked above (finite numbers); together, by the rule every
  // writer shares (geometry_problem).
  if (std::optional<GeometryProblem> problem = geometry_problem(g)) {
    const toml::node* at = table.get(problem->key);
    if (!at && problem->key == "uv_max") at = table.get("uv_min");
    r.fail(codes::manifest_value, at, problem->message);
  }

  if (const toml::node* pm = r.get("premultiplied")) {
    if (!pm->is_boolean()) r.fail(codes::manifest_type, pm, "`premultiplied` must be true or false");
    m.premultiplied = pm->as_boolean()->get();
  }
  if (const toml::node* src = r.get("source")) {
    const toml::table* st = src->as_table();
    if (!st) r.fail(codes::manifest_type, src, "`source` must be a table");
    for (auto&& [k, v] : *st) {
      std::ostringstream os;
      v.visit([&](auto&& val) {
        if constexpr (toml::is_string<decltype(val)>)
          os << val.get();
        else if constexpr (toml::is_value<decltype(val)>)
          os << val;
        else
          r.fail(codes::manifest_type, &val, "`source` values must be plain values");
      });
      m.source[std::string(k.str())] = os.str();
    }
  }
  // Keys the packer writes into .lsf metadata; harmless in folders.
  r.get("encoding");
  r.get("image_size");
  r.check_unknown();
  return m;
}

Manifest read_manifest(const std::string& path) {
  // Only a regular file of at most 16 MiB (a manifest is a few hundred bytes): never a FIFO,
  // /dev/zero or a symlink loop.
  input::ReadResult read = input::read_regular_file(path, input::kMaxTextFileBytes);
  if (!read) {
    const char* code = read.status == input::ReadStatus::too_large ? codes::limit : codes::io;
    throw Error(ErrorKind::io, code, path, "cannot read the manifest: " + read.message);
  }
  return parse_manifest(read.text, path, true);
}

std::string format_manifest(const Manifest& m) {
  const Geometry& g = m.geometry;
  std::ostringstream o;
  o << "# LightShop light field (docs/lightfield-format.md)\n";
  o << "parameterization = \"" << to_string(g.parameterization) << "\"\n";
  if (m.content != Content::color) o << "content = \"" << to_string(m.content) << "\"\n";
  o << "views = [" << g.cols << ", " << g.rows << "]                        # columns, rows\n";
  if (!m.images.empty()) o << "images = " << fmt_string(m.images) << "\n";
  if (!m.depth.empty()) {
    o << "depth = " << fmt_string(m.depth) << "\n";
    if (m.depth_scale != 1) o << "depth_scale = " << fmt_double(m.depth_scale) << "\n";
  }
  if (g.parameterization == Parameterization::two_plane) {
    const TwoPlane& t = g.two_plane;
    o << "uv_min = " << fmt_vec2(t.uv_min) << "\n";
    o << "uv_max = " << fmt_vec2(t.uv_max) << "\n";
    o << "uv_z = " << fmt_double(t.uv_z) << "\n";
    o << "st_min = " << fmt_vec2(t.st_min) << "\n";
    o << "st_max = " << fmt_vec2(t.st_max) << "\n";
    o << "st_z = " << fmt_double(t.st_z) << "\n";
  } else {
    const SpherePlane& s = g.sphere;
    o << "center = " << fmt_vec3(s.center) << "\n";
    o << "radius = " << fmt_double(s.radius) << "\n";
    o << "longitude = " << fmt_vec2(s.longitude) << "           # degrees, column 0 first\n";
    o << "latitude = " << fmt_vec2(s.latitude) << "            # degrees, row 0 (top) at max\n";
    o << "image_extent = " << fmt_vec2(s.image_extent) << "\n";
  }
  if (m.premultiplied) o << "premultiplied = " << (*m.premultiplied ? "true" : "false") << "\n";
  if (!m.source.empty()) {
    o << "\n[source]\n";
    for (const auto& [k, v] : m.source) o << k << " = " << fmt_string(v) << "\n";
  }
  return o.str();
}

std::string view_file_name(const Manifest& m, int col, int row, int sublayer) {
  return pattern_file_name(m.images, m.geometry.cols, col, row, sublayer);
}

std::string depth_file_name(const Manifest& m, int col, int row) {
  return pattern_file_name(m.depth, m.geometry.cols, col, row, 0);
}

std::string pattern_file_name(const std::string& p, int cols, int col, int row, int sublayer) {
  std::string out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '{') {
      out += p[i];
      continue;
    }
    std::size_t close = p.find('}', i);
    if (close == std::string::npos) {
      out += p.substr(i);
      break;
    }
    std::string field = p.substr(i + 1, close - i - 1);
    std::string name = field, spec;
    if (auto colon = field.find(':'); colon != std::string::npos) {
      name = field.substr(0, colon);
      spec = field.substr(colon + 1);
    }
    std::string value;
    if (name == "row")
      value = std::to_string(row);
    else if (name == "col")
      value = std::to_string(col);
    else if (name == "index")
      value = std::to_string(row * cols + col);
    else if (name == "layer")
      value = sublayer == 0 ? "pos" : "dir";
    else
      value = "{" + field + "}";
    if (!spec.empty() && spec[0] == '0') {
      int width = std::atoi(spec.c_str() + 1);
      if (static_cast<int>(value.size()) < width)
        value = std::string(static_cast<std::size_t>(width) - value.size(), '0') + value;
    }
    out += value;
    i = close;
  }
  return out;
}

}  // namespace lightshop::lightfield
