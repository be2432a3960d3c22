#include "lightshop/interp/interpreter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "library.h"
#include "lightshop/compiler/compiler.h"
#include "lightshop/interp/trace.h"
#include "loop_shape.h"
#include "values.h"

namespace lightshop::interp {

using compiler::CheckedProgram;
using compiler::Expr;
using compiler::ExprKind;
using compiler::FunctionDecl;
using compiler::Op;
using compiler::OpClass;
using compiler::ParamQualifier;
using compiler::Stmt;
using compiler::StmtKind;
using compiler::SymbolInfo;
using compiler::SymbolKind;

Program::Program(const SourceManager& sources, std::unique_ptr<compiler::CheckedTree> tree)
    : sources_(sources), tree_(std::move(tree)) {
  const auto& overloads = tree_->program->library.overloads;
  builtin_ops_.reserve(overloads.size());
  for (const auto& o : overloads) builtin_ops_.push_back(library_op(o.name));
  // Loops by their span, as the writer lists them, so that a status names the loop GL's would.
  const std::vector<Span>& emitted = tree_->interface.loops;
  for (const Stmt& s : tree_->module->stmts) {
    if (!compiler::is_loop(&s)) continue;
    for (size_t i = 0; i < emitted.size(); ++i)
      if (emitted[i].file == s.span.file && emitted[i].begin == s.span.begin && emitted[i].end == s.span.end)
        loops_[&s] = {static_cast<int>(i), compiler::iterations_per_pass(*tree_->program, &s)};
  }
}

Program::~Program() = default;

std::unique_ptr<Program> Program::compile(SourceManager& sources, FileId file,
                                          const compiler::CompileOptions& options,
                                          DiagnosticList& diagnostics) {
  auto tree = compiler::check_tree(sources, file, options, diagnostics);
  if (!tree) return nullptr;
  return std::unique_ptr<Program>(new Program(sources, std::move(tree)));
}

namespace {

// Where an assignment writes: a whole value, or some of its lanes (swizzles, vector components,
// matrix columns, ray fields).
struct Place {
  Value* value = nullptr;
  int count = -1;  // -1: the whole value
  std::array<int8_t, 16> lanes{};
};

enum class Flow { Normal, Break, Continue, Return };

// Thrown when a loop limit ends the pixel's program (caught by run_pixel).
struct LoopStopped {};
// Thrown when a traced pixel reaches the trace's step limit (interp::kTraceStepLimit).
struct TraceStopped {};

int swizzle_index(char c) {
  switch (c) {
    case 'x':
    case 'r':
    case 's':
      return 0;
    case 'y':
    case 'g':
    case 't':
      return 1;
    case 'z':
    case 'b':
    case 'p':
      return 2;
    default:
      return 3;
  }
}

// A library call's label in a trace: `LiSampleLF(cards, …)` (its first argument as written when
// it is a name or a number).
std::string call_label(const Expr* e) {
  std::string label(e->text);
  label += "(";
  if (!e->operands.empty()) {
    const Expr* first = e->operands[0];
    if (first->kind == ExprKind::Name || first->kind == ExprKind::IntLiteral)
      label += std::string(first->text);
    else
      label += "…";
    if (e->operands.size() > 1) label += ", …";
  }
  return label + ")";
}

// The text of an assignment target as written (`col`, `ray.dir`, `w[i]`).
std::string target_label(const SourceManager& sources, const Expr* e) {
  const std::string& text = sources.file(e->span.file).text();
  if (e->span.end <= text.size() && e->span.begin < e->span.end)
    return text.substr(e->span.begin, e->span.end - e->span.begin);
  return "?";
}

}  // namespace

struct Machine::Impl {
  Impl(const Program& p, const Inputs& i)
      : program(p),
        checked(*p.tree().program),
        inputs(i),
        library{i, std::max(1, p.interface().num_cameras)} {
    slots.resize(checked.symbols.size());
    for (size_t s = 0; s < checked.symbols.size(); ++s) {
      const SymbolInfo& info = checked.symbols[s];
      if (info.type && (info.kind == SymbolKind::Variable || info.kind == SymbolKind::Constant ||
                        info.kind == SymbolKind::Parameter || info.kind == SymbolKind::Uniform))
        slots[s] = make_value(info.type);
    }
    // Globals in source order; uniforms are set once, the others at every pixel.
    for (const compiler::TopLevel& item : p.tree().module->items) {
      if (item.kind != compiler::TopLevel::Global || !item.global->declaration) continue;
      for (const compiler::Declarator& d : item.global->declaration->declarators) {
        if (d.symbol < 0) continue;
        if (item.global->kind == compiler::GlobalKind::Uniform)
          set_uniform(d.symbol);
        else
          globals.emplace_back(d.symbol, d.init);
      }
    }
  }

