#include "builtins.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

#include "lightshop/compiler/vocabulary.h"
#include "lightshop/stdlib/embedded.h"
#include "lightshop/stdlib/snippets.h"

namespace lightshop::compiler {

std::string BuiltinOverload::signature() const {
  std::vector<SignatureParam> shown;
  for (const BuiltinParam& p : params) shown.push_back(SignatureParam{"", p.type->name, p.name});
  return format_signature(result ? result->name : "?", name, shown);
}

bool Library::has_function(std::string_view name) const { return find(name) != nullptr; }

const std::vector<int>* Library::find(std::string_view name) const {
  auto it = by_name.find(name);
  return it == by_name.end() ? nullptr : &it->second;
}

namespace {

std::string trim(std::string s) {
  size_t b = s.find_first_not_of(" \t");
  size_t e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// Sizes a generic type name ranges over; {1} for concrete types.
struct Generic {
  bool generic = false;
  int min_size = 1, max_size = 1;
};

Generic generic_of(const std::string& t) {
  if (t == "genF" || t == "genI" || t == "genB") return {true, 1, 4};
  if (t == "vecF" || t == "vecI" || t == "vecB") return {true, 2, 4};
  if (t == "mat") return {true, 3, 4};
  return {};
}

const Type* resolve(TypeTable& types, const std::string& t, int size, ParamTag* tag) {
  if (tag) *tag = ParamTag::None;
  if (t == "genF" || t == "vecF") return types.vector(TypeKind::Float, size);
  if (t == "genI" || t == "vecI") return types.vector(TypeKind::Int, size);
  if (t == "genB" || t == "vecB") return types.vector(TypeKind::Bool, size);
  if (t == "mat") return types.matrix(size);
  if (t == "LtCameraId") {
    if (tag) *tag = ParamTag::Camera;
    return types.integer();
  }
  if (t == "LtLightFieldId") {
    if (tag) *tag = ParamTag::LightField;
    return types.integer();
  }
  const Type* r = types.by_name(t);
  if (!r) throw std::logic_error("library.def: unknown type " + t);
  return r;
}

Library parse_library() {
  TypeTable types;
  Library lib;
  std::istringstream in{std::string(stdlib::library_definition())};
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::string doc;
    size_t bar = line.find(" | ");
    if (bar != std::string::npos) {
      doc = trim(line.substr(bar + 3));
      line = trim(line.substr(0, bar));
    }
    if (line.rfind("constant ", 0) == 0) {
      std::istringstream words(line.substr(9));
      std::string type, name, eq, value;
      words >> type >> name >> eq >> value;
      lib.constants.push_back(BuiltinConstant{name, resolve(types, type, 1, nullptr), std::stod(value), doc});
      continue;
    }
    if (line.rfind("function ", 0) != 0) continue;
    line = line.substr(9);
    size_t open = line.find('('), close = line.find(')');
    std::string head = trim(line.substr(0, open));
    std::string params_text = line.substr(open + 1, close - open - 1);
    std::string tail = trim(line.substr(close + 1));
    size_t space = head.find(' ');
    std::string result = head.substr(0, space), name = trim(head.substr(space + 1));
    std::vector<std::pair<std::string, std::string>> params;
    std::istringstream ps(params_text);
    std::string param;
    while (std::getline(ps, param, ',')) {
      param = trim(param);
      if (param.empty()) continue;
      size_t sp = param.find(' ');
      params.emplace_back(param.substr(0, sp), trim(param.substr(sp + 1)));
    }
    // tail: "=> glsl [snippet=S] [lower=L] [holds=H] [uses=U] [cost=N] [fold=no] [widen]"
    std::istringstream tw(tail);
    std::string arrow, glsl, word, snippet;
    BuiltinLowering lowering = BuiltinLowering::Call;
    LightFieldUse holds = LightFieldUse::None;
    FrameInput uses = FrameInput::None;
    int64_t cost = 0;
    bool foldable = true, widen = false;
    tw >> arrow >> glsl;
    while (tw >> word) {
      if (word.rfind("snippet=", 0) == 0)
        snippet = word.substr(8);
      else if (word == "lower=value")
        lowering = BuiltinLowering::Value;
      else if (word == "lower=per_lf")
        lowering = BuiltinLowering::PerLightField;
      else if (word == "lower=camera_ray")
        lowering = BuiltinLowering::CameraRay;
      else if (word == "holds=color")
        holds = LightFieldUse::Color;
      else if (word == "holds=rays")
        holds = LightFieldUse::Rays;
      else if (word == "holds=depth")
        holds = LightFieldUse::Depth;
      else if (word == "uses=time")
        uses = FrameInput::Time;
      else if (word == "uses=resolution")
        uses = FrameInput::Resolution;
      else if (word == "uses=mouse")
        uses = FrameInput::Mouse;
      else if (word == "uses=keys")
        uses = FrameInput::Keys;
      else if (word == "uses=frame")
        uses = FrameInput::Frame;
      else if (word.rfind("cost=", 0) == 0)
        cost = std::stoll(word.substr(5));
      else if (word == "fold=no")
        foldable = false;
      else if (word == "widen")
        widen = true;
      else
        throw std::logic_error("library.def: unknown attribute `" + word + "` of " + name);
    }
    if ((lowering == BuiltinLowering::PerLightField) != (holds != LightFieldUse::None))
      throw std::logic_error("library.def: " + name + ": `holds` goes with `lower=per_lf`, and only with it");
    if (holds != LightFieldUse::None) {
      lib.snippet_holds[snippet] = holds;
      lib.lookup_cost = std::max(lib.lookup_cost, cost);
    }
    Generic g = generic_of(result);
    for (const auto& p : params) {
      Generic pg = generic_of(p.first);
      if (pg.generic) g = pg.min_size > g.min_size || !g.generic ? pg : g;
    }
    for (int size = g.min_size; size <= g.max_size; ++size) {
      BuiltinOverload o;
      o.name = name;
      o.result = resolve(types, result, size, nullptr);
      for (const auto& p : params) {
        BuiltinParam bp;
        bp.type = resolve(types, p.first, size, &bp.tag);
        bp.name = p.second;
        o.params.push_back(bp);
      }
      o.glsl = glsl;
      o.snippet = snippet;
      o.lowering = lowering;
      o.doc = doc;
      o.is_library = name.rfind("Li", 0) == 0;
      o.foldable = foldable;
      o.widen = widen;
      o.holds = holds;
      o.uses = uses;
      o.cost = cost;
      // `min(genF, LtFloat)` at size 1 repeats `min(genF, genF)`: keep the first.
      bool duplicate = false;
      for (const BuiltinOverload& other : lib.overloads) {
        if (other.name != o.name || other.params.size() != o.params.size()) continue;
        bool same = true;
        for (size_t k = 0; k < o.params.size(); ++k) same &= other.params[k].type == o.params[k].type;
        duplicate |= same;
      }
      if (!duplicate) lib.overloads.push_back(std::move(o));
    }
  }
  // Every snippet the table names, and every one those require, must exist: the writer could
  // not print the program otherwise, so this is refused before any program is checked.
  std::vector<std::string> pending;
  for (const BuiltinOverload& o : lib.overloads)
    if (!o.snippet.empty()) pending.push_back(o.snippet);
  std::set<std::string> seen;
  while (!pending.empty()) {
    std::string name = std::move(pending.back());
    pending.pop_back();
    if (!seen.insert(name).second) continue;
    const stdlib::Snippet* s = stdlib::find_snippet(name);
    if (!s) throw std::logic_error("library.def: no snippet stdlib/glsl/" + name + ".glsl");
    pending.insert(pending.end(), s->requires_.begin(), s->requires_.end());
  }
  for (size_t i = 0; i < lib.overloads.size(); ++i) {
    auto& list = lib.by_name[lib.overloads[i].name];
    if (list.empty()) lib.names.push_back(lib.overloads[i].name);
    list.push_back(int(i));
  }
  return lib;
}

}  // namespace

const Library& standard_library() {
  static const Library library = parse_library();
  return library;
}

}  // namespace lightshop::compiler
