#pragma once
// A live session: the shader and the scene file open as editable text, rebuilt (debounced) as
// they change — in the window's editor or on disk — with the problems of the last build placed
// in the text, the parameters of the program's interface, the cameras as moved in the window, and
// light fields read again when their files change. Testable without a window: it drives a
// runtime::Renderer on any context.
//
//   Session s(renderer, {.scene = "scene.toml", .shader = "shader.lsl"});
//   s.document(Document::Shader).text += "\n// edited";
//   s.edited(Document::Shader, now);
//   if (s.poll(now + 100ms)) renderer.draw(512, 512);   // rebuilt: draw a new frame
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lightshop/diagnostics/diagnostics.h"
#include "lightshop/live/parameters.h"
#include "lightshop/runtime/camera_depth.h"
#include "lightshop/runtime/cpu_renderer.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/image.h"
#include "lightshop/runtime/pixel_trace.h"
#include "lightshop/runtime/renderer.h"

namespace lightshop::live {

using Clock = std::chrono::steady_clock;

enum class Document { Shader, Scene };
inline constexpr Document kDocuments[] = {Document::Shader, Document::Scene};

struct EditorDocument {
  std::filesystem::path path;
  std::string text;      // what the editor holds
  std::string saved;     // what the file held when last read or written
  bool missing = false;  // the file is gone (deleted or renamed away)
  uint64_t version = 0;  // increases with every change of `text`
  bool modified() const { return text != saved; }
};

// A diagnostic of the last build, placed in one of the documents (or in neither: `document` empty,
// e.g. a driver failure).
struct Problem {
  std::optional<Document> document;
  Severity severity = Severity::Error;
  std::string code;
  std::string message;          // with its notes, one per line
  uint32_t begin = 0, end = 0;  // byte offsets in the text that was built
  uint32_t line = 1, column = 1;
  std::string summary;  // `FILE:LINE:COL: error[CODE]: message`
};

struct SessionOptions {
  std::filesystem::path scene;
  std::filesystem::path shader;
  std::vector<std::pair<std::string, std::string>> sets;  // --set, applied at every build
  std::string camera;                                     // --camera
  std::vector<std::filesystem::path> include_dirs;        // --include-dir: where imports are looked for
  std::chrono::milliseconds debounce{40};                 // after the last keystroke
  std::chrono::milliseconds disk_poll{200};               // how often files are looked at
  // Previews (docs/live.md, "Previews"): a shader edit is first drawn by the reference interpreter
  // at about this many pixels, the output's aspect kept, before the GL build whose first frame
  // makes the driver compile the program (seconds on llvmpipe for a big one). 0: no previews.
  int preview_pixels = 0;
  int output_width = 512, output_height = 512;  // the full frame, whose aspect a preview keeps
};

// A shader edit drawn by the reference interpreter before the GL renderer has it.
struct Preview {
  runtime::Image image;         // linear premultiplied, top row first
  uint64_t shader_version = 0;  // the shader text it shows
  double ms = 0;                // checking the program and drawing it
};

class Session {
 public:
  Session(runtime::Renderer& renderer, SessionOptions options);

  EditorDocument& document(Document d) { return d == Document::Shader ? shader_ : scene_; }
  const EditorDocument& document(Document d) const { return d == Document::Shader ? shader_ : scene_; }
  // The editor changed the text of `d`: a build follows `debounce` after the last such call.
  void edited(Document d, Clock::time_point now);

  // Looks at the files (at most every `disk_poll`) and builds when an edit's debounce has passed
  // or a file changed. True when what is drawn changed (a new program, scene, light field, or a
  // build that failed): the caller draws (or, when stale(), keeps the last good frame).
  bool poll(Clock::time_point now);
  // Whether an edit's debounce has passed, so that the next poll() builds: a frame of the old text
  // in progress is abandoned for it.
  bool build_due(Clock::time_point now) const { return build_due_ && now >= *build_due_; }
  // Builds now from the documents' text: the scene, then the program, then --camera and --set,
  // then the parameters and cameras changed in the window. False when there were errors.
  bool build();

  // A frame of the last build failed at the driver or in a loop (the live window's renderer
  // reports it): a problem in the list with the driver's message, and the view stale (the last
  // good frame, marked) until the next good build.
  void report_failure(const runtime::Error& error);
  // The text of document `d` that the last good build was made from (what the frame shows).
  const std::string& built_text(Document d) const {
    return d == Document::Shader ? good_shader_text_ : good_scene_text_;
  }

  // Writes document `d` atomically. "" on success, else why not.
  std::string save(Document d);
  // Writes the parameters' values into the scene file's [uniforms] (the scene document too) and
  // builds again. "" on success, else why not.
  std::string save_parameters();

  const std::vector<Problem>& problems() const { return problems_; }
  size_t error_count() const;
  // The last build failed: the frame on screen is the last good one.
  bool stale() const { return stale_; }
  // A program was built at least once: there is something to draw.
  bool ready() const { return ready_; }
  // Counts the successful builds.
  int generation() const { return generation_; }
  double last_build_ms() const { return last_build_ms_; }
  // The last preview, when it shows a newer text than the program built: drawn instead of the
  // last frame until a build of that text (or a later one) is drawn.
  const std::optional<Preview>& preview() const { return preview_; }
  // The shader text (its version) that the last build was made from.
  uint64_t built_shader_version() const { return built_shader_version_; }
  // Counts the previews drawn.
  int previews() const { return previews_; }

