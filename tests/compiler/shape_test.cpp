// The program interface's JSON shape (compiler/include/lightshop/compiler/shape/interface.def) is
// declared once: `lsc --interface` writes it and the page's TypeScript is generated from it. The
// JSON of a real program is checked against the TypeScript declarations the same .def prints:
// every key written is declared there, with a value of the declared kind, and every key the
// TypeScript requires is written.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "lightshop/compiler/compiler.h"
#include "lightshop/compiler/shape/interface_write.h"
#include "support.h"

namespace lightshop::shape {
namespace {

std::string interface_typescript() {
  std::ostringstream out;
#define LIGHTSHOP_JSON_DEF "lightshop/compiler/shape/interface.def"
#include "lightshop/compiler/shape/typescript.inc"
#undef LIGHTSHOP_JSON_DEF
  return out.str();
}

struct Member {
  std::string type;
  bool optional = false;
};

// interface NAME { key: type; ... } of the generated TypeScript, by name.
std::map<std::string, std::map<std::string, Member>> interfaces(const std::string& ts) {
  std::map<std::string, std::map<std::string, Member>> out;
  std::regex block(R"(export interface (\w+) \{\n([^}]*)\})");
  std::regex member(R"(  (\w+)(\??): ([^;]+);)");
  for (std::sregex_iterator b(ts.begin(), ts.end(), block), end; b != end; ++b) {
    std::string body = (*b)[2];
    for (std::sregex_iterator m(body.begin(), body.end(), member); m != end; ++m)
      out[(*b)[1]][(*m)[1]] = Member{(*m)[3], (*m)[2] == "?"};
  }
  return out;
}

// Whether `value` is of the TypeScript type `type` (the declared interfaces looked up by name).
bool conforms(const nlohmann::json& value, const std::string& type,
              const std::map<std::string, std::map<std::string, Member>>& declared, std::string& why);

bool conforms_object(const nlohmann::json& value, const std::map<std::string, Member>& members,
                     const std::map<std::string, std::map<std::string, Member>>& declared, std::string& why) {
  if (!value.is_object()) return why = "not an object: " + value.dump(), false;
  for (const auto& [key, member] : members)
    if (!member.optional && !value.contains(key)) return why = "required key `" + key + "` missing", false;
  for (auto it = value.begin(); it != value.end(); ++it) {
    auto m = members.find(it.key());
    if (m == members.end()) return why = "key `" + it.key() + "` is not declared", false;
    if (!conforms(it.value(), m->second.type, declared, why)) return why = it.key() + ": " + why, false;
  }
  return true;
}

bool conforms(const nlohmann::json& value, const std::string& type,
              const std::map<std::string, std::map<std::string, Member>>& declared, std::string& why) {
  if (type.size() > 7 && type.substr(type.size() - 7) == " | null")
    return value.is_null() || conforms(value, type.substr(0, type.size() - 7), declared, why);
  if (type == "number") return value.is_number() || (why = "not a number", false);
  if (type == "boolean") return value.is_boolean() || (why = "not a boolean", false);
  if (type == "string") return value.is_string() || (why = "not a string", false);
  if (type.size() > 2 && type.substr(type.size() - 2) == "[]") {
    if (!value.is_array()) return why = "not an array", false;
    std::string element = type.substr(0, type.size() - 2);
    if (element.front() == '(') element = element.substr(1, element.size() - 2);
    for (const nlohmann::json& e : value)
      if (!conforms(e, element, declared, why)) return false;
    return true;
  }
  if (type.rfind("Record<string, ", 0) == 0) {
    if (!value.is_object()) return why = "not an object", false;
    std::string element = type.substr(15, type.size() - 16);
    for (const nlohmann::json& e : value)
      if (!conforms(e, element, declared, why)) return false;
    return true;
  }
  auto it = declared.find(type);
  if (it == declared.end()) return why = "type `" + type + "` is not declared", false;
  return conforms_object(value, it->second, declared, why);
}

TEST(InterfaceShape, TypeScriptDeclaresWhatTheWriterWrites) {
  const std::string ts = interface_typescript();
  const auto declared = interfaces(ts);
  ASSERT_TRUE(declared.count("ProgramInterface")) << ts;
  EXPECT_NE(ts.find("  default: number[] | null;\n"), std::string::npos) << ts;
  EXPECT_NE(ts.find("  lightfield_layouts?: Record<string, LightFieldLayout>;\n"), std::string::npos) << ts;

  const char* program = R"(
uniform LtFloat focus = 1.0 [[ float min = 0, float max = 4, float step = 0.5, string label = "Focus", string help = "h" ]];
uniform LtColor tint = LtVec4(1, 0.5, 0.5, 1) [[ string widget = "color" ]];
uniform LtVec3 offset;
LtColor main(LtVec2 currentPixel)
{
  LtColor c = LtVec4(0, 0, 0, 0);
  for (LtInt i = 0; i < 2; ++i) c = c + tint * focus * LiTime();
  return c + LtVec4(offset, 1);
}
)";
  for (compiler::Target target : {compiler::Target::Glsl450, compiler::Target::SpirV}) {
    auto out = compiler::testing::compile_text(program, target);
    ASSERT_TRUE(out.result.ok) << out.human;
    nlohmann::json written = nlohmann::json::parse(compiler::interface_json(out.result.interface));
    std::string why;
    EXPECT_TRUE(conforms_object(written, declared.at("ProgramInterface"), declared, why)) << why << "\n"
                                                                                          << written.dump(2);
    // The program declares metadata, a default and a loop: the optional keys are exercised too.
    EXPECT_EQ(written["uniforms"][0]["metadata"].size(), 5u) << written.dump(2);
    EXPECT_EQ(written["loops"].size(), 1u);
    EXPECT_EQ(written.contains("spirv"), target == compiler::Target::SpirV);
  }
}

// A shape is the struct the writer fills: a value round-trips through its own JSON keys.
TEST(InterfaceShape, WritesEachMemberUnderItsKey) {
  UniformInfo u;
  u.name = "focus";
  u.default_value = std::vector<double>{1.5};
  u.metadata.label = "Focus";
  nlohmann::json j;
  to_json(j, u);
  EXPECT_EQ(j["default"], nlohmann::json::array({1.5}));
  EXPECT_EQ(j["metadata"], nlohmann::json({{"label", "Focus"}}));
  u.default_value = std::nullopt;
  to_json(j, u);
  EXPECT_TRUE(j["default"].is_null());
}

}  // namespace
}  // namespace lightshop::shape