  void set_uniform(int symbol) {
    const SymbolInfo& info = checked.symbols[size_t(symbol)];
    std::vector<double> values;
    for (const compiler::UniformInfo& u : program.interface().uniforms)
      if (u.name == info.name) values = u.default_value;
    if (auto it = inputs.uniforms.find(info.name); it != inputs.uniforms.end()) values = it->second;
    Value& v = slots[size_t(symbol)];
    const int n = lane_count(info.type);
    if (static_cast<int>(values.size()) != n) values.assign(size_t(n), 0.0);
    for (int k = 0; k < n; ++k) {
      switch (info.type->base()) {
        case TypeKind::Float:
          v.lanes[k].f = static_cast<float>(values[k]);
          break;
        // Truncated toward zero and clamped, as the GL renderer binds them (LtInt(x)).
        case TypeKind::Int:
          v.lanes[k].i = static_cast<int32_t>(std::clamp(std::trunc(values[k]), -2147483648.0, 2147483647.0));
          break;
        default:
          v.lanes[k].i = values[k] != 0.0 ? 1 : 0;
          break;
      }
    }
  }

  // ------------------------------------------------------------------ values
  Value convert(Value v, const Type* to) const {
    if (!to || v.type == to) return v;
    const TypeKind from_base = v.type->base(), to_base = to->base();
    Value out = make_value(to);
    const int n = lane_count(to);
    if (v.type->is_scalar() && !to->is_scalar()) {
      const Lane l = convert_lane(v.lanes[0], from_base, to_base);
      for (int k = 0; k < n; ++k) out.lanes[k] = l;
    } else {
      for (int k = 0; k < n; ++k) out.lanes[k] = convert_lane(v.lanes[k], from_base, to_base);
    }
    return out;
  }

  Value scalar(const Type* t, double value) const {
    Value v = make_value(t);
    switch (t->kind) {
      case TypeKind::Float:
        v.lanes[0].f = static_cast<float>(value);
        break;
      case TypeKind::Int:
        v.lanes[0].i = static_cast<int32_t>(value);
        break;
      default:
        v.lanes[0].i = value != 0 ? 1 : 0;
        break;
    }
    return v;
  }

  // ------------------------------------------------------------------ expressions
  Value eval(const Expr* e) {
    if (tracer && !tracer->step()) throw TraceStopped{};
    const Type* to = e->checked.converted_to;
    // A converted constant scalar is the folded value (what the GLSL writer emits as a literal).
    if (to && to->is_scalar() && e->checked.has_value && e->checked.type && e->checked.type->is_scalar())
      return scalar(to, e->checked.constant_value);
    Value v = eval_raw(e);
    if (to && to != v.type) return convert(std::move(v), to);
    return v;
  }