  Parameters& parameters() { return parameters_; }
  // Applies a parameter's value to the renderer (after Parameters::set).
  void apply(const Parameter& p);

  // The scene's cameras as moved in the window.
  const std::vector<scene::Camera>& cameras() const { return renderer_.scene().cameras; }
  // The camera shown (the one the program reads, after --camera).
  int view_camera() const { return renderer_.view_camera(); }
  // Shows scene camera `id` through the program's camera.
  bool choose_camera(int id);
  // Replaces camera `id` (navigation, lens controls); kept across builds until reset_camera().
  void move_camera(const scene::Camera& camera);
  void reset_camera(int id);

  // The command line that renders the current state headless (screenshots carry it).
  // `scene` and `shader`, when not empty, name files holding the built text in place of the
  // documents' own (a screenshot of unsaved edits writes the text beside it).
  std::vector<std::string> lsrender_arguments(int width, int height, double time,
                                              const std::filesystem::path& scene = {},
                                              const std::filesystem::path& shader = {}) const;

  // The pixel debugger on pixel (x, y), from the lower-left, of a width × height output, for the
  // state the window shows: the editors' text (saved or not), --camera and --set, the camera
  // chosen and moved, the parameters changed, the frame state with LiTime() `time`. What
  // `lsrender --trace X,Y` prints for that state (docs/debugging.md).
  runtime::PixelTrace trace_pixel(int x, int y, int width, int height, double time) const;

  // Click to focus (docs/live.md, "Focus where you click"): `camera`, as shown, focused at the
  // depth its centre ray through pixel (x, y), from the lower-left, of a width × height output
  // meets — what `lsrender --focus-at X,Y` sets (runtime CameraDepth, one definition). The camera
  // is returned, not moved: the caller moves it. The light fields' depth is read once a build.
  struct Focus {
    std::optional<scene::Camera> camera;  // nullopt: nothing to focus at, `error` says why
    double depth = 0, distance = 0;       // along the ray; the focal distance set
    std::string error;
  };
  Focus focus_at(const scene::Camera& camera, int x, int y, int width, int height);

 private:
  bool read(EditorDocument& d);  // from disk; false when missing
  void look_at_disk();
  void look_at_lightfields();
  // The files the shader imports (docs/language.md, "Imports"): one that changes on disk rebuilds.
  void look_at_imports();
  void add_problems(const DiagnosticList& diagnostics);
  // Draws the documents' text with the reference interpreter into preview_; false (and nothing
  // drawn) when it has errors, which the build that follows reports, or stops at a loop limit.
  bool draw_preview();
  // The scene parsed from `scene_.text` for the preview renderer; false on errors.
  bool prepare_preview_scene();
  // What the window changed, applied to a renderer (GL or CPU) after its program is set:
  // --camera or the camera chosen, --set, the cameras moved. False on errors.
  template <class R>
  bool bind_view(R& r, DiagnosticList& diagnostics) const;
  std::optional<Document> document_of(FileId file) const;

  runtime::Renderer& renderer_;
  SessionOptions options_;
  EditorDocument shader_, scene_;
  std::map<Document, std::filesystem::file_time_type> disk_times_;
  std::map<int, std::pair<std::string, std::string>> lightfield_stamps_;  // id -> (path, stamp)
  std::map<std::string, std::string> import_stamps_;                      // imported file -> stamp
  std::optional<Clock::time_point> build_due_;
  Clock::time_point last_disk_look_{};
  bool disk_changed_ = true;
  std::vector<Problem> problems_;
  std::vector<Problem> disk_problems_;  // missing files, outside edits kept back
  bool stale_ = false, ready_ = false;
  int generation_ = 0;
  double last_build_ms_ = 0;
  Parameters parameters_;
  std::map<int, scene::Camera> moved_cameras_;
  std::optional<int> chosen_camera_;
  std::map<FileId, Document> built_files_;
  uint64_t built_shader_version_ = 0;  // the shader text of the last build
  // The last good build: its texts, and its scene, put back when a later build fails so that the
  // renderer keeps drawing (and describing) the frame on screen.
  std::string good_shader_text_, good_scene_text_;
  std::optional<scene::Scene> good_scene_;
  // The previews' renderer, kept while the scene text stays the same so that its light fields
  // are read once.
  std::unique_ptr<runtime::CpuRenderer> preview_renderer_;
  std::string preview_scene_text_;
  std::optional<Preview> preview_;
  uint64_t previewed_version_ = 0;  // the last shader text a preview was tried for
  int previews_ = 0;
  // The depth click to focus reads: loaded at the first click after a build (or a light field
  // read again), for that build.
  std::optional<runtime::CameraDepth> depth_;
  std::string depth_error_;
  int depth_generation_ = -1;
};

}  // namespace lightshop::live
