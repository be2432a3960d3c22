// lightshop._lightshop: the Python binding, a thin layer over the compiler, scene, light-field and
// runtime libraries. Everything it does is a call into them; the Python package (python/lightshop)
// adds the exceptions, the image type and the documentation.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/import_files.h"
#include "lightshop/input/read_file.h"
#include "lightshop/input/write_file.h"
#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/import.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/runtime/accumulate.h"
#include "lightshop/runtime/camera_depth.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/renderer.h"
#include "lightshop/runtime/video.h"
#include "lightshop/scene/animation.h"
#include "lightshop/scene/camera_attributes.h"
#include "lightshop/scene/contents.h"
#include "lightshop/scene/scene.h"

namespace py = pybind11;
namespace fs = std::filesystem;
namespace lfl = lightshop::lightfield;
namespace rt = lightshop::runtime;
namespace sc = lightshop::scene;
namespace cc = lightshop::compiler;
namespace modes = lightshop::modes;

namespace {

// ------------------------------------------------------------------ errors
// Raised as the Python classes of lightshop.errors, which carry the structured fields.
[[noreturn]] void raise_diagnostics(const char* kind, const std::vector<lightshop::Diagnostic>& diagnostics,
                                    const lightshop::SourceManager& sources) {
  py::object cls = py::module_::import("lightshop.errors").attr(kind);
  py::object json = py::module_::import("json").attr("loads")(lightshop::render_json(diagnostics, sources));
  PyErr_SetObject(cls.ptr(), cls(lightshop::render_human(diagnostics, sources), json["diagnostics"]).ptr());
  throw py::error_already_set();
}

// A value the renderer refuses, by the rule `lsrender --set` applies: lightshop.errors.SettingError
// (a ValueError) or, for a name the program or scene lacks, UnknownNameError (a KeyError), with the
// diagnostic's code (R0101, R0102, R0104, R0105).
[[noreturn]] void raise_refused(const std::string& code, const std::string& message) {
  const bool unknown = code == rt::codes::unknown_uniform || code == rt::codes::camera;
  py::object cls =
      py::module_::import("lightshop.errors").attr(unknown ? "UnknownNameError" : "SettingError");
  PyErr_SetObject(cls.ptr(), cls(message, code).ptr());
  throw py::error_already_set();
}

std::vector<double> numbers(py::handle values) {
  if (py::isinstance<py::bool_>(values)) return {values.cast<bool>() ? 1.0 : 0.0};
  if (py::isinstance<py::float_>(values) || py::isinstance<py::int_>(values)) return {values.cast<double>()};
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a) {
    PyErr_Clear();
    throw py::type_error("values must be numbers: a number, a sequence of numbers or an array");
  }
  return std::vector<double>(a.data(), a.data() + a.size());
}

// ------------------------------------------------------------------ light fields
lfl::Encoding encoding_from(const std::string& name) {
  lfl::Encoding e;
  if (!lfl::parse_encoding(name, e))
    throw py::value_error("unknown encoding `" + name + "` (rgba8, bc1, bc3, rgba16f, rgba32f)");
  return e;
}

// C-order strides of `shape` for elements of `size` bytes.
std::vector<py::ssize_t> c_strides(const std::vector<py::ssize_t>& shape, py::ssize_t size) {
  std::vector<py::ssize_t> strides(shape.size());
  for (size_t i = shape.size(); i-- > 0;) {
    strides[i] = size;
    size *= shape[i];
  }
  return strides;
}

// A read-only numpy view of `data` (C order) that keeps `owner` alive.
py::array view(py::dtype dtype, std::shared_ptr<const void> owner, const void* data,
               std::vector<py::ssize_t> shape) {
  auto* keep = new std::shared_ptr<const void>(std::move(owner));
  py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
  std::vector<py::ssize_t> strides = c_strides(shape, dtype.itemsize());
  py::array a(dtype, shape, strides, data, base);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

std::vector<py::ssize_t> view_shape(const lfl::LightField& l) {
  std::vector<py::ssize_t> shape = {l.rows(), l.cols()};
  if (l.layers_per_view() > 1) shape.push_back(l.layers_per_view());
  shape.insert(shape.end(), {l.height(), l.width(), 4});
  return shape;
}

py::array lightfield_views(const lfl::LightField& l) {
  auto owner = std::make_shared<lfl::LightField>(l);  // shares the payload, no copy
  const void* data = owner->payload().data();
  switch (l.encoding()) {
    case lfl::Encoding::rgba8:
      return view(py::dtype::of<uint8_t>(), owner, data, view_shape(l));
    case lfl::Encoding::rgba16f:
      return view(py::dtype("float16"), owner, data, view_shape(l));
    case lfl::Encoding::rgba32f:
      return view(py::dtype::of<float>(), owner, data, view_shape(l));
    default:
      throw py::value_error(std::string("a ") + lfl::to_string(l.encoding()) +
                            " light field has no per-texel views; use linear() for decoded colour");
  }
}

py::array lightfield_linear(const lfl::LightField& l) {
  auto owner = std::make_shared<lfl::LightField>(l);
  std::span<const float> f = owner->rgba32f();  // the payload itself for rgba32f, else decoded once
  return view(py::dtype::of<float>(), owner, f.data(), view_shape(l));
}

// The depth per view as [rows, cols, height, width] float32, read-only, no copy; None without.
py::object lightfield_depth(const lfl::LightField& l) {
  if (!l.has_depth()) return py::none();
  auto owner = std::make_shared<lfl::LightField>(l);  // shares the depth, no copy
  return view(py::dtype::of<float>(), owner, owner->depth().data(),
              {l.rows(), l.cols(), l.height(), l.width()});
}

// Sets (a copy of) the depth per view, checked as every entry point checks it
// (LightField::set_depth); None removes it.
void set_lightfield_depth(lfl::LightField& l, py::object values) {
  if (values.is_none()) {
    l.clear_depth();
    return;
  }
  auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a) throw py::type_error("depth must be a float array [rows, cols, height, width]");
  const std::vector<py::ssize_t> want = {l.rows(), l.cols(), l.height(), l.width()};
  if (a.ndim() != 4 || !std::equal(want.begin(), want.end(), a.shape()))
    throw py::value_error("depth must have the shape [rows, cols, height, width] = [" +
                          std::to_string(l.rows()) + ", " + std::to_string(l.cols()) + ", " +
                          std::to_string(l.height()) + ", " + std::to_string(l.width()) + "]");
  l.set_depth(std::vector<float>(a.data(), a.data() + a.size()), "depth");
}