  Value eval_raw(const Expr* e) {
    switch (e->kind) {
      case ExprKind::IntLiteral:
        return scalar(e->checked.type, e->checked.constant_value);
      case ExprKind::FloatLiteral: {
        std::string text(e->text);
        if (!text.empty() && (text.back() == 'f' || text.back() == 'F')) text.pop_back();
        Value v = make_value(e->checked.type);
        v.lanes[0].f = std::strtof(text.c_str(), nullptr);
        return v;
      }
      case ExprKind::BoolLiteral:
        return scalar(e->checked.type, e->text == "true" ? 1 : 0);
      case ExprKind::ArrayLength:
        return scalar(e->checked.type, e->checked.constant_value);
      case ExprKind::Name: {
        const SymbolInfo& s = checked.symbols[size_t(e->checked.symbol)];
        if (s.kind == SymbolKind::BuiltinConstant || s.kind == SymbolKind::SceneCamera ||
            s.kind == SymbolKind::SceneLightField)
          return scalar(s.type, s.value);
        const Value& v = slots[size_t(e->checked.symbol)];
        if (tracer && !v.elements.empty() && !tracer->step(int64_t(v.elements.size()))) throw TraceStopped{};
        return v;
      }
      case ExprKind::Unary:
        return unary(e);
      case ExprKind::Binary:
        return binary(e);
      case ExprKind::Assign:
        return assign(e);
      case ExprKind::Ternary: {
        const bool c = eval(e->operands[0]).lanes[0].i != 0;
        return eval(e->operands[c ? 1 : 2]);
      }
      case ExprKind::Call:
        return call(e);
      case ExprKind::Construct:
        return construct(e);
      case ExprKind::Member: {
        if (e->checked.field >= 0) {
          // A field of a variable is read where it is, without a copy of the struct.
          if (const Value* field = reference(e)) return *field;
          Value base = eval(e->operands[0]);
          return std::move(base.elements[size_t(e->checked.field)]);
        }
        Value base = eval(e->operands[0]);
        Value out = make_value(e->checked.type);
        if (base.type->kind == TypeKind::Ray) {
          const int offset = e->text == "dir" ? 3 : 0;
          for (int k = 0; k < 3; ++k) out.lanes[k] = base.lanes[offset + k];
          return out;
        }
        for (size_t k = 0; k < e->text.size(); ++k) out.lanes[k] = base.lanes[swizzle_index(e->text[k])];
        return out;
      }
      case ExprKind::Index: {
        // An element of an array variable is read where it is, without a copy of the array.
        if (e->operands[0]->checked.type->kind == TypeKind::Array)
          if (const Value* element = reference(e)) return *element;
        Value base = eval(e->operands[0]);
        const int i = index_of(base.type, eval(e->operands[1]).lanes[0].i);
        if (base.type->kind == TypeKind::Array) return std::move(base.elements[size_t(i)]);
        Value out = make_value(e->checked.type);
        if (base.type->is_matrix()) {
          const int n = base.type->size;
          for (int k = 0; k < n; ++k) out.lanes[k] = base.lanes[i * n + k];
        } else {
          out.lanes[0] = base.lanes[i];
        }
        return out;
      }
      case ExprKind::PreIncrement:
      case ExprKind::PostIncrement: {
        Place p = place(e->operands[0]);
        Value old = read(p, e->operands[0]->checked.type);
        Value next = old;
        const int n = lane_count(old.type);
        const bool up = e->op == Op::Increment;
        for (int k = 0; k < n; ++k) {
          if (old.type->base() == TypeKind::Float)
            next.lanes[k].f = up ? old.lanes[k].f + 1.0f : old.lanes[k].f - 1.0f;
          else
            next.lanes[k].i = up ? wrap_add(old.lanes[k].i, 1) : wrap_sub(old.lanes[k].i, 1);
        }
        write(p, next);
        return e->kind == ExprKind::PreIncrement ? next : old;
      }
      case ExprKind::Error:
        break;
    }
    return make_value(e->checked.type);
  }

  // The value an expression names in place, when it is a variable or an element of an array
  // variable (indices evaluated in order, as eval() would); nullptr otherwise.
  const Value* reference(const Expr* e) {
    if (e->kind == ExprKind::Name) {
      const SymbolInfo& s = checked.symbols[size_t(e->checked.symbol)];
      if (s.kind == SymbolKind::BuiltinConstant || s.kind == SymbolKind::SceneCamera ||
          s.kind == SymbolKind::SceneLightField)
        return nullptr;
      return &slots[size_t(e->checked.symbol)];
    }
    if (e->kind == ExprKind::Index && e->operands[0]->checked.type->kind == TypeKind::Array) {
      const Expr* array = e->operands[0];
      if (array->checked.converted_to && array->checked.converted_to != array->checked.type) return nullptr;
      const Value* base = reference(array);
      if (!base) return nullptr;
      const int i = index_of(base->type, eval(e->operands[1]).lanes[0].i);
      return &base->elements[size_t(i)];
    }
    if (e->kind == ExprKind::Member && e->checked.field >= 0) {
      const Expr* record = e->operands[0];
      if (record->checked.converted_to && record->checked.converted_to != record->checked.type)
        return nullptr;
      const Value* base = reference(record);
      if (!base) return nullptr;
      return &base->elements[size_t(e->checked.field)];
    }
    return nullptr;
  }

  // A run-time index outside the value is undefined in GLSL; the interpreter clamps it.
  static int index_of(const Type* t, int32_t i) {
    const int size = t->kind == TypeKind::Array ? t->size : t->size;
    if (i < 0) return 0;
    if (i >= size) return size - 1;
    return i;
  }

