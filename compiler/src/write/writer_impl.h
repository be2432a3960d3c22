#pragma once
// Prints a checked program as GLSL. Deterministic by construction: everything is emitted in
// source order or in sorted order (snippets by name, light fields by id), never in hash order.
//
// Parenthesisation rule: every binary, conditional and assignment expression that is an operand
// of another operator is wrapped in parentheses; nothing else is. The output therefore never
// depends on GLSL's precedence table matching ours.
//
// Every implicit conversion the checker allowed is made explicit (`float(i)`, `vec3(s)`), since
// GLSL ES 3.00 has none and exact types keep GLSL's own overload resolution out of the picture.
//
// The writer's state, shared by the files that print one part each: glsl_writer.cpp (naming, the
// text helpers and the sections of the program: header, library snippets, globals, functions),
// write/statements.cpp (statements, loops and their limits, ray hoisting) and
// write/expressions.cpp. It reads a const checked program and the namer's side map
// (write/names.h); the ProgramInterface is made from the program alone (write/interface.cpp).
// Only glsl_writer.cpp's write_glsl() constructs it.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>

#include "../glsl_writer.h"
#include "../integer_division.h"
#include "../loop_shape.h"
#include "../ray_hoisting.h"
#include "../spirv_layout.h"
#include "lightshop/stdlib/snippets.h"

namespace lightshop::compiler {

class Writer {
 public:
  Writer(const Module& module, const CheckedProgram& program, const GlslNames& names,
         const SourceManager& sources, const std::vector<FileId>& files, const CompileOptions& options)
      : module_(module),
        program_(program),
        names_(names),
        sources_(sources),
        files_(files),
        file_(sources.file(files.front())),
        target_(options.target),
        loop_status_(options.loop_status),
        lines_(options.line_directives),
        layouts_(options.lightfield_layouts),
        display_rays_(options.display_rays),
        depth_output_(options.depth_output) {}
  WriterOutput run();

 private:
  // ---------------------------------------------------------------- text helpers (glsl_writer.cpp)
  void line(const std::string& text);
  void raw(const std::string& text);
  void map_to_source(Span span);
  void map_to_generated();
  // ---------------------------------------------------------------- sections of the program
  // (glsl_writer.cpp)
  void header();
  static std::string base_name(const std::string& path);

  // A snippet body may be divided into sections by `//! function: NAME` lines; the text before
  // the first section is always emitted, a section only when NAME is used: called by the
  // program, or named by another emitted part. So a program that calls only `LiOver` gets only
  // `ls_over`, and one that never calls `LiTime()` has no `ls_time`.
  struct Section {
    std::string name;  // empty: the preamble
    std::string text;
  };
  struct Part {
    std::string heading;
    std::vector<Section> sections;
  };
  static std::vector<Section> split_sections(std::string_view body);

  static void add_section_names(std::string_view text, const std::set<std::string, std::less<>>& sections,
                                std::set<std::string, std::less<>>& needed);
  void emit_snippets();
  void emit_dispatchers();
  void emit_globals();
  static std::string declaration(const Type* t, const std::string& name);
  void emit_function(int f);
  void footer();
  // ---------------------------------------------------------------- statements (write/statements.cpp)
  void stmt(const Stmt* s);
  void body(const Stmt* s);
  void statements(std::span<const Stmt* const> list);

  // ---------------------------------------------------------------- loops (write/statements.cpp)
  // Every loop is defined the same on every driver (docs/language.md, "Loops and their limit").
  // llvmpipe ends every loop once the loops of one invocation together have made 65 535 passes
  // (one counter per shader, never reset; an ended loop is not reported), so the language has two
  // counters per pixel: one per loop statement (never reset), which ends the pixel's program at
  // the iteration past kLoopIterationLimit, and one for the passes of all loops, which ends it at
  // the pass past kLoopPassLimit, before any driver would. Either records the loop in
  // ls_loop_status, which main() writes to a second output the runtime reads after the frame;
  // once a status is recorded every loop ends at its next pass.
  //
  // A light loop (no loop inside, a body lighter than kHeavyLoopBody) makes two iterations per
  // pass, its body emitted twice, so that it can reach the iteration limit within the pass limit;
  // other loops are emitted once (loop_shape.h decides). Each copy of the body is a block of its
  // own; `continue` becomes a flag that skips the rest of the copy (a GLSL `continue` would skip
  // the copies after it); `break` leaves the whole loop.