lfl::TwoPlane two_plane(py::tuple uv_min, py::tuple uv_max, double uv_z, py::tuple st_min, py::tuple st_max,
                        double st_z) {
  lfl::TwoPlane t;
  t.uv_min = {uv_min[0].cast<double>(), uv_min[1].cast<double>()};
  t.uv_max = {uv_max[0].cast<double>(), uv_max[1].cast<double>()};
  t.st_min = {st_min[0].cast<double>(), st_min[1].cast<double>()};
  t.st_max = {st_max[0].cast<double>(), st_max[1].cast<double>()};
  t.uv_z = uv_z;
  t.st_z = st_z;
  // The rule a manifest is read by (one view: the uv span is checked again with the views).
  lfl::Geometry g;
  g.two_plane = t;
  if (std::optional<lfl::GeometryProblem> problem = lfl::geometry_problem(g))
    throw py::value_error(problem->message);
  return t;
}

// Bring-your-own views: [rows, cols, H, W, 4], uint8 (rgba8: sRGB-encoded premultiplied, as stored)
// or float32 (linear premultiplied). Borrowed without a copy when C-contiguous, else copied once.
lfl::LightField lightfield_from_numpy(py::array views, const lfl::TwoPlane& geometry, bool copy) {
  if (views.ndim() != 5 || views.shape(4) != 4)
    throw py::value_error("views must have the shape [rows, cols, height, width, 4]");
  lfl::Encoding encoding;
  if (views.dtype().is(py::dtype::of<uint8_t>()))
    encoding = lfl::Encoding::rgba8;
  else if (views.dtype().is(py::dtype::of<float>()))
    encoding = lfl::Encoding::rgba32f;
  else if (views.dtype().is(py::dtype("float16")))
    encoding = lfl::Encoding::rgba16f;
  else
    throw py::type_error(
        "views must be uint8 (sRGB-encoded premultiplied), float16 or float32 (linear premultiplied)");
  const int rows = static_cast<int>(views.shape(0)), cols = static_cast<int>(views.shape(1));
  const int h = static_cast<int>(views.shape(2)), w = static_cast<int>(views.shape(3));
  lfl::check_limits("<numpy>", cols, rows, w, h, 1);
  lfl::Geometry g;
  g.cols = cols;
  g.rows = rows;
  g.two_plane = geometry;
  // What lsfield would refuse to read is never built (nor packed, nor saved).
  if (std::optional<lfl::GeometryProblem> problem = lfl::geometry_problem(g))
    throw py::value_error(problem->message);
  const bool contiguous = (views.flags() & py::array::c_style) != 0;
  if (contiguous && !copy) {
    // The array stays alive as long as the light field (and its textures' sources) do.
    auto* ref = new py::object(views);
    std::shared_ptr<const void> owner(ref, [](const void* p) {
      py::gil_scoped_acquire gil;
      delete static_cast<const py::object*>(p);
    });
    std::span<const std::byte> bytes(static_cast<const std::byte*>(views.data()),
                                     static_cast<size_t>(views.nbytes()));
    return lfl::LightField(g, lfl::Content::color, encoding, w, h, owner, bytes);
  }
  lfl::LightField l(g, lfl::Content::color, encoding, w, h);
  py::array c = py::array::ensure(views, py::array::c_style);
  std::memcpy(l.mutable_payload().data(), c.data(), l.payload().size());
  return l;
}

// ------------------------------------------------------------------ scenes
// A scene and the text it came from: compile() and the renderer each parse that text into their
// own SourceManager, so that every diagnostic's place is in the file that holds it.
struct PyScene {
  sc::Scene scene;
  std::string source_name = "<scene>";
  std::string source_text;                  // the file as read; empty once the scene was edited
  std::map<int, lfl::LightField> supplied;  // light fields given as data, by id

  void edited() { source_text.clear(); }
  std::pair<std::string, std::string> text() const {
    if (!source_text.empty()) return {source_name, source_text};
    return {source_name == "<scene>" ? source_name : source_name + " (edited)",
            sc::to_toml(scene, scene.folder)};
  }
  // The scene parsed into `sources` (spans point there); the data light fields keep their ids.
  sc::Scene parsed(lightshop::SourceManager& sources) const {
    auto [name, body] = text();
    lightshop::DiagnosticList d;
    lightshop::FileId file = sources.add(name, body);
    std::optional<sc::Scene> s = sc::parse_scene(sources, file, scene.folder / "scene.toml", d);
    if (!s) raise_diagnostics("SceneError", d.all(), sources);
    // Names the TOML cannot hold (data light fields have no path) come from the original.
    for (size_t i = 0; i < s->lightfields.size() && i < scene.lightfields.size(); ++i)
      if (supplied.count(static_cast<int>(i))) s->lightfields[i].path = scene.lightfields[i].path;
    return *s;
  }

  int find(py::handle key, bool camera) const {
    if (py::isinstance<py::int_>(key)) {
      int id = key.cast<int>();
      int n = static_cast<int>(camera ? scene.cameras.size() : scene.lightfields.size());
      if (id < 0 || id >= n)
        throw py::index_error(std::string(camera ? "no camera " : "no light field ") + std::to_string(id));
      return id;
    }
    std::string name = key.cast<std::string>();
    if (camera) {
      if (const sc::Camera* c = scene.find_camera(name)) return c->id;
      throw py::key_error("no camera `" + name + "`");
    }
    if (const sc::LightFieldRef* l = scene.find_lightfield(name)) return l->id;
    throw py::key_error("no light field `" + name + "`");
  }
};

// A track from Python keywords (Scene.add_track), checked by the scene library's one validator
// (scene/animation.h) as a `[[track]]` table is: SettingError with its S code when refused.
sc::TrackSpec track_spec(const py::dict& given) {
  sc::TrackSpec spec;
  auto text = [](py::handle v) { return py::str(v).cast<std::string>(); };
  for (auto [key_handle, value] : given) {
    const std::string key = text(key_handle);
    if (value.is_none()) continue;
    if (key == "camera")
      spec.camera = text(value);
    else if (key == "lightfield")
      spec.lightfield = text(value);
    else if (key == "uniform")
      spec.uniform = text(value);
    else if (key == "attribute")
      spec.attribute = text(value);
    else if (key == "path")
      spec.path = text(value);
    else if (key == "interpolation")
      spec.interpolation = text(value);
    else if (key == "keys") {
      // The limit before any keyframe is converted.
      const size_t count = py::len(value);
      if (auto problem = sc::keyframe_count_problem(count))
        raise_refused(std::string(problem->code), problem->message);
      for (py::handle k : value) {
        py::sequence pair = py::reinterpret_borrow<py::sequence>(k);
        if (!py::isinstance<py::sequence>(k) || py::len(pair) != 2)
          throw py::type_error("a keyframe is a pair (time, value)");
        sc::TrackSpec::Key out;
        out.time = pair[0].cast<double>();
        out.value = numbers(pair[1]);
        spec.keys.push_back(std::move(out));
      }
    } else {
      spec.parameters[key] = {numbers(value), {}};
    }
  }
  return spec;
}