  Value unary(const Expr* e) {
    Value v = eval(e->operands[0]);
    const int n = lane_count(v.type);
    const TypeKind base = v.type->base();
    for (int k = 0; k < n; ++k) {
      switch (e->op) {
        case Op::Negate:
          if (base == TypeKind::Float)
            v.lanes[k].f = -v.lanes[k].f;
          else
            v.lanes[k].i = wrap_neg(v.lanes[k].i);
          break;
        case Op::LogicalNot:
          v.lanes[k].i = v.lanes[k].i ? 0 : 1;
          break;
        case Op::BitNot:
          v.lanes[k].i = ~v.lanes[k].i;
          break;
        default:
          break;  // unary `+`
      }
    }
    return v;
  }

  // `a op b` on values already converted as the checker said; `result` is the expression's type.
  Value arithmetic(Op op, const Value& a, const Value& b, const Type* result) {
    Value out = make_value(result);
    if (op == Op::Multiply && a.type->is_matrix() && b.type->is_matrix()) {
      matrix_product(a, b, out);
      return out;
    }
    if (op == Op::Multiply && a.type->is_matrix() && b.type->is_vector()) {
      matrix_times_vector(a, b, out);
      return out;
    }
    if (op == Op::Multiply && a.type->is_vector() && b.type->is_matrix()) {
      vector_times_matrix(a, b, out);
      return out;
    }
    const int n = lane_count(result);
    const bool sa = a.type->is_scalar(), sb = b.type->is_scalar();
    const bool floats = result->base() == TypeKind::Float;
    for (int k = 0; k < n; ++k) {
      const Lane x = a.lanes[sa ? 0 : k], y = b.lanes[sb ? 0 : k];
      Lane r;
      r.i = 0;
      if (floats) {
        switch (op) {
          case Op::Add:
            r.f = x.f + y.f;
            break;
          case Op::Subtract:
            r.f = x.f - y.f;
            break;
          case Op::Multiply:
            r.f = x.f * y.f;
            break;
          default:
            r.f = x.f / y.f;
            break;
        }
      } else {
        switch (op) {
          case Op::Add:
            r.i = wrap_add(x.i, y.i);
            break;
          case Op::Subtract:
            r.i = wrap_sub(x.i, y.i);
            break;
          case Op::Multiply:
            r.i = wrap_mul(x.i, y.i);
            break;
          case Op::Divide:
            r.i = divide_ints(x.i, y.i);
            break;
          case Op::Remainder:
            r.i = remainder_ints(x.i, y.i);
            break;
          case Op::BitAnd:
            r.i = x.i & y.i;
            break;
          case Op::BitOr:
            r.i = x.i | y.i;
            break;
          case Op::BitXor:
            r.i = x.i ^ y.i;
            break;
          case Op::ShiftLeft:
            r.i = shift_left(x.i, y.i);
            break;
          case Op::ShiftRight:
            r.i = shift_right(x.i, y.i);
            break;
          default:
            break;
        }
      }
      out.lanes[k] = r;
    }
    return out;
  }

  template <typename T>
  static bool compare(Op op, T x, T y) {
    switch (op) {
      case Op::Less:
        return x < y;
      case Op::Greater:
        return x > y;
      case Op::LessEqual:
        return x <= y;
      default:
        return x >= y;
    }
  }

  Value binary(const Expr* e) {
    const Op op = e->op;
    if (op == Op::LogicalAnd || op == Op::LogicalOr) {
      const bool a = eval(e->operands[0]).lanes[0].i != 0;
      if (op == Op::LogicalAnd ? !a : a) return scalar(e->checked.type, a ? 1 : 0);
      return scalar(e->checked.type, eval(e->operands[1]).lanes[0].i != 0 ? 1 : 0);
    }
    Value a = eval(e->operands[0]);
    Value b = eval(e->operands[1]);
    switch (compiler::op_class(op)) {
      case OpClass::Logical:  // `^^`; `&&` and `||` short-circuit above
        return scalar(e->checked.type, (a.lanes[0].i != 0) != (b.lanes[0].i != 0) ? 1 : 0);
      case OpClass::Equality:
        return scalar(e->checked.type, (op == Op::Equal) == lanes_equal(a, b) ? 1 : 0);
      case OpClass::Relational:
        if (a.type->base() == TypeKind::Float)
          return scalar(e->checked.type, compare(op, a.lanes[0].f, b.lanes[0].f));
        return scalar(e->checked.type, compare(op, a.lanes[0].i, b.lanes[0].i));
      default:
        return arithmetic(op, a, b, e->checked.type);
    }
  }

  Value assign(const Expr* e) {
    const Expr* lhs = e->operands[0];
    Value rhs = eval(e->operands[1]);
    Place p = place(lhs);
    if (e->op == Op::None) {
      write(p, rhs);
      return rhs;
    }
    Value old = read(p, lhs->checked.type);
    Value next = arithmetic(e->op, old, rhs, lhs->checked.type);
    write(p, next);
    return next;
  }

