#pragma once
// The window's parameter model: one control per uniform of the program's interface, chosen by its
// type and its design metadata (docs/language.md, "Design metadata"), with the value it shows. No
// GL and no window: the ImGui front end draws what this describes.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lightshop/compiler/compiler.h"

namespace lightshop::live {

enum class Control {
  Slider,    // LtFloat / LtInt with both `min` and `max`
  Drag,      // a number without a full range (or `widget = "number"`)
  Color,     // LtColor, or `widget = "color"` on an LtVec3 / LtVec4
  Checkbox,  // LtBool
  Vector,    // LtVec2..4, LtIVec*, LtBVec*: one field per component
  Matrix,    // LtMat*: rows of fields
};

struct Parameter {
  compiler::UniformInfo info;
  Control control = Control::Drag;
  std::string label;                  // the metadata's label, else the name
  double min = 0, max = 1, step = 0;  // step 0: continuous (integers step by 1)
  bool has_range = false;
  std::vector<double> value;  // what the frame is drawn with
  bool changed = false;       // set in the window since the scene was last read or saved
};

// Which control a uniform gets.
Control control_for(const compiler::UniformInfo& u);

class Parameters {
 public:
  // After a program (re)loads: the controls of its interface. `effective` gives each uniform's
  // value from the program default, the scene's [uniforms] and --set. Values changed in the window
  // survive for uniforms of the same name and type.
  template <class Effective>
  void rebind(const compiler::ProgramInterface& interface, Effective effective) {
    std::vector<Parameter> next;
    for (const compiler::UniformInfo& u : interface.uniforms) {
      Parameter p = make(u);
      p.value = effective(u);
      for (const Parameter& old : list_)
        if (old.changed && old.info.name == u.name && old.info.type == u.type) {
          p.value = old.value;
          p.changed = true;
        }
      next.push_back(std::move(p));
    }
    list_ = std::move(next);
  }
  std::vector<Parameter>& list() { return list_; }
  const std::vector<Parameter>& list() const { return list_; }
  Parameter* find(const std::string& name);
  // Sets a value from the window: clamped to the metadata's range (a typed-in number may leave a
  // slider's range only where no range is declared), integers and booleans rounded.
  void set(Parameter& p, std::vector<double> value);
  // After "save parameters": the values are the scene's now.
  void mark_saved() {
    for (Parameter& p : list_) p.changed = false;
  }

 private:
  static Parameter make(const compiler::UniformInfo& u);
  std::vector<Parameter> list_;
};

// A value as `--set` and scene files write it: `0.25`, `true`, `[1, 0.5, 0.5, 1]`; integers
// without a decimal point. Shortest text that reads back as the same double.
std::string format_value(const Parameter& p);
std::string format_value(const compiler::UniformInfo& u, const std::vector<double>& value);

// A uniform's new value for the scene file: its TOML text (format_value) and the numbers it holds.
struct UniformText {
  std::string name;
  std::string text;
  std::vector<double> values;
};

// The scene text with `[uniforms]` holding `values`: existing keys are replaced in place (comments
// and the rest of the file kept), new ones appended to the table, the table appended when the file
// has none. nullopt, with `why`, when the scene does not parse or its uniforms are written in a
// form this cannot edit (an inline table, dotted keys): the result is parsed and compared before
// it is returned. `path` is the scene file's (for the parse).
std::optional<std::string> with_uniforms(const std::string& scene_text, const std::filesystem::path& path,
                                         const std::vector<UniformText>& values, std::string& why);

}  // namespace lightshop::live