py::dict track_dict(const sc::Track& track) {
  const sc::TrackSpec& spec = track.spec;
  py::dict d;
  if (spec.camera) d["camera"] = *spec.camera;
  if (spec.lightfield) d["lightfield"] = *spec.lightfield;
  if (spec.uniform) d["uniform"] = *spec.uniform;
  if (!spec.attribute.empty()) d["attribute"] = spec.attribute;
  if (!spec.path.empty()) d["path"] = spec.path;
  d["interpolation"] = track.interpolation == sc::Interpolation::Smooth ? "smooth" : "linear";
  for (const auto& [name, value] : spec.parameters)
    d[py::str(name)] = value.first.size() == 1 ? py::cast(value.first.front()) : py::cast(value.first);
  py::list keys;
  for (const sc::TrackSpec::Key& k : spec.keys)
    keys.append(py::make_tuple(k.time, k.value.size() == 1 ? py::cast(k.value.front()) : py::cast(k.value)));
  if (!spec.keys.empty()) d["keys"] = keys;
  return d;
}

// A camera or light field added by the modeling API: the scene file's limit and name rule.
void check_new_object(const PyScene& s, const std::optional<std::string>& name, std::size_t count,
                      std::size_t limit, const char* what) {
  if (count >= limit)
    throw py::value_error(std::string("a scene has at most ") + std::to_string(limit) + " " + what);
  if (!name) return;
  if (std::string problem = sc::object_name_problem(*name); !problem.empty()) throw py::value_error(problem);
  if (s.scene.find_camera(*name) || s.scene.find_lightfield(*name))
    throw py::value_error("duplicate scene name `" + *name + "`");
}

void set_camera(sc::Camera& c, const std::string& attribute, py::handle values) {
  std::string error = sc::set_camera_attribute(c, attribute, numbers(values));
  if (!error.empty()) throw py::value_error(error);
}

void set_lightfield(sc::LightFieldRef& l, const std::string& attribute, py::handle values) {
  // By name, as the scene file spells them (modes/modes.def).
  auto by_name = [&]<class E>(E& out) {
    std::optional<E> mode = modes::parse<E>(values.cast<std::string>());
    if (!mode) throw py::value_error(attribute + " is " + modes::choices<E>());
    out = *mode;
  };
  if (attribute == "sampling" && py::isinstance<py::str>(values)) return by_name(l.sampling);
  if (attribute == "wrap" && py::isinstance<py::str>(values)) return by_name(l.wrap);
  std::string error = sc::set_lightfield_attribute(l, attribute, numbers(values));
  if (!error.empty()) throw py::value_error(error);
}

// A camera's attributes of its form, named and valued as camera_attributes() (the scene file's
// table) has them, defaults resolved (an unset focal distance is the image plane's).
py::dict camera_dict(const sc::Camera& c) {
  py::dict d;
  d["id"] = c.id;
  d["name"] = c.name.empty() ? py::object(py::none()) : py::object(py::str(c.name));
  d["form"] = c.form == sc::Camera::Form::ImagePlane ? "image_plane" : "look_at";
  for (const sc::CameraAttribute& a : sc::camera_attributes()) {
    if (a.form && *a.form != c.form) continue;
    std::vector<double> v = sc::camera_value(c, a);
    d[py::str(std::string(a.key))] =
        v.size() == 3 ? py::object(py::make_tuple(v[0], v[1], v[2])) : py::object(py::float_(v.at(0)));
  }
  return d;
}

py::dict lightfield_dict(const PyScene& s, const sc::LightFieldRef& l) {
  py::dict d;
  d["id"] = l.id;
  d["name"] = l.name.empty() ? py::object(py::none()) : py::object(py::str(l.name));
  d["path"] = s.supplied.count(l.id) ? py::object(py::none()) : py::object(py::str(l.path.string()));
  d["format"] = l.format == sc::ImportFormat::None
                    ? py::object(py::none())
                    : py::object(py::str(std::string(sc::to_string(l.format))));
  d["sampling"] = std::string(modes::name(l.sampling));
  d["wrap"] = std::string(modes::name(l.wrap));
  py::list m;
  for (double x : l.transform) m.append(x);
  d["transform"] = m;
  return d;
}

// ------------------------------------------------------------------ compiling
py::dict interface_dict(const cc::ProgramInterface& i) {
  return py::module_::import("json").attr("loads")(cc::interface_json(i));
}

// Imports through a Python callable: `loader(name)` gets the imported file's name (the import
// joined with the importing file's folder, `.` and `..` resolved) and returns its text, or None
// when there is no such file. The compiler's limits apply to what it returns.
class PyImportLoader : public cc::ImportLoader {
 public:
  explicit PyImportLoader(py::function loader) : loader_(std::move(loader)) {}
  cc::ImportFound find(const std::string& importer, const std::string& spec) override {
    cc::ImportFound found;
    std::string name = cc::join_import_path(cc::import_folder(importer), spec);
    found.looked_in.push_back(cc::import_folder(importer).empty() ? "." : cc::import_folder(importer));
    if (!texts_.count(name)) {
      py::object text = loader_(name);
      if (text.is_none()) return found;
      if (!py::isinstance<py::str>(text))
        throw py::type_error("the loader must return a str or None for `" + name + "`");
      texts_[name] = text.cast<std::string>();
    }
    found.status = cc::ImportFound::Status::Found;
    found.path = found.key = name;
    return found;
  }
  cc::ImportText read(const cc::ImportFound& file, size_t max_bytes) override {
    cc::ImportText out;
    const std::string& text = texts_.at(file.path);
    if (text.size() > max_bytes) {
      out.status = cc::ImportText::Status::TooLarge;
      return out;
    }
    out.status = cc::ImportText::Status::Ok;
    out.text = text;
    return out;
  }

 private:
  py::function loader_;
  std::map<std::string, std::string> texts_;
};