  // ------------------------------------------------------------------ places
  Place place(const Expr* e) {
    switch (e->kind) {
      case ExprKind::Name:
        return Place{&slots[size_t(e->checked.symbol)], -1, {}};
      case ExprKind::Member: {
        Place p = place(e->operands[0]);
        if (e->checked.field >= 0) return Place{&p.value->elements[size_t(e->checked.field)], -1, {}};
        const Type* base = e->operands[0]->checked.type;
        std::array<int8_t, 16> sel{};
        int n = 0;
        if (base->kind == TypeKind::Ray) {
          const int offset = e->text == "dir" ? 3 : 0;
          for (int k = 0; k < 3; ++k) sel[size_t(n++)] = int8_t(offset + k);
        } else {
          for (char c : e->text) sel[size_t(n++)] = int8_t(swizzle_index(c));
        }
        return narrow(p, sel, n);
      }
      case ExprKind::Index: {
        Place p = place(e->operands[0]);
        const Type* base = e->operands[0]->checked.type;
        const int i = index_of(base, eval(e->operands[1]).lanes[0].i);
        if (base->kind == TypeKind::Array) return Place{&p.value->elements[size_t(i)], -1, {}};
        std::array<int8_t, 16> sel{};
        int n = 0;
        if (base->is_matrix()) {
          for (int k = 0; k < base->size; ++k) sel[size_t(n++)] = int8_t(i * base->size + k);
        } else {
          sel[size_t(n++)] = int8_t(i);
        }
        return narrow(p, sel, n);
      }
      default:
        break;
    }
    // Not assignable (the checker prevents this): a scratch place.
    scratch = eval(e);
    return Place{&scratch, -1, {}};
  }

  static Place narrow(const Place& p, const std::array<int8_t, 16>& sel, int n) {
    Place out{p.value, n, {}};
    for (int k = 0; k < n; ++k)
      out.lanes[size_t(k)] = p.count < 0 ? sel[size_t(k)] : p.lanes[size_t(sel[size_t(k)])];
    return out;
  }

  Value read(const Place& p, const Type* t) const {
    if (p.count < 0) return *p.value;
    Value v = make_value(t);
    for (int k = 0; k < p.count; ++k) v.lanes[k] = p.value->lanes[size_t(p.lanes[size_t(k)])];
    return v;
  }

  static void write(const Place& p, const Value& v) {
    if (p.count < 0) {
      *p.value = v;
      return;
    }
    for (int k = 0; k < p.count; ++k) p.value->lanes[size_t(p.lanes[size_t(k)])] = v.lanes[k];
  }

  // ------------------------------------------------------------------ constructors
  Value construct(const Expr* e) {
    const Type* t = e->checked.type;
    Value out = make_value(t);
    if (t->kind == TypeKind::Array) {
      for (size_t i = 0; i < e->operands.size() && i < out.elements.size(); ++i)
        out.elements[i] = convert(eval(e->operands[i]), t->element);
      return out;
    }
    if (t->kind == TypeKind::Struct) {
      for (size_t i = 0; i < e->operands.size() && i < out.elements.size(); ++i)
        out.elements[i] = convert(eval(e->operands[i]), t->fields[i].type);
      return out;
    }
    std::vector<Value> args;
    args.reserve(e->operands.size());
    for (const Expr* a : e->operands) args.push_back(eval(a));
    if (t->kind == TypeKind::Ray) {
      for (int k = 0; k < 3; ++k) {
        out.lanes[k] = args[0].lanes[k];
        out.lanes[3 + k] = args[1].lanes[k];
      }
      return out;
    }
    const TypeKind base = t->base();
    const int n = lane_count(t);
    if (t->is_matrix()) {
      const int size = t->size;
      if (args.size() == 1 && args[0].type->is_scalar()) {
        const float d = convert_lane(args[0].lanes[0], args[0].type->base(), TypeKind::Float).f;
        for (int c = 0; c < size; ++c) out.lanes[c * size + c].f = d;
        return out;
      }
      if (args.size() == 1 && args[0].type->is_matrix()) {
        const int from = args[0].type->size;
        for (int c = 0; c < size; ++c)
          for (int r = 0; r < size; ++r)
            out.lanes[c * size + r].f =
                c < from && r < from ? args[0].lanes[c * from + r].f : (c == r ? 1.0f : 0.0f);
        return out;
      }
    }
    if (args.size() == 1 && args[0].type->is_scalar()) {
      const Lane l = convert_lane(args[0].lanes[0], args[0].type->base(), base);
      for (int k = 0; k < n; ++k) out.lanes[k] = l;
      return out;
    }
    int k = 0;
    for (const Value& a : args) {
      const int m = lane_count(a.type);
      for (int j = 0; j < m && k < n; ++j) out.lanes[k++] = convert_lane(a.lanes[j], a.type->base(), base);
    }
    return out;
  }

