#include "lightshop/lsp/workspace.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "lightshop/compiler/import_files.h"
#include "lightshop/input/read_file.h"
#include "lightshop/lsp/uri.h"
#ifdef LIGHTSHOP_HAVE_LIGHT_FIELD_CONTENTS
#include "lightshop/scene/contents.h"
#endif
#include "lightshop/scene/scene.h"

namespace lightshop::lsp {
namespace fs = std::filesystem;

bool is_scene_document(const Document& document) {
  if (document.language_id() == "lightshop-scene") return true;
  std::string_view uri = document.uri();
  std::string_view name = uri.substr(uri.rfind('/') == std::string_view::npos ? 0 : uri.rfind('/') + 1);
  auto ends_with = [&](std::string_view suffix) {
    return name.size() >= suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
  };
  return name == "scene.toml" || ends_with(".scene.toml") || ends_with("_scene.toml");
}

std::unique_ptr<SceneCheck> Workspace::check_scene(const Document& document) const {
  auto result = std::make_unique<SceneCheck>();
  std::optional<std::string> path = uri_to_path(document.uri());
  FileId file = result->sources.add(path.value_or(document.uri()), document.text());
  (void)scene::parse_scene(result->sources, file, fs::path(path.value_or("scene.toml")), result->diagnostics);
  return result;
}

std::string Workspace::uri_for(const std::string& path) const {
  for (const Document* d : documents_.all()) {
    if (uri_to_path(d->uri()) == path) return d->uri();
  }
  return path_to_uri(path);
}

std::string Workspace::scene_stamp(const std::optional<SceneLocation>& location) const {
  if (!location) return "none";
  std::string path = location->path.string();
  std::string uri = uri_for(path);
  if (const Document* d = documents_.find(uri))
    return "open:" + path + "@" + std::to_string(d->version()) + "#" + std::to_string(scene_generation_);
  std::error_code ec;
  auto time = fs::last_write_time(location->path, ec);
  auto size = ec ? 0 : fs::file_size(location->path, ec);
  if (ec) return "missing:" + path + "#" + std::to_string(scene_generation_);
  return "disk:" + path + "@" + std::to_string(time.time_since_epoch().count()) + ":" + std::to_string(size) +
         "#" + std::to_string(scene_generation_);
}

bool Workspace::scene_is_stale(const Document& document) const {
  auto it = cache_.find(document.uri());
  if (it == cache_.end() || !it->second) return false;
  std::optional<SceneLocation> location = find_scene(document.text(), uri_to_path(document.uri()));
  return scene_stamp(location) != it->second->scene_stamp;
}

namespace {

// Imports as lsc reads them, an open document's text in place of its file (docs/language.md,
// "Imports").
class OpenDocumentLoader : public compiler::FileImportLoader {
 public:
  OpenDocumentLoader(std::vector<compiler::ImportFolder> search, const Workspace& workspace,
                     const DocumentStore& documents)
      : FileImportLoader(std::move(search)), workspace_(workspace), documents_(documents) {}
  compiler::ImportText read(const compiler::ImportFound& file, size_t max_bytes) override {
    const Document* open = documents_.find(workspace_.uri_for(file.path));
    if (!open) return FileImportLoader::read(file, max_bytes);
    compiler::ImportText out;
    out.status = open->text().size() > max_bytes ? compiler::ImportText::Status::TooLarge
                                                 : compiler::ImportText::Status::Ok;
    if (out.status == compiler::ImportText::Status::Ok) out.text = open->text();
    return out;
  }

