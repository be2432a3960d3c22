#pragma once
// The reference interpreter: runs a checked LightShop program on the CPU, one pixel at a time,
// with GLSL's semantics (32-bit float arithmetic, wrapping 32-bit integers, GLSL's conversions,
// swizzles, out/inout parameters copied back at return). Light fields are sampled with the
// light-field library's CPU reference sampler; cameras, frame state and uniforms are the inputs
// docs/glsl-interface.md gives a GL shader. No GL.
//
//   auto program = interp::Program::compile(sources, file, options, diagnostics);
//   interp::Inputs inputs = ...;             // cameras, light fields, uniforms, frame state
//   interp::Machine machine(*program, inputs);
//   interp::Color c = machine.run_pixel(x, y);   // x, y from the lower-left
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lightshop/compiler/checked_tree.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/sampler.h"

namespace lightshop::compiler {
struct Type;
struct Expr;
struct Stmt;
struct FunctionDecl;
}  // namespace lightshop::compiler

namespace lightshop::interp {

// One 32-bit lane: a float, an int or a bool (0/1), as the value's type says.
union Lane {
  float f;
  int32_t i;
};

// A value of any LightShop type: scalars, vectors and matrices (column-major) use lanes [0, n);
// a ray is pos in lanes 0–2 and dir in 3–5; arrays hold their elements.
struct Value {
  const compiler::Type* type = nullptr;
  std::array<Lane, 16> lanes{};
  std::vector<Value> elements;
};

struct Color {
  float r = 0, g = 0, b = 0, a = 0;
};

// A camera as the shader's LsCamera holds it (single precision, derived fields included).
struct CameraInput {
  float position[3] = {0, 0, 0};
  float lower_left[3] = {-1, -1, -1};
  float right[3] = {2, 0, 0};
  float up[3] = {0, 2, 0};
  float lens_right[3] = {0, 0, 0};
  float lens_up[3] = {0, 0, 0};
  float focal_scale = 1;
};

// A light field the program samples: the data (not owned) and its scene binding.
struct LightFieldInput {
  const lightfield::LightField* data = nullptr;
  std::array<double, 16> world_to_local{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // row-major
  std::array<double, 16> local_to_world{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  lightfield::Sampling sampling = lightfield::Sampling::quadralinear;
  lightfield::Wrap wrap = lightfield::Wrap::border;
};

struct Inputs {
  int width = 1, height = 1;
  float time = 0;
  float mouse[4] = {0, 0, 0, 0};
  uint32_t keys[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int frame_index = 0, frame_count = 1;  // LiFrameIndex(), LiFrameCount()
  std::vector<CameraInput> cameras;      // slot i is ls_cameras[i]; missing slots are the default camera
  std::map<int, LightFieldInput> lightfields;  // by id; an id without an entry samples transparent black
  // User uniforms by LightShop name: scalars, vector components, matrices column by column.
  // A uniform without an entry has its default (or 0).
  std::map<std::string, std::vector<double>> uniforms;
};

class Tracer;

class Program {
 public:
  // Checks the program (as compile() does). nullptr on errors, which are in `diagnostics`.
  static std::unique_ptr<Program> compile(SourceManager& sources, FileId file,
                                          const compiler::CompileOptions& options,
                                          DiagnosticList& diagnostics);
  ~Program();
  const compiler::CheckedTree& tree() const { return *tree_; }
  const compiler::ProgramInterface& interface() const { return tree_->interface; }
  const SourceManager& sources() const { return sources_; }
  FileId file() const { return tree_->file; }

 private:
  friend class Machine;
  Program(const SourceManager& sources, std::unique_ptr<compiler::CheckedTree> tree);
  const SourceManager& sources_;
  std::unique_ptr<compiler::CheckedTree> tree_;
  std::vector<int> builtin_ops_;  // library overload index -> operation
  // Every loop statement as GL numbers and emits it (docs/glsl-interface.md): its index in
  // interface().loops, and the iterations it makes per pass (the compiler's decision).
  struct LoopInfo {
    int id = 0;
    int iterations_per_pass = 1;
  };
  std::unordered_map<const compiler::Stmt*, LoopInfo> loops_;
};

// One thread's evaluator of a program under fixed inputs. Not thread-safe: use one per thread.
class Machine {
 public:
  Machine(const Program& program, const Inputs& inputs);
  ~Machine();
  // The colour of output pixel (x, y), counted from the lower-left (the program sees x+0.5, y+0.5).
  // Loops are bounded as in GL (docs/language.md, "Loops and their limit": compiler::
  // kLoopIterationLimit iterations per loop statement, compiler::kLoopPassLimit passes of all
  // loops, each counted per pixel): the iteration or pass past a limit ends the pixel's program,
  // its colour is then transparent black and loop_status() says which loop stopped it.
  Color run_pixel(int x, int y, Tracer* tracer = nullptr);
  // The last pixel's: 0 when every loop finished, else compiler::loop_status_code() of the loop
  // that stopped it, the value GL writes to `ls_loop_status_out`.
  int loop_status() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Whether the interpreter implements library function `name` (every name of library.def should).
bool implements_library_function(std::string_view name);

// Formats a value as the trace shows it: `0.25`, `(1, 0, 0.5)`, `ray(pos (0, 0, 1), dir (0, 0, -1))`.
std::string format_value(const Value& value);

}  // namespace lightshop::interp