py::dict compile(const std::string& source, const std::string& filename, const PyScene* scene,
                 const std::string& target, bool validate,
                 std::optional<std::map<std::string, std::string>> sources_given,
                 std::optional<py::function> loader, const std::vector<fs::path>& include_dirs) {
  std::optional<cc::Target> t = cc::parse_target(target);
  if (!t) throw py::value_error("unknown target `" + target + "` (glsl330, glsl450, glsles300, spirv)");
  lightshop::SourceManager sources;
  cc::CompileOptions options;
  options.target = *t;
  options.validate = validate;
  cc::SceneSymbols symbols;
  if (scene) {
    sc::Scene parsed = scene->parsed(sources);
    // Supplied light fields are known exactly; the others as lsrender sees them.
    symbols = sc::symbols(parsed, [&, on_disk = sc::light_field_contents()](const sc::LightFieldRef& ref) {
      auto found = scene->supplied.find(ref.id);
      if (found == scene->supplied.end()) return on_disk(ref);
      return found->second.content() == lfl::Content::ray_table ? cc::LightFieldContent::RayTable
                                                                : cc::LightFieldContent::Color;
    });
    options.scene = &symbols;
  }
  // Imports: from the texts given, through the callable, or else from files as lsc reads them.
  std::unique_ptr<cc::ImportLoader> imports;
  if (sources_given && loader) throw py::value_error("give either sources or loader, not both");
  if (sources_given) {
    imports = std::make_unique<cc::MemoryImportLoader>(*sources_given);
  } else if (loader) {
    imports = std::make_unique<PyImportLoader>(*loader);
  } else {
    std::vector<fs::path> dirs = include_dirs;
    if (scene) {
      lightshop::SourceManager scratch;
      sc::Scene parsed = scene->parsed(scratch);
      dirs.insert(dirs.end(), parsed.include_dirs.begin(), parsed.include_dirs.end());
    }
    imports = std::make_unique<cc::FileImportLoader>(cc::import_search_path(dirs));
  }
  options.imports = imports.get();
  lightshop::FileId file = sources.add(filename, source);
  cc::CompileResult r = cc::compile(sources, file, options);
  if (!r.ok) raise_diagnostics("CompileError", r.diagnostics.all(), sources);
  py::dict out;
  py::list files;
  for (lightshop::FileId f : r.files) files.append(sources.file(f).path());
  out["files"] = files;
  out["glsl"] = r.glsl;
  out["spirv"] = py::bytes(reinterpret_cast<const char*>(r.spirv.data()), r.spirv.size() * sizeof(uint32_t));
  out["interface"] = interface_dict(r.interface);
  out["warnings"] = r.diagnostics.all().empty()
                        ? py::list()
                        : py::list(py::module_::import("json").attr("loads")(
                              lightshop::render_json(r.diagnostics.all(), sources))["diagnostics"]);
  out["warnings_text"] =
      r.diagnostics.all().empty() ? std::string() : lightshop::render_human(r.diagnostics.all(), sources);
  return out;
}

// ------------------------------------------------------------------ rendering
struct PyRenderer {
  std::unique_ptr<rt::Context> context;
  std::unique_ptr<rt::Renderer> renderer;
  int width = 512, height = 512;
  bool drawn = false;

  // `gpu`: "auto" or a device index, as `lsrender --gpu` takes it; None: LIGHTSHOP_GPU's choice.
  PyRenderer(const std::string& backend, int w, int h, const std::optional<std::string>& gpu)
      : width(w), height(h) {
    std::optional<rt::Backend> b = rt::parse_backend(backend);
    if (!b || *b == rt::Backend::Window) throw py::value_error("backend is \"egl\" or \"osmesa\"");
    std::optional<rt::GpuChoice> choice;
    if (gpu) {
      std::string why;
      choice = rt::parse_gpu(*gpu, "gpu=", why);
      if (!choice) raise_refused(rt::codes::gpu, why);
      if (*b != rt::Backend::Egl)
        raise_refused(rt::codes::gpu, "gpu= picks an EGL device; backend \"osmesa\" has none");
    }
    try {
      context = rt::create_context(*b, 512, 512, "LightShop", choice);
    } catch (const rt::Error& e) {
      if (e.code() == rt::codes::gpu) raise_refused(e.code(), e.message());
      throw;
    }
    renderer = std::make_unique<rt::Renderer>(*context);
  }

  void fail_on(const lightshop::DiagnosticList& d, const char* kind) {
    if (d.has_errors()) raise_diagnostics(kind, d.all(), renderer->sources());
  }

  void set_scene(const PyScene& s) {
    context->make_current();
    sc::Scene parsed = s.parsed(renderer->sources());
    for (const auto& [id, l] : s.supplied) renderer->set_lightfield(id, l);
    if (renderer->has_program()) {
      lightshop::DiagnosticList d;
      bool ok = renderer->update_scene(std::move(parsed), d);
      if (!ok) fail_on(d, "RenderError");
    } else {
      renderer->set_scene(std::move(parsed));
    }
  }

  void set_program(const std::string& source, const std::string& filename) {
    context->make_current();
    lightshop::DiagnosticList d;
    if (!renderer->set_program_source(filename, source, d)) {
      fail_on(d, "CompileError");
      throw std::runtime_error("the program did not load");
    }
  }

