// Loading a program's files (program_files.h) and the loader over files given as text.
#include "program_files.h"

#include <algorithm>
#include <map>

#include "diagnostic_codes.h"
#include "lightshop/compiler/vocabulary.h"

namespace lightshop::compiler {

// ---------------------------------------------------------------- names
std::string import_folder(std::string_view path) {
  size_t slash = path.find_last_of('/');
  return slash == std::string_view::npos ? std::string() : std::string(path.substr(0, slash));
}

std::string join_import_path(std::string_view folder, std::string_view spec) {
  std::string joined = !spec.empty() && spec[0] == '/' ? std::string(spec)
                       : folder.empty()                ? std::string(spec)
                                                       : std::string(folder) + "/" + std::string(spec);
  bool absolute = !joined.empty() && joined[0] == '/';
  std::vector<std::string> parts;
  size_t at = 0;
  while (at <= joined.size()) {
    size_t slash = joined.find('/', at);
    if (slash == std::string::npos) slash = joined.size();
    std::string part = joined.substr(at, slash - at);
    at = slash + 1;
    if (part.empty() || part == ".") continue;
    if (part == ".." && !parts.empty() && parts.back() != "..")
      parts.pop_back();
    else if (part != ".." || !absolute)
      parts.push_back(part);
  }
  std::string out = absolute ? "/" : "";
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? "/" : "") + parts[i];
  return out;
}

ImportFound MemoryImportLoader::find(const std::string& importer, const std::string& spec) {
  ImportFound found;
  std::vector<std::string> folders{import_folder(importer)};
  folders.insert(folders.end(), search_.begin(), search_.end());
  for (const std::string& folder : folders) {
    std::string name = join_import_path(folder, spec);
    found.looked_in.push_back(folder.empty() ? "." : folder);
    if (files_.count(name)) {
      found.status = ImportFound::Status::Found;
      found.path = found.key = name;
      return found;
    }
  }
  // What the same import would have found with another name in one of those folders.
  for (const auto& [name, text] : files_)
    for (const std::string& folder : folders) {
      std::string prefix = folder.empty() ? "" : folder + "/";
      if (name.compare(0, prefix.size(), prefix) == 0) found.nearby.push_back(name.substr(prefix.size()));
    }
  return found;
}

ImportText MemoryImportLoader::read(const ImportFound& file, size_t max_bytes) {
  ImportText out;
  auto it = files_.find(file.path);
  if (it == files_.end()) {
    out.message = "is no longer among the sources";
    return out;
  }
  if (it->second.size() > max_bytes) {
    out.status = ImportText::Status::TooLarge;
    return out;
  }
  out.status = ImportText::Status::Ok;
  out.text = it->second;
  return out;
}

// ---------------------------------------------------------------- directives
namespace {

bool is_comment(const Token& t) {
  return t.kind == TokenKind::LineComment || t.kind == TokenKind::BlockComment;
}

// The contents of a string token, `\"` and `\\` resolved (the only escapes the lexer allows).
std::string string_contents(std::string_view quoted) {
  std::string out;
  if (quoted.size() < 2) return out;
  std::string_view inner = quoted.substr(1, quoted.size() - 2);
  for (size_t i = 0; i < inner.size(); ++i) {
    if (inner[i] == '\\' && i + 1 < inner.size()) ++i;
    out += inner[i];
  }
  return out;
}

}  // namespace

std::vector<ImportDirective> find_imports(const std::vector<Token>& all) {
  std::vector<const Token*> tokens;
  for (const Token& t : all)
    if (!is_comment(t)) tokens.push_back(&t);
  std::vector<ImportDirective> out;
  int depth = 0;
  for (size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = *tokens[i];
    if (t.kind == TokenKind::Punct && t.text == "{") ++depth;
    if (t.kind == TokenKind::Punct && t.text == "}" && depth > 0) --depth;
    if (depth != 0 || t.kind != TokenKind::Identifier || t.text != "import" || i + 2 >= tokens.size())
      continue;
    const Token& name = *tokens[i + 1];
    const Token& end = *tokens[i + 2];
    if (name.kind != TokenKind::StringLiteral || name.text.size() < 2 || name.text.back() != '"' ||
        end.kind != TokenKind::Punct || end.text != ";")
      continue;  // the parser reports it (E0703)
    ImportDirective d;
    d.spec = string_contents(name.text);
    d.span = Span{t.span.file, t.span.begin, end.span.end};
    d.spec_span = name.span;
    out.push_back(std::move(d));
    i += 2;
  }
  return out;
}