  // ------------------------------------------------------------------ calls
  // Counts a call of a user function while it runs (`main` is not counted: it is not called).
  struct ActiveCall {
    explicit ActiveCall(int& n) : count(n) { ++count; }
    ~ActiveCall() { --count; }
    ActiveCall(const ActiveCall&) = delete;
    ActiveCall& operator=(const ActiveCall&) = delete;
    int& count;
  };

  Value call(const Expr* e) {
    if (e->checked.builtin >= 0) {
      const compiler::BuiltinOverload& o = checked.library.overloads[size_t(e->checked.builtin)];
      std::vector<Value> args;
      args.reserve(e->operands.size());
      for (const Expr* a : e->operands) args.push_back(eval(a));
      if (tracer && !tracer->step(o.cost)) throw TraceStopped{};
      Value r = call_library(program.builtin_ops_[size_t(e->checked.builtin)], o, args, library);
      if (trace_entry && o.is_library) {
        tracer->note(*trace_entry, call_label(e), r);
        // A sample also says where its ray met the light field's planes.
        Value uvst = make_value(o.result);
        if (o.holds == compiler::LightFieldUse::Color && o.result->components() == 4) {
          float c[4];
          if (sample_coordinates(args, library, c)) {
            for (int k = 0; k < 4; ++k) uvst.lanes[k].f = c[k];
            tracer->note(*trace_entry, call_label(e) + " at (u,v,s,t)", uvst);
          }
        }
      }
      return r;
    }
    const SymbolInfo& f = checked.symbols[size_t(e->checked.symbol)];
    const FunctionDecl* decl = f.decl;
    // Arguments: in order, `in` ones by value, `out`/`inout` ones by place (copied back at return).
    std::vector<Value> values(e->operands.size());
    std::vector<Place> places(e->operands.size());
    for (size_t i = 0; i < e->operands.size(); ++i) {
      const ParamQualifier q = f.param_qualifiers[i];
      if (q == ParamQualifier::In) {
        values[i] = eval(e->operands[i]);
      } else {
        places[i] = place(e->operands[i]);
        values[i] =
            q == ParamQualifier::InOut ? read(places[i], f.param_types[i]) : make_value(f.param_types[i]);
      }
    }
    if (!decl || !decl->body) return make_value(f.type);
    // Each call recurses on the machine stack here. The front end refuses deeper chains (E0502),
    // so this holds for every checked program; the check keeps a tree that somehow was not from
    // overflowing the stack.
    if (active_calls + 1 >= compiler::kCallDepthLimit)
      throw std::logic_error("the interpreter was given calls nested past the limit of " +
                             std::to_string(compiler::kCallDepthLimit) + " functions (E0502)");
    const ActiveCall active(active_calls);
    for (size_t i = 0; i < decl->params.size() && i < values.size(); ++i)
      if (decl->params[i].symbol >= 0) slots[size_t(decl->params[i].symbol)] = std::move(values[i]);
    TraceEntry* outer = trace_entry;
    Value result = make_value(f.type);
    if (run(decl->body) == Flow::Return) result = std::move(returned);
    trace_entry = outer;
    for (size_t i = 0; i < e->operands.size(); ++i)
      if (f.param_qualifiers[i] != ParamQualifier::In && decl->params[i].symbol >= 0)
        write(places[i], slots[size_t(decl->params[i].symbol)]);
    return result;
  }

  // ------------------------------------------------------------------ statements
  TraceEntry* begin(const Stmt* s, TraceKind kind, Span span) {
    if (!tracer) return nullptr;
    TraceEntry* entry = tracer->entry(s, span, kind);
    if (entry) ++entry->count;
    trace_entry = entry;
    return entry;
  }

  // A loop header's span: from the keyword to the end of the header, not the body.
  static Span header_span(const Stmt* s) {
    Span span = s->span;
    if (s->then_branch && s->kind != StmtKind::DoWhile && s->then_branch->span.begin > span.begin)
      span.end = s->then_branch->span.begin;
    return span;
  }