  void set_uniform(const std::string& name, py::handle value) {
    // The check `lsrender --set` makes (an LtInt refuses 1.5, 2**31 and NaN), not a copy of it.
    lightshop::DiagnosticList d;
    if (!renderer->set_uniform_values(name, numbers(value), d))
      raise_refused(d.all().front().code, d.all().front().message);
    // A uniform the program never reads: a Python warning, as lsrender --set warns.
    for (const lightshop::Diagnostic& w : d.all()) {
      const std::string text = "warning[" + w.code + "]: " + w.message;
      if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 1) != 0) throw py::error_already_set();
    }
  }

  // Camera attributes for the next frames: {camera: {attribute: values}}, camera an id or a name.
  void set_cameras(py::dict cameras) {
    sc::Scene s = renderer->scene();
    for (auto [key, attributes] : cameras) {
      int id = -1;
      if (py::isinstance<py::int_>(key))
        id = key.cast<int>();
      else if (const sc::Camera* c = s.find_camera(key.cast<std::string>()))
        id = c->id;
      if (id < 0 || id >= static_cast<int>(s.cameras.size()))
        raise_refused(rt::codes::camera,
                      "the scene has no camera `" + py::str(key).cast<std::string>() + "`");
      for (auto [attribute, values] : attributes.cast<py::dict>()) {
        const std::string a = attribute.cast<std::string>();
        // A host's matrix makes an image-plane camera (the modeling call); a scene-file key
        // changes the loaded camera as `lsrender --set` does, its form kept (R0105 otherwise).
        if (a == "inverse_view_projection") {
          set_camera(s.cameras[id], a, values);
        } else if (std::optional<sc::CameraChangeProblem> problem =
                       sc::change_camera(s.cameras[id], a, numbers(values))) {
          raise_refused(rt::codes::camera_attribute, problem->message);
        }
      }
    }
    lightshop::DiagnosticList d;
    if (!renderer->update_scene(std::move(s), d)) fail_on(d, "RenderError");
  }

  void set_lightfields(py::dict lightfields) {
    sc::Scene s = renderer->scene();
    for (auto [key, attributes] : lightfields) {
      int id = -1;
      if (py::isinstance<py::int_>(key))
        id = key.cast<int>();
      else if (const sc::LightFieldRef* l = s.find_lightfield(key.cast<std::string>()))
        id = l->id;
      if (id < 0 || id >= static_cast<int>(s.lightfields.size()))
        throw py::key_error("no light field " + py::str(key).cast<std::string>());
      for (auto [attribute, values] : attributes.cast<py::dict>())
        set_lightfield(s.lightfields[id], attribute.cast<std::string>(), values);
    }
    lightshop::DiagnosticList d;
    if (!renderer->update_scene(std::move(s), d)) fail_on(d, "RenderError");
  }

  // One frame: float32 [H, W, 4] linear premultiplied, rows top first (the vector moves into the array).
  // A program that reads LiFrameIndex() is the mean of `frames` frames (runtime/accumulate.h).
  py::array render(int w, int h, int frames) {
    rt::Image image;
    {
      py::gil_scoped_release release;
      image = rt::render_accumulated(*renderer, w, h, frames);
    }
    drawn = true;
    auto* data = new std::vector<float>(std::move(image.rgba));
    py::capsule base(data, [](void* p) { delete static_cast<std::vector<float>*>(p); });
    std::vector<py::ssize_t> shape = {image.height, image.width, 4};
    return py::array(py::dtype::of<float>(), shape, c_strides(shape, sizeof(float)), data->data(), base);
  }

  // The depth the view camera's rays meet, as `lsrender --aov depth` writes it (runtime
  // CameraDepth: the same light fields, rays and R0008), float32 [H, W] rows top first.
  rt::DepthImage camera_depth(int w, int h) {
    lightshop::DiagnosticList d;
    std::optional<rt::CameraDepth> depth =
        rt::CameraDepth::load(renderer->scene(), renderer->interface().lightfields_used, d);
    if (!depth) {
      fail_on(d, "RenderError");
      throw std::runtime_error("no depth");
    }
    py::gil_scoped_release release;
    return depth->image(renderer->scene(), renderer->view_camera(), w, h);
  }
  py::array render_depth(int w, int h) {
    rt::DepthImage map = camera_depth(w, h);
    std::vector<py::ssize_t> shape = {map.height, map.width};
    py::array_t<float> out(shape);
    std::copy(map.depth.begin(), map.depth.end(), out.mutable_data());
    return out;
  }
  // Colour and depth side by side as `lsrender --rgbd` writes them (runtime rgbd_image).
  py::array render_rgbd(int w, int h, int frames) {
    rt::DepthImage map = camera_depth(w, h);
    rt::Image image;
    {
      py::gil_scoped_release release;
      image = rt::rgbd_image(rt::render_accumulated(*renderer, w, h, frames), map);
    }
    drawn = true;
    std::vector<py::ssize_t> shape = {image.height, image.width, 4};
    py::array_t<float> out(shape);
    std::copy(image.rgba.begin(), image.rgba.end(), out.mutable_data());
    return out;
  }

  // The frame as the per-frame draw only (no read-back): what the per-frame overhead benchmark times.
  void draw(int w, int h) {
    py::gil_scoped_release release;
    renderer->draw(w, h);
  }
};

// Linear premultiplied float → straight-alpha sRGB uint8 (what PNG files hold), by the library's rule.
py::array to_srgb8(py::array_t<float, py::array::c_style | py::array::forcecast> image) {
  if (image.ndim() < 1 || image.shape(image.ndim() - 1) != 4)
    throw py::value_error("the last axis must hold RGBA");
  std::vector<py::ssize_t> shape(image.shape(), image.shape() + image.ndim());
  py::array_t<uint8_t> out(shape);
  const float* in = image.data();
  uint8_t* o = out.mutable_data();
  const size_t n = static_cast<size_t>(image.size()) / 4;
  {
    py::gil_scoped_release release;
    for (size_t i = 0; i < n; ++i)
      lfl::encode_straight_srgb8(lfl::Rgba{in[i * 4], in[i * 4 + 1], in[i * 4 + 2], in[i * 4 + 3]},
                                 &o[i * 4]);
  }
  return out;
}

// PNG/JPEG/TIFF/EXR by extension, atomically (runtime::write_image).
void write_image(py::array_t<float, py::array::c_style | py::array::forcecast> image, const fs::path& path) {
  if (image.ndim() != 3 || image.shape(2) != 4)
    throw py::value_error("the image must have the shape [height, width, 4]");
  rt::Image i;
  i.height = static_cast<int>(image.shape(0));
  i.width = static_cast<int>(image.shape(1));
  i.rgba.assign(image.data(), image.data() + image.size());
  rt::write_image(i, path);
}

// Text files through the rule every tool reads and writes by (input/): only a regular file of at
// most 16 MiB is read (a FIFO is refused at once, never waited on); a write goes to a temporary
// file beside the output and is renamed onto it.
std::string read_text(const fs::path& path) {
  lightshop::input::ReadResult r =
      lightshop::input::read_regular_file(path, lightshop::input::kMaxTextFileBytes);
  if (!r) {
    PyErr_SetString(
        r.status == lightshop::input::ReadStatus::missing ? PyExc_FileNotFoundError : PyExc_OSError,
        (path.string() + ": " + r.message).c_str());
    throw py::error_already_set();
  }
  return std::move(r.text);
}

void write_text(const fs::path& path, const std::string& text) {
  std::string failure;
  {
    py::gil_scoped_release release;
    failure = lightshop::input::write_file_atomically(path, text);
  }
  if (!failure.empty()) {
    PyErr_SetString(PyExc_OSError, (path.string() + ": " + failure).c_str());
    throw py::error_already_set();
  }
}

py::bytes png_bytes(py::array_t<float, py::array::c_style | py::array::forcecast> image) {
  fs::path dir = fs::temp_directory_path();
  fs::path path = dir / ("lightshop-" + std::to_string(::getpid()) + "-" +
                         std::to_string(reinterpret_cast<uintptr_t>(image.data())) + ".png");
  write_image(image, path);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  std::error_code ec;
  fs::remove(path, ec);
  return py::bytes(s.str());
}

}  // namespace