// ---------------------------------------------------------------- loading
std::vector<FileId> ProgramFiles::ids() const {
  std::vector<FileId> out;
  for (const ProgramFile& f : files) out.push_back(f.id);
  return out;
}

std::vector<std::pair<FileId, std::set<FileId>>> ProgramFiles::visibility() const {
  std::vector<std::pair<FileId, std::set<FileId>>> out;
  if (files.size() <= 1) return out;
  for (const ProgramFile& f : files) out.emplace_back(f.id, f.visible);
  return out;
}

namespace {

std::string q(std::string_view s) {
  return "`" + std::string(s) + "`";
}

class Loader {
 public:
  Loader(SourceManager& sources, ImportLoader* loader, DiagnosticList& diagnostics, ProgramFiles& out)
      : sources_(sources), loader_(loader), diagnostics_(diagnostics), out_(out) {}

  size_t visit(FileId id, int depth) {
    size_t index = out_.files.size();
    out_.files.emplace_back();
    out_.files[index].id = id;
    const SourceFile& source = sources_.file(id);
    bytes_ += source.text().size();
    key_index_[key_of(source.path())] = index;
    out_.files[index].tokens = lex(source, id, diagnostics_);
    out_.files[index].imports = find_imports(out_.files[index].tokens);
    stack_.push_back(index);
    for (size_t k = 0; k < out_.files[index].imports.size(); ++k) {
      int target = load(index, k, depth);
      out_.files[index].imports[k].target = target;
      if (target < 0) out_.imports_failed = true;
    }
    stack_.pop_back();
    out_.order.push_back(index);
    return index;
  }

 private:
  // The program's own file is named by its caller; the loader says which file that is.
  std::string key_of(const std::string& path) { return loader_ ? loader_->identity(path) : path; }

  // Loads the k-th import of file `index`; returns the imported file's index or -1.
  int load(size_t index, size_t k, int depth) {
    const ImportDirective d = out_.files[index].imports[k];
    const std::string& importer = sources_.file(out_.files[index].id).path();
    if (d.spec.empty()) {
      diagnostics_.error(codes::kImportNotFound, d.spec_span, "`import \"\"` names no file");
      return -1;
    }
    if (!loader_) {
      Diagnostic& e =
          diagnostics_.error(codes::kImportNotFound, d.spec_span,
                             "cannot import " + q(d.spec) + ": this program was given as text alone");
      e.notes.push_back(DiagnosticNote{Span{}, false,
                                       "compile it from a file, or give the files it imports with it "
                                       "(docs/language.md, \"Imports\")"});
      return -1;
    }
    ImportFound found = loader_->find(importer, d.spec);
    if (found.status == ImportFound::Status::Missing) {
      Diagnostic& e =
          diagnostics_.error(codes::kImportNotFound, d.spec_span, "cannot find " + q(d.spec) + " to import");
      std::string where;
      for (const std::string& f : found.looked_in) where += (where.empty() ? "" : ", ") + q(f);
      if (!where.empty()) e.notes.push_back(DiagnosticNote{Span{}, false, "looked for it in " + where});
      std::string meant = closest_match(d.spec, found.nearby);
      if (!meant.empty()) {
        e.notes.push_back(DiagnosticNote{Span{}, false, "did you mean " + q(meant) + "?"});
        e.fixes.push_back(DiagnosticFix{d.spec_span, "\"" + meant + "\""});
      }
      return -1;
    }
    if (found.status == ImportFound::Status::Refused) {
      diagnostics_.error(codes::kImportUnreadable, d.spec_span,
                         "cannot import " + q(d.spec) + ": " + found.path + " " + found.message);
      return -1;
    }
    std::string key = found.key.empty() ? found.path : found.key;
    if (auto it = key_index_.find(key); it != key_index_.end()) {
      size_t target = it->second;
      auto on_stack = std::find(stack_.begin(), stack_.end(), target);
      if (on_stack != stack_.end()) report_cycle(on_stack, d);
      return on_stack != stack_.end() ? -1 : int(target);
    }
    if (depth + 1 > kMaxImportDepth) {
      diagnostics_.error(codes::kImportLimit, d.spec_span,
                         "imports nest deeper than " + std::to_string(kMaxImportDepth) + " files; " +
                             q(d.spec) + " is not read");
      return -1;
    }
    if (out_.files.size() >= kMaxProgramFiles) {
      diagnostics_.error(codes::kImportLimit, d.spec_span,
                         "the program reads more than " + std::to_string(kMaxProgramFiles) + " files; " +
                             q(d.spec) + " is not read");
      return -1;
    }
    size_t left = bytes_ >= kMaxProgramBytes ? 0 : kMaxProgramBytes - bytes_;
    ImportText text = loader_->read(found, left);
    if (text.status == ImportText::Status::TooLarge) {
      diagnostics_.error(codes::kImportLimit, d.spec_span,
                         "the files of the program hold more than " + std::to_string(kMaxProgramBytes) +
                             " bytes with " + q(found.path) + "; it is not read");
      return -1;
    }
    if (text.status != ImportText::Status::Ok) {
      diagnostics_.error(codes::kImportUnreadable, d.spec_span,
                         "cannot import " + q(d.spec) + ": " + found.path + " " + text.message);
      return -1;
    }
    FileId id = sources_.add(found.path, std::move(text.text));
    key_index_[key] = out_.files.size();
    out_.files[index].imports[k].target = int(out_.files.size());  // a cycle found inside names it
    size_t target = visit(id, depth + 1);
    key_index_[key] = target;
    return int(target);
  }

