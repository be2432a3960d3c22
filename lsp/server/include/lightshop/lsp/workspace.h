#pragma once
// The server's view of a document's meaning: its analysis against the scene it is checked with.
// Analyses are cached per document version and scene state, so that a burst of requests after
// one change costs one analysis.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "lightshop/compiler/analysis.h"
#include "lightshop/compiler/scene_symbols.h"
#include "lightshop/diagnostics/source.h"
#include "lightshop/lsp/document_store.h"
#include "lightshop/scene/discovery.h"

namespace lightshop::lsp {

// How a shader finds its scene: one rule for lsc, lsrender and the server (scene/discovery.h).
using scene::find_scene;
using scene::SceneLocation;

// A checked document: its own SourceManager (the shader, the scene), the analysis over it.
struct Checked {
  std::string uri;
  int version = 0;
  std::string scene_stamp;  // what the scene was when this was computed
  SourceManager sources;
  FileId file = 0;
  std::optional<FileId> scene_file;
  std::optional<std::string> scene_path;
  std::optional<compiler::SceneSymbols> scene;
  std::map<std::string, std::string> scene_uniforms;  // name -> the value the scene gives it
  DiagnosticList scene_diagnostics;                   // errors in the scene file itself
  bool scene_missing = false;                         // a directive names a file that is not there
  std::optional<SceneLocation> scene_location;
  compiler::Analysis analysis;
  LineIndex index;            // of the shader's text as analysed
  std::string imports_stamp;  // what the imported files were (open versions, disk times)
};

// A scene file's own errors (for the scene file open in an editor).
struct SceneCheck {
  SourceManager sources;
  DiagnosticList diagnostics;
};

// Whether an open TOML document is a scene file: by its language id (`lightshop-scene`, as the
// VS Code extension names it) or its name (`scene.toml`, `*.scene.toml`, `*_scene.toml`).
bool is_scene_document(const Document& document);

class Workspace {
 public:
  std::unique_ptr<SceneCheck> check_scene(const Document& document) const;
  explicit Workspace(DocumentStore& documents) : documents_(documents) {}
  // The analysis of the document's current text (computed now when stale).
  const Checked& check(const Document& document);
  void forget(const std::string& uri) { cache_.erase(uri); }
  // Whether the scene the document was last checked against has changed since (on disk, or
  // its open document), for clients that do not report file changes.
  bool scene_is_stale(const Document& document) const;
  // Scene files changed on disk (or in an editor): every analysis is rechecked on next use.
  void scenes_changed() { ++scene_generation_; }
  // Path to a URI through the open documents, else a file:// URI.
  std::string uri_for(const std::string& path) const;
  // Whether every change analyses the whole file (ServerOptions::whole_file).
  void set_whole_file(bool whole_file) { whole_file_ = whole_file; }

 private:
  std::string scene_stamp(const std::optional<SceneLocation>& location) const;
  std::string imports_stamp(const Checked& checked) const;
  DocumentStore& documents_;
  std::map<std::string, std::unique_ptr<Checked>> cache_;
  int scene_generation_ = 0;
  bool whole_file_ = false;
};

}  // namespace lightshop::lsp