 private:
  const Workspace& workspace_;
  const DocumentStore& documents_;
};

}  // namespace

// The imported files of an analysis as they are now: an open document's version, a file's time.
std::string Workspace::imports_stamp(const Checked& checked) const {
  std::string stamp;
  for (size_t i = 1; i < checked.analysis.files.size(); ++i) {
    const std::string& path = checked.sources.file(checked.analysis.files[i]).path();
    if (const Document* d = documents_.find(uri_for(path))) {
      stamp += "open:" + path + "@" + std::to_string(d->version()) + ";";
      continue;
    }
    std::error_code ec;
    auto time = fs::last_write_time(path, ec);
    stamp +=
        path + "@" + (ec ? std::string("missing") : std::to_string(time.time_since_epoch().count())) + ";";
  }
  return stamp;
}

const Checked& Workspace::check(const Document& document) {
  std::optional<std::string> path = uri_to_path(document.uri());
  std::optional<SceneLocation> location = find_scene(document.text(), path);
  std::string stamp = scene_stamp(location);
  auto& slot = cache_[document.uri()];
  if (slot && slot->version == document.version() && slot->scene_stamp == stamp &&
      slot->imports_stamp == imports_stamp(*slot))
    return *slot;

  auto checked = std::make_unique<Checked>();
  checked->uri = document.uri();
  checked->version = document.version();
  checked->scene_stamp = stamp;
  checked->scene_location = location;
  checked->file = checked->sources.add(path.value_or(document.uri()), document.text());
  compiler::CompileOptions options;
  options.check_only = true;
  options.validate = false;
  options.line_directives = false;
  std::vector<fs::path> include_dirs;
  if (location) {
    std::string scene_path = location->path.string();
    std::optional<std::string> text;
    if (const Document* open = documents_.find(uri_for(scene_path))) {
      text = open->text();
    } else {
      // As lsc and lsrender read it: a regular file of at most 16 MiB, never a FIFO or a device.
      input::ReadResult read = input::read_regular_file(location->path, scene::kMaxSceneBytes);
      if (read) text = std::move(read.text);
    }
    if (text) {
      FileId scene_file = checked->sources.add(scene_path, std::move(*text));
      checked->scene_file = scene_file;
      checked->scene_path = scene_path;
      std::optional<scene::Scene> parsed =
          scene::parse_scene(checked->sources, scene_file, location->path, checked->scene_diagnostics);
      if (parsed) {
        for (const scene::UniformValue& u : parsed->uniforms) {
          std::string joined;
          for (size_t k = 0; k < u.values.size(); ++k) {
            std::ostringstream value;
            if (u.is_bool)
              value << (u.values[k] != 0 ? "true" : "false");
            else
              value << u.values[k];
            joined += (k ? ", " : "") + value.str();
          }
          checked->scene_uniforms[u.name] = u.values.size() == 1 ? joined : "[" + joined + "]";
        }
#ifdef LIGHTSHOP_HAVE_LIGHT_FIELD_CONTENTS
        checked->scene = scene::symbols(*parsed, scene::light_field_contents());
#else
        checked->scene = scene::symbols(*parsed);
#endif
        options.scene = &*checked->scene;
        include_dirs = parsed->include_dirs;
      }
    } else {
      checked->scene_missing = true;
    }
  }
  // After an edit inside one function body only that body is checked again (compiler::analyze_edit
  // falls back to the whole file for any other change).
  OpenDocumentLoader loader(compiler::import_search_path(include_dirs), *this, documents_);
  options.imports = &loader;
  // A program of several files is analysed whole (analyze_edit knows one file).
  const bool several_files = document.text().find("import") != std::string::npos;
  const Checked* before = slot.get();
  if (before && !whole_file_ && !several_files && before->scene_stamp == stamp &&
      before->scene_missing == checked->scene_missing) {
    const std::string& old_text = before->sources.file(before->file).text();
    compiler::TextEdit edit = compiler::text_edit_between(old_text, document.text());
    checked->analysis =
        compiler::analyze_edit(checked->sources, checked->file, options, before->analysis, edit);
  } else {
    checked->analysis = compiler::analyze(checked->sources, checked->file, options);
  }
  checked->index = LineIndex(checked->sources.file(checked->file).text());
  checked->imports_stamp = imports_stamp(*checked);
  slot = std::move(checked);
  return *slot;
}

}  // namespace lightshop::lsp