  bool condition(const Expr* e, TraceEntry* entry) {
    const Value v = eval(e);
    if (entry) tracer->note(*entry, "condition", v);
    return v.lanes[0].i != 0;
  }

  Flow run(const Stmt* s) {
    if (tracer && !tracer->step()) throw TraceStopped{};
    switch (s->kind) {
      case StmtKind::Block:
        for (const Stmt* child : s->body) {
          const Flow f = run(child);
          if (f != Flow::Normal) return f;
        }
        return Flow::Normal;
      case StmtKind::Declaration: {
        TraceEntry* entry = begin(s, TraceKind::Declaration, s->span);
        for (const compiler::Declarator& d : s->declarators) {
          if (d.symbol < 0) continue;
          const SymbolInfo& info = checked.symbols[size_t(d.symbol)];
          Value v = d.init ? convert(eval(d.init), info.type) : make_value(info.type);
          if (entry) {
            trace_entry = entry;
            tracer->note(*entry, info.name, v);
          }
          slots[size_t(d.symbol)] = std::move(v);
        }
        return Flow::Normal;
      }
      case StmtKind::Expression: {
        TraceEntry* entry = begin(s, TraceKind::Expression, s->span);
        if (!s->expr) return Flow::Normal;
        Value v = eval(s->expr);
        if (entry) {
          const Expr* e = s->expr;
          if (e->kind == ExprKind::Assign || e->kind == ExprKind::PreIncrement ||
              e->kind == ExprKind::PostIncrement) {
            const Expr* target = e->operands[0];
            tracer->note(*entry, target_label(program.sources(), target), read_back(target));
          } else if (e->checked.type && e->checked.type->kind != TypeKind::Void) {
            tracer->note(*entry, "value", v);
          }
        }
        return Flow::Normal;
      }
      case StmtKind::If: {
        TraceEntry* entry = begin(s, TraceKind::If, header_span(s));
        const bool c = condition(s->expr, entry);
        if (entry && c) ++entry->taken;
        if (c) return run(s->then_branch);
        if (s->else_branch) return run(s->else_branch);
        return Flow::Normal;
      }
      case StmtKind::For:
      case StmtKind::While:
      case StmtKind::DoWhile:
        return loop(s);
      case StmtKind::Break:
        return Flow::Break;
      case StmtKind::Continue:
        return Flow::Continue;
      case StmtKind::Return: {
        TraceEntry* entry = begin(s, TraceKind::Return, s->span);
        if (s->expr) {
          returned = eval(s->expr);
          if (entry) tracer->note(*entry, "returns", returned);
        }
        return Flow::Return;
      }
      case StmtKind::Empty:
      case StmtKind::Error:
        return Flow::Normal;
    }
    return Flow::Normal;
  }

  // The value a traced assignment left in its target (the whole variable for a swizzle or index),
  // where it is: the trace records what it keeps of it (kTraceValueScalars), never a copy of a
  // whole array per step.
  const Value& read_back(const Expr* target) {
    // A struct's field: the field, where it is (`l.weight = 2` records 2, not all of `l`).
    if (target->kind == ExprKind::Member && target->checked.field >= 0)
      if (const Value* field = reference(target)) return *field;
    while (target->kind == ExprKind::Member || target->kind == ExprKind::Index) {
      if (target->kind == ExprKind::Member && target->operands[0]->checked.type->kind != TypeKind::Ray) break;
      target = target->operands[0];
    }
    if (target->kind == ExprKind::Name) return slots[size_t(target->checked.symbol)];
    scratch = eval(target);
    return scratch;
  }