  void report_cycle(std::vector<size_t>::iterator first, const ImportDirective& d) {
    auto name = [&](size_t i) { return sources_.file(out_.files[i].id).path(); };
    std::string chain = q(name(*first));
    for (auto it = first + 1; it != stack_.end(); ++it) chain += ", which imports " + q(name(*it));
    chain += ", which imports " + q(name(*first));
    Diagnostic& e = diagnostics_.error(codes::kImportCycle, d.span,
                                       "import cycle: " + chain + "; a file cannot import itself");
    // The other imports on the cycle, where each is written.
    for (auto it = first; it + 1 != stack_.end(); ++it)
      for (const ImportDirective& other : out_.files[*it].imports)
        if (other.target == int(*(it + 1))) {
          e.notes.push_back(
              DiagnosticNote{other.span, true, q(name(*it)) + " imports " + q(name(*(it + 1))) + " here"});
          break;
        }
    e.notes.push_back(
        DiagnosticNote{Span{}, false, "move what both files need into a third file that both import"});
  }

  SourceManager& sources_;
  ImportLoader* loader_;
  DiagnosticList& diagnostics_;
  ProgramFiles& out_;
  std::map<std::string, size_t> key_index_;
  std::vector<size_t> stack_;
  size_t bytes_ = 0;
};

}  // namespace

ProgramFiles load_program(SourceManager& sources, FileId root, ImportLoader* loader,
                          DiagnosticList& diagnostics) {
  ProgramFiles program;
  Loader(sources, loader, diagnostics, program).visit(root, 0);
  // Visible files, imports before importers (a cycle was reported and cut).
  for (size_t index : program.order) {
    ProgramFile& f = program.files[index];
    f.visible.insert(f.id);
    for (const ImportDirective& d : f.imports)
      if (d.target >= 0) {
        const std::set<FileId>& theirs = program.files[size_t(d.target)].visible;
        f.visible.insert(theirs.begin(), theirs.end());
      }
  }
  program.module = std::make_unique<Module>();
  std::map<FileId, std::vector<std::string_view>> struct_names;
  for (size_t index : program.order) {
    ProgramFile& f = program.files[index];
    std::vector<std::string_view> imported;
    for (FileId v : f.visible)
      if (v != f.id) imported.insert(imported.end(), struct_names[v].begin(), struct_names[v].end());
    size_t before = program.module->structs.size();
    parse_into(*program.module, f.tokens, sources.file(f.id).text(), f.id, imported, diagnostics);
    for (size_t s = before; s < program.module->structs.size(); ++s)
      struct_names[f.id].push_back(program.module->structs[s].name);
  }
  return program;
}

}  // namespace lightshop::compiler