PYBIND11_MODULE(_lightshop, m) {
  m.doc() = "LightShop's libraries (compiler, scenes, light fields, renderer); use the `lightshop` package.";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const lfl::Error& e) {
      py::object cls = py::module_::import("lightshop.errors").attr("LightFieldError");
      PyErr_SetObject(cls.ptr(), cls(e.what(), e.code(), e.file(), e.line(), e.column(), e.message()).ptr());
    } catch (const rt::Error& e) {
      py::object cls = py::module_::import("lightshop.errors").attr("RenderError");
      PyErr_SetObject(cls.ptr(), cls(std::string(e.what()), e.code()).ptr());
    }
  });

  m.def("version", [] { return std::string(cc::version()); });
  m.def("gpus", [] {
    py::list out;
    for (const rt::GpuDevice& d : rt::list_gpus()) {
      py::dict g;
      g["index"] = d.index;
      g["kind"] = std::string(rt::gpu_kind(d));
      g["renderer"] = d.renderer;
      g["vendor"] = d.vendor;
      g["drm_file"] = d.drm_file;
      g["usable"] = d.usable;
      g["problem"] = d.problem;
      out.append(g);
    }
    return out;
  });
  m.attr("DEFAULT_FRAME_COUNT") = rt::kDefaultFrameCount;
  m.attr("QUILT_VIEWCONE_DEGREES") = lfl::kQuiltViewConeDegrees;
  // The light-field mode table (modes/modes.def): (type, name, value, text) rows, from which the
  // package makes its enums.
  m.def("modes", [] {
    py::list out;
    for (const modes::ModeInfo& row : modes::kAll)
      out.append(
          py::make_tuple(std::string(row.type), std::string(row.name), row.value, std::string(row.text)));
    return out;
  });
  m.attr("MAX_FRAME_COUNT") = rt::kMaxFrameCount;
  m.def("compile", &compile, py::arg("source"), py::arg("filename"), py::arg("scene"), py::arg("target"),
        py::arg("validate"), py::arg("sources") = py::none(), py::arg("loader") = py::none(),
        py::arg("include_dirs") = std::vector<fs::path>{});
  m.def("to_srgb8", &to_srgb8);
  m.def("write_image", &write_image);
  // Videos through the one encoder lsrender uses (runtime/video.h): it validates sizes, rates
  // and qualities, so Python refuses what lsrender refuses.
  m.def("video_support", &rt::video_support);
  m.attr("DEFAULT_VIDEO_QUALITY") = rt::kDefaultVideoQuality;
  py::class_<rt::VideoWriter>(m, "VideoWriter")
      .def(py::init([](const fs::path& path, int width, int height, double fps, int quality) {
             rt::VideoOptions o;
             o.width = width;
             o.height = height;
             o.fps = fps;
             o.quality = quality;
             return std::make_unique<rt::VideoWriter>(path, o);
           }),
           py::arg("path"), py::arg("width"), py::arg("height"), py::arg("fps"), py::arg("quality"))
      .def("add",
           [](rt::VideoWriter& w, py::array_t<float, py::array::c_style | py::array::forcecast> image) {
             if (image.ndim() != 3 || image.shape(2) != 4)
               throw py::value_error("a frame must have the shape [height, width, 4]");
             rt::Image i;
             i.height = static_cast<int>(image.shape(0));
             i.width = static_cast<int>(image.shape(1));
             i.rgba.assign(image.data(), image.data() + image.size());
             w.add(i);
           })
      .def("finish", &rt::VideoWriter::finish)
      .def_property_readonly("frames", &rt::VideoWriter::frames)
      .def_property_readonly("path", [](const rt::VideoWriter& w) { return w.destination(); });
  m.def("png_bytes", &png_bytes);
  m.def("read_text", &read_text);
  m.def("write_text", &write_text);

  py::class_<lfl::TwoPlane>(m, "TwoPlane")
      .def(py::init(&two_plane), py::arg("uv_min") = py::make_tuple(-1.0, -1.0),
           py::arg("uv_max") = py::make_tuple(1.0, 1.0), py::arg("uv_z") = 0.0,
           py::arg("st_min") = py::make_tuple(-1.0, -1.0), py::arg("st_max") = py::make_tuple(1.0, 1.0),
           py::arg("st_z") = -1.0)
      .def_property(
          "uv_min", [](const lfl::TwoPlane& t) { return py::make_tuple(t.uv_min.x, t.uv_min.y); },
          [](lfl::TwoPlane& t, std::pair<double, double> v) {
            t.uv_min = {v.first, v.second};
          })
      .def_property(
          "uv_max", [](const lfl::TwoPlane& t) { return py::make_tuple(t.uv_max.x, t.uv_max.y); },
          [](lfl::TwoPlane& t, std::pair<double, double> v) {
            t.uv_max = {v.first, v.second};
          })
      .def_property(
          "st_min", [](const lfl::TwoPlane& t) { return py::make_tuple(t.st_min.x, t.st_min.y); },
          [](lfl::TwoPlane& t, std::pair<double, double> v) {
            t.st_min = {v.first, v.second};
          })
      .def_property(
          "st_max", [](const lfl::TwoPlane& t) { return py::make_tuple(t.st_max.x, t.st_max.y); },
          [](lfl::TwoPlane& t, std::pair<double, double> v) {
            t.st_max = {v.first, v.second};
          })
      .def_readwrite("uv_z", &lfl::TwoPlane::uv_z)
      .def_readwrite("st_z", &lfl::TwoPlane::st_z)
      .def("__repr__", [](const lfl::TwoPlane& t) {
        std::ostringstream s;
        s << "TwoPlane(uv_min=(" << t.uv_min.x << ", " << t.uv_min.y << "), uv_max=(" << t.uv_max.x << ", "
          << t.uv_max.y << "), uv_z=" << t.uv_z << ", st_min=(" << t.st_min.x << ", " << t.st_min.y
          << "), st_max=(" << t.st_max.x << ", " << t.st_max.y << "), st_z=" << t.st_z << ")";
        return s.str();
      });

  py::class_<lfl::LightField>(m, "LightField")
      .def_static(
          "open",
          [](const fs::path& path, const std::string& format, int threads) {
            lfl::LoadOptions o;
            o.format = format;
            o.threads = threads;
            py::gil_scoped_release release;
            return lfl::load(path, o);
          },
          py::arg("path"), py::arg("format") = "", py::arg("threads") = 0)
      .def_static(
          "import_source",
          [](const std::string& format, const fs::path& src, std::optional<std::pair<int, int>> grid,
             const std::string& pattern, const fs::path& parameters, double viewcone, const py::dict& rgbd) {
            lfl::ImportOptions o;
            if (grid) o.grid_cols = grid->first, o.grid_rows = grid->second;
            o.pattern = pattern;
            o.parameters = parameters;
            o.viewcone_degrees = viewcone;
            // import rgbd's options (docs/depth.md, "RGB-D in"), by lsfield's names; the importer
            // checks their values, as it does for lsfield.
            if (!rgbd.empty() && format != "rgbd")
              throw py::value_error("the RGB-D options apply to the \"rgbd\" format only");
            for (auto [key, value] : rgbd) {
              const std::string k = py::str(key);
              if (value.is_none()) continue;
              if (k == "depth")
                o.rgbd.depth = value.cast<fs::path>();
              else if (k == "views") {
                auto v = value.cast<std::pair<int, int>>();
                o.rgbd.cols = v.first, o.rgbd.rows = v.second;
              } else if (k == "baseline")
                o.rgbd.baseline = value.cast<double>();
              else if (k == "fov")
                o.rgbd.fov_degrees = value.cast<double>();
              else if (k == "focus")
                o.rgbd.focus = value.cast<double>();
              else if (k == "near")
                o.rgbd.near_depth = value.cast<double>();
              else if (k == "far")
                o.rgbd.far_depth = value.cast<double>();
              else if (k == "depth_curve")
                o.rgbd.linear = lfl::rgbd_depth_curve_linear(value.cast<std::string>());
              else
                throw py::value_error("unknown RGB-D option `" + k + "`");
            }
            py::gil_scoped_release release;
            return lfl::import_any(format, src, o).lightfield;
          },
          py::arg("format"), py::arg("source"), py::arg("grid") = std::nullopt, py::arg("pattern") = "",
          py::arg("parameters") = fs::path(), py::arg("viewcone") = lfl::ImportOptions{}.viewcone_degrees,
          py::arg("rgbd") = py::dict())
      .def_static("from_numpy", &lightfield_from_numpy, py::arg("views"), py::arg("geometry"),
                  py::arg("copy") = false)
      .def_property_readonly("rows", &lfl::LightField::rows)
      .def_property_readonly("cols", &lfl::LightField::cols)
      .def_property_readonly("width", &lfl::LightField::width)
      .def_property_readonly("height", &lfl::LightField::height)
      .def_property_readonly(
          "encoding", [](const lfl::LightField& l) { return std::string(lfl::to_string(l.encoding())); })
      .def_property_readonly(
          "content", [](const lfl::LightField& l) { return std::string(lfl::to_string(l.content())); })
      .def_property_readonly(
          "parameterization",
          [](const lfl::LightField& l) { return std::string(lfl::to_string(l.geometry().parameterization)); })
      .def_property(
          "geometry", [](const lfl::LightField& l) { return l.geometry().two_plane; },
          [](lfl::LightField& l, const lfl::TwoPlane& t) {
            lfl::Geometry g = l.geometry();
            g.two_plane = t;
            if (std::optional<lfl::GeometryProblem> problem = lfl::geometry_problem(g))
              throw py::value_error(problem->message);
            l.geometry() = g;
          })
      .def("views", &lightfield_views)
      .def("depth", &lightfield_depth)
      .def("set_depth", &set_lightfield_depth)
      .def("linear", &lightfield_linear)
      .def(
          "converted",
          [](const lfl::LightField& l, const std::string& encoding, bool fast) {
            py::gil_scoped_release release;
            return l.converted(encoding_from(encoding), {}, fast);
          },
          py::arg("encoding"), py::arg("fast") = false)
      .def(
          "pack",
          [](const lfl::LightField& l, const fs::path& path, const std::string& encoding, bool fast) {
            lfl::Encoding e = encoding.empty() ? l.encoding() : encoding_from(encoding);
            py::gil_scoped_release release;
            lfl::save_lsf(l, path, e, {}, {}, fast);
          },
          py::arg("path"), py::arg("encoding") = "", py::arg("fast") = false)
      .def(
          "save",
          [](const lfl::LightField& l, const fs::path& path) {
            py::gil_scoped_release release;
            lfl::save(l, path);
          },
          py::arg("path"));

  py::class_<PyScene>(m, "Scene")
      .def(py::init([](const fs::path& folder) {
             PyScene s;
             s.scene.folder = fs::absolute(folder);
             return s;
           }),
           py::arg("folder") = fs::path("."))
      .def_static(
          "load",
          [](const fs::path& path) {
            PyScene s;
            lightshop::SourceManager sources;
            lightshop::DiagnosticList d;
            std::optional<sc::Scene> parsed = sc::load_scene(path, sources, d);
            if (!parsed) raise_diagnostics("SceneError", d.all(), sources);
            s.scene = *parsed;
            s.source_name = path.string();
            s.source_text = sources.file(parsed->file).text();
            return s;
          },
          py::arg("path"))
      .def_static(
          "from_toml",
          [](const std::string& text, const fs::path& folder) {
            PyScene s;
            lightshop::SourceManager sources;
            lightshop::DiagnosticList d;
            lightshop::FileId file = sources.add("<scene>", text);
            std::optional<sc::Scene> parsed =
                sc::parse_scene(sources, file, fs::absolute(folder) / "scene.toml", d);
            if (!parsed) raise_diagnostics("SceneError", d.all(), sources);
            s.scene = *parsed;
            s.source_text = text;
            return s;
          },
          py::arg("text"), py::arg("folder") = fs::path("."))
      .def(
          "to_toml",
          [](const PyScene& s, std::optional<fs::path> folder) {
            for (const auto& [id, l] : s.supplied)
              throw py::value_error(
                  "light field " + std::to_string(id) +
                  " is data in memory; save it (LightField.save) and add it by path to write the scene");
            return sc::to_toml(s.scene, folder ? fs::absolute(*folder) : s.scene.folder);
          },
          py::arg("folder") = std::nullopt)
      .def_property_readonly("folder", [](const PyScene& s) { return s.scene.folder; })
      .def(
          "add_camera",
          [](PyScene& s, std::optional<std::string> name) {
            check_new_object(s, name, s.scene.cameras.size(), sc::kMaxCameras, "cameras");
            sc::Camera c;
            c.id = static_cast<int>(s.scene.cameras.size());
            if (name) c.name = *name;
            s.scene.cameras.push_back(c);
            s.edited();
            return c.id;
          },
          py::arg("name") = std::nullopt)
      .def("set_camera",
           [](PyScene& s, py::handle camera, const std::string& attribute, py::handle values) {
             set_camera(s.scene.cameras[s.find(camera, true)], attribute, values);
             s.edited();
           })
      .def(
          "add_lightfield",
          [](PyScene& s, py::handle source, std::optional<std::string> name,
             std::optional<std::string> format) {
            check_new_object(s, name, s.scene.lightfields.size(), sc::kMaxLightFields, "light fields");
            sc::LightFieldRef l;
            l.id = static_cast<int>(s.scene.lightfields.size());
            if (name) l.name = *name;
            if (py::isinstance<lfl::LightField>(source)) {
              s.supplied[l.id] = source.cast<lfl::LightField>();
              l.path_text = "<data " + std::to_string(l.id) + ">";
              l.path = s.scene.folder / l.path_text;
            } else {
              l.path_text = py::str(source).cast<std::string>();
              l.path = fs::absolute(s.scene.folder / l.path_text);
            }
            if (format) {
              static const std::map<std::string, sc::ImportFormat> formats = {
                  {"stanford", sc::ImportFormat::Stanford},
                  {"hci", sc::ImportFormat::Hci},
                  {"quilt", sc::ImportFormat::Quilt},
                  {"grid", sc::ImportFormat::Grid}};
              auto f = formats.find(*format);
              if (f == formats.end()) throw py::value_error("format is stanford, hci, quilt or grid");
              l.format = f->second;
            }
            s.scene.lightfields.push_back(l);
            s.edited();
            return l.id;
          },
          py::arg("source"), py::arg("name") = std::nullopt, py::arg("format") = std::nullopt)
      .def("set_lightfield",
           [](PyScene& s, py::handle lightfield, const std::string& attribute, py::handle values) {
             set_lightfield(s.scene.lightfields[s.find(lightfield, false)], attribute, values);
             s.edited();
           })
      .def("set_uniform",
           [](PyScene& s, const std::string& name, py::handle value) {
             sc::UniformValue u;
             u.name = name;
             u.is_bool = py::isinstance<py::bool_>(value);
             u.values = numbers(value);
             u.all_integers = !u.is_bool && py::isinstance<py::int_>(value);
             if (u.values.empty() || u.values.size() > 16)
               throw py::value_error("a uniform has 1 to 16 values");
             for (double v : u.values)
               if (!std::isfinite(v))
                 throw py::value_error("uniform `" + name + "`: values must be finite numbers");
             auto it = std::find_if(s.scene.uniforms.begin(), s.scene.uniforms.end(),
                                    [&](const sc::UniformValue& v) { return v.name == name; });
             if (it != s.scene.uniforms.end())
               *it = u;
             else
               s.scene.uniforms.push_back(u);
             s.edited();
           })
      .def("add_track",
           [](PyScene& s, const py::dict& given) {
             if (std::optional<sc::TrackProblem> problem = sc::add_track(s.scene, track_spec(given)))
               raise_refused(std::string(problem->code), problem->message);
             s.edited();
           })
      .def("clear_tracks",
           [](PyScene& s) {
             s.scene.tracks.clear();
             s.edited();
           })
      .def_property_readonly("tracks",
                             [](const PyScene& s) {
                               py::list l;
                               for (const sc::Track& t : s.scene.tracks) l.append(track_dict(t));
                               return l;
                             })
      .def_property_readonly("duration", [](const PyScene& s) { return sc::animation_end(s.scene); })
      .def("at",
           [](const PyScene& s, double t) {
             PyScene at = s;
             if (std::optional<sc::TrackProblem> problem = sc::animate(at.scene, t))
               raise_refused(std::string(problem->code), problem->message);
             at.scene.tracks.clear();
             at.edited();
             return at;
           })
      .def_property_readonly("cameras",
                             [](const PyScene& s) {
                               py::list l;
                               for (const sc::Camera& c : s.scene.cameras) l.append(camera_dict(c));
                               return l;
                             })
      .def_property_readonly("lightfields",
                             [](const PyScene& s) {
                               py::list l;
                               for (const sc::LightFieldRef& r : s.scene.lightfields)
                                 l.append(lightfield_dict(s, r));
                               return l;
                             })
      .def_property_readonly("uniforms",
                             [](const PyScene& s) {
                               py::dict d;
                               for (const sc::UniformValue& u : s.scene.uniforms) {
                                 if (u.is_bool)
                                   d[py::str(u.name)] = u.values[0] != 0.0;
                                 else if (u.values.size() == 1)
                                   d[py::str(u.name)] = u.values[0];
                                 else
                                   d[py::str(u.name)] = py::cast(u.values);
                               }
                               return d;
                             })
      .def_static("camera_attributes",
                  [] {
                    std::vector<std::string> v(sc::camera_attribute_names().begin(),
                                               sc::camera_attribute_names().end());
                    return v;
                  })
      .def_static("lightfield_attributes", [] {
        std::vector<std::string> v(sc::lightfield_attribute_names().begin(),
                                   sc::lightfield_attribute_names().end());
        return v;
      });

  py::class_<PyRenderer>(m, "Renderer")
      .def(py::init<const std::string&, int, int, const std::optional<std::string>&>(), py::arg("backend"),
           py::arg("width"), py::arg("height"), py::arg("gpu") = py::none())
      .def_readwrite("width", &PyRenderer::width)
      .def_readwrite("height", &PyRenderer::height)
      .def_property_readonly(
          "backend", [](const PyRenderer& r) { return std::string(rt::backend_name(r.context->backend())); })
      .def_property_readonly("device", [](const PyRenderer& r) { return r.context->description(); })
      .def("set_scene", &PyRenderer::set_scene)
      .def("set_program", &PyRenderer::set_program, py::arg("source"), py::arg("filename"))
      .def_property_readonly("has_program", [](const PyRenderer& r) { return r.renderer->has_program(); })
      .def_property_readonly("glsl", [](const PyRenderer& r) { return r.renderer->glsl(); })
      .def_property_readonly("interface",
                             [](const PyRenderer& r) { return interface_dict(r.renderer->interface()); })
      .def("set_uniform", &PyRenderer::set_uniform)
      .def("clear_uniforms", [](PyRenderer& r) { r.renderer->clear_uniform_overrides(); })
      .def("set_cameras", &PyRenderer::set_cameras)
      .def("set_lightfields", &PyRenderer::set_lightfields)
      .def("set_view_camera",
           [](PyRenderer& r, const std::string& camera) {
             lightshop::DiagnosticList d;
             if (!r.renderer->set_view_camera(camera, d))
               throw py::key_error(d.all().empty() ? camera : d.all()[0].message);
           })
      .def_property(
          "time", [](PyRenderer& r) { return r.renderer->frame().time; },
          [](PyRenderer& r, double t) {
            // LiTime() and the scene's tracks at `t`.
            lightshop::DiagnosticList d;
            if (!r.renderer->set_time(t, d)) r.fail_on(d, "RenderError");
          })
      .def("render", &PyRenderer::render)
      .def("render_depth", &PyRenderer::render_depth)
      .def("render_rgbd", &PyRenderer::render_rgbd)
      .def("draw", &PyRenderer::draw);
}