  Flow loop(const Stmt* s) {
    TraceEntry* entry = begin(s, TraceKind::Loop, header_span(s));
    if (s->kind == StmtKind::For && s->init) {
      if (entry && s->init->kind == StmtKind::Declaration) {
        // The loop variable's first value belongs to the loop's line, not to an entry of its own.
        for (const compiler::Declarator& d : s->init->declarators) {
          if (d.symbol < 0) continue;
          const SymbolInfo& info = checked.symbols[size_t(d.symbol)];
          trace_entry = entry;
          Value v = d.init ? convert(eval(d.init), info.type) : make_value(info.type);
          tracer->note(*entry, info.name, v);
          slots[size_t(d.symbol)] = std::move(v);
        }
      } else {
        run(s->init);
      }
    }
    // The shape GL runs (write/statements.cpp, loop()): every pass first counts against the
    // pixel's pass limit (the pass that finds the condition false too); a light loop makes two
    // iterations per pass (loop_shape.h decides for both); every iteration whose condition held
    // counts against the loop's own limit before its body runs.
    const auto info = program.loops_.find(s);
    const int id = info != program.loops_.end() ? info->second.id : -1;
    const int per_pass = info != program.loops_.end() ? info->second.iterations_per_pass
                                                      : compiler::iterations_per_pass(checked, s);
    while (true) {
      if (++loop_passes > compiler::kLoopPassLimit) stop(s, id, compiler::LoopStop::Passes);
      for (int copy = 0; copy < per_pass; ++copy) {
        if (s->kind != StmtKind::DoWhile && s->expr) {
          trace_entry = entry;
          if (!condition(s->expr, entry)) return Flow::Normal;
        }
        if (id >= 0 && ++loop_iterations[size_t(id)] > compiler::kLoopIterationLimit)
          stop(s, id, compiler::LoopStop::Limit);
        if (entry) ++entry->iterations;
        const Flow f = s->then_branch ? run(s->then_branch) : Flow::Normal;
        if (f == Flow::Break) return Flow::Normal;
        if (f == Flow::Return) return f;
        trace_entry = entry;
        if (s->kind == StmtKind::For && s->step) {
          eval(s->step);
          const Expr* e = s->step;
          if (entry && (e->kind == ExprKind::Assign || e->kind == ExprKind::PreIncrement ||
                        e->kind == ExprKind::PostIncrement))
            tracer->note(*entry, target_label(program.sources(), e->operands[0]), read_back(e->operands[0]));
        }
        if (s->kind == StmtKind::DoWhile && s->expr && !condition(s->expr, entry)) return Flow::Normal;
      }
    }
  }

  // Ends the pixel's program at loop `id` (docs/language.md, "Loops and their limit").
  [[noreturn]] void stop(const Stmt* s, int id, compiler::LoopStop why) {
    status = compiler::loop_status_code(std::max(id, 0), why);
    if (tracer) {
      tracer->loop_status = status;
      tracer->stopped_at = header_span(s);
    }
    throw LoopStopped{};
  }

  Color run_pixel(int x, int y, Tracer* t) {
    tracer = t;
    trace_entry = nullptr;
    status = 0;
    loop_passes = 0;
    std::fill(loop_iterations.begin(), loop_iterations.end(), 0);
    for (const auto& [symbol, init] : globals) {
      const SymbolInfo& info = checked.symbols[size_t(symbol)];
      slots[size_t(symbol)] = init ? convert(eval(init), info.type) : make_value(info.type);
    }
    const FunctionDecl* main = checked.main;
    Color out;
    if (!main || !main->body) return out;
    if (!main->params.empty() && main->params[0].symbol >= 0) {
      Value& p = slots[size_t(main->params[0].symbol)];
      p.lanes[0].f = static_cast<float>(x) + 0.5f;
      p.lanes[1].f = static_cast<float>(y) + 0.5f;
    }
    try {
      if (run(main->body) == Flow::Return)
        out = {returned.lanes[0].f, returned.lanes[1].f, returned.lanes[2].f, returned.lanes[3].f};
    } catch (const LoopStopped&) {
      out = {};
    } catch (const TraceStopped&) {
      // Only a traced run counts steps; its record says where it was stopped.
      out = {};
      if (tracer) tracer->steps_truncated = true;
    }
    if (tracer) {
      tracer->result = out;
      tracer->x = x;
      tracer->y = y;
    }
    tracer = nullptr;
    return out;
  }

  const Program& program;
  const CheckedProgram& checked;
  const Inputs& inputs;
  LibraryContext library;
  std::vector<Value> slots;
  std::vector<std::pair<int, const Expr*>> globals;
  Value returned;
  Value scratch;
  Tracer* tracer = nullptr;
  // This pixel's loop counters (never reset within a pixel, as GL's) and status.
  std::vector<int64_t> loop_iterations = std::vector<int64_t>(program.tree().interface.loops.size(), 0);
  int64_t loop_passes = 0;
  int status = 0;
  TraceEntry* trace_entry = nullptr;
  int active_calls = 0;  // user functions running now, below `main`
};

Machine::Machine(const Program& program, const Inputs& inputs)
    : impl_(std::make_unique<Impl>(program, inputs)) {}
Machine::~Machine() = default;
Color Machine::run_pixel(int x, int y, Tracer* tracer) {
  return impl_->run_pixel(x, y, tracer);
}
int Machine::loop_status() const {
  return impl_->status;
}

}  // namespace lightshop::interp