  struct LoopScope {
    int id;
    bool has_continue;
  };
  // Whether `s` or a statement inside it matches `pred`, looking into nested loops only when
  // `into_loops`.
  template <class Pred>
  static bool any_statement(const Stmt* s, bool into_loops, const Pred& pred) {
    if (!s) return false;
    if (pred(s)) return true;
    for (const Stmt* c : s->body)
      if ((into_loops || !is_loop(c)) && any_statement(c, into_loops, pred)) return true;
    for (const Stmt* c : {s->then_branch, s->else_branch})
      if ((into_loops || !is_loop(c)) && any_statement(c, into_loops, pred)) return true;
    return false;
  }
  static bool is_continue(const Stmt* s) { return s->kind == StmtKind::Continue; }
  static bool may_continue(const Stmt* s) { return !is_loop(s) && any_statement(s, false, is_continue); }
  static int count_loops(const Stmt* s);
  void emit_loop_state();
  void loop(const Stmt* s);
  void hoist_rays(const Stmt* s);
  std::string get_ray(const Expr* e);

  // ---------------------------------------------------------------- expressions (write/expressions.cpp)
  std::string paren(const Expr* e) {
    return is_operator(e) && !e->checked.converted_to ? operand(e) : "(" + expr(e) + ")";
  }
  static std::string float_literal(std::string_view text);
  static std::string number(double v, const Type* t);
  static bool is_operator(const Expr* e);
  std::string operand(const Expr* e);
  std::string expr(const Expr* e);
  std::string args(const ExprList& operands, size_t from = 0);
  std::string widened_args(const ExprList& operands, const BuiltinOverload& o);
  std::string raw_expr(const Expr* e);
  std::string operand_unary(const Expr* e);
  std::string call(const Expr* e);
  std::string integer_division(std::string_view function, const Expr* e);
  bool glsl_constant(const Expr* e) const;
  const Module& module_;
  const CheckedProgram& program_;
  const GlslNames& names_;
  const SourceManager& sources_;
  const std::vector<FileId>& files_;  // the program's files, by `#line` source string (1 first)
  const SourceFile& file_;            // the program's own file
  Target target_;
  LoopStatusOutput loop_status_;
  bool lines_;
  const std::map<int, LightFieldLayout>& layouts_;  // by light-field id (CompileOptions)
  bool display_rays_ = false;                       // CompileOptions::display_rays
  bool display_setup_ = false;  // display_rays_ and the camera snippet is emitted: main sets the ray up
  std::optional<CompileOptions::DepthOutput> depth_output_;
  std::ostringstream out_;
  int indent_ = 0;
  int output_line_ = 0;    // lines written so far
  int mapped_line_ = 1;    // the line number the driver assigns to the next line
  int mapped_string_ = 1;  // the source string of mapped lines (`#line L S`)
  bool in_source_ = false;
  std::vector<std::string> bool_uniforms_;  // SPIR-V: copies of LtBool uniforms, run first in main()
  // Globals whose constant initialiser is no GLSL constant expression (glsl_constant), set in
  // main() after the copies above, in source order, before the program runs.
  std::set<int> deferred_globals_;
  std::vector<std::string> deferred_initialisers_;
  int loop_count_ = 0;                                // loop statements in the emitted functions
  std::vector<Span> loops_emitted_;                   // by status index
  std::vector<LoopScope> loops_;                      // the loops around the statement being emitted
  int focal_count_ = 0;                               // hoisted focal points so far (ls_focalN)
  std::map<const Expr*, std::string> hoisted_focal_;  // LiGetRay call → its hoisted focal point
  std::set<const Expr*> sampled_rays_;                // rays that are LiSampleLF's argument
};

}  // namespace lightshop::compiler
