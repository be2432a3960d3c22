#include <gtest/gtest.h>

#include "support.h"

namespace lightshop::compiler::testing {
namespace {

// Wraps statements in a main that returns a colour.
std::string in_main(const std::string& body) {
  return "LtColor main(LtVec2 currentPixel) {\n" + body + "\nreturn LtVec4(0);\n}\n";
}

TEST(Checker, AcceptsGlslConversionsAndBroadcasts) {
  CompileOutput out =
      compile_text(in_main("LtFloat f = 1; LtVec3 v = LtVec3(1, 2, 3) * 2; v += 1; LtIVec2 iv = LtIVec2(1);\n"
                           "LtVec2 w = iv; LtBool b = v != 0; LtBool c = v == 1.5; LtMat4 m = LtMat4(1);\n"
                           "LtVec4 p = m * LtVec4(v, 1); LtColor col = p; f = dot(v, v) + length(w);"));
  EXPECT_TRUE(out.result.ok) << out.human;
}

TEST(Checker, ResolvesOverloadsToTheExactMatch) {
  CompileOutput out = compile_text(in_main(
      "LtVec3 a = mix(LtVec3(0), LtVec3(1), 0.5); LtFloat m = max(1, 2.0); LtFloat s = mix(0.0, 1.0, 0.5);"));
  EXPECT_TRUE(out.result.ok) << out.human;
  // mix(genF, genF, LtFloat), its scalar written as a vector of the result's size (library.def
  // `widen`); at size 1 there is nothing to widen.
  EXPECT_NE(out.result.glsl.find("mix(vec3(0), vec3(1), vec3(0.5))"), std::string::npos) << out.result.glsl;
  EXPECT_NE(out.result.glsl.find("mix(0.0, 1.0, 0.5)"), std::string::npos) << out.result.glsl;
  EXPECT_NE(out.result.glsl.find("max(1.0, 2.0)"), std::string::npos) << out.result.glsl;
}

TEST(Checker, ListsCandidatesWhenNoOverloadMatches) {
  CompileOutput out = compile_text(in_main("LtFloat x = dot(LtVec3(1), LtVec2(1));"));
  ASSERT_EQ(codes_of(out), std::vector<std::string>{"E0301"});
  EXPECT_NE(out.human.find("candidate: LtFloat dot(LtVec3 x, LtVec3 y)"), std::string::npos) << out.human;
}

TEST(Checker, SuggestsCloseNames) {
  CompileOutput out = compile_text(in_main("LtFloat radius = 1.0; LtFloat r = raduis;"));
  EXPECT_NE(out.human.find("did you mean `radius`?"), std::string::npos) << out.human;
}

TEST(Checker, FoldsConstantsForArraySizesAndIds) {
  CompileOutput out = compile_text(
      "const LtInt N = 2 * 3;\nLtColor main(LtVec2 p) {\n LtFloat a[N];\n a[5] = 1.0;\n"
      " return LiSampleLF(N - 6, LiGetRay(0, p, LtVec2(0)));\n}\n");
  EXPECT_TRUE(out.result.ok) << out.human;
  EXPECT_NE(out.result.glsl.find("ls_sample_lf_0("), std::string::npos);
}

TEST(Checker, DispatchesRunTimeLightFieldIds) {
  CompileOutput out = compile_text(
      "uniform LtInt which = 1;\nLtColor main(LtVec2 p) {\n"
      " return LiSampleLF(which, LiGetRay(0, p, LtVec2(0)));\n}\n",
      Target::Glsl450, "paper/toy_scene.toml");
  ASSERT_TRUE(out.result.ok) << out.human;
  EXPECT_NE(out.result.glsl.find("ls_sample_lf_dyn(which,"), std::string::npos);
  EXPECT_NE(out.result.glsl.find("if (id == 3) return ls_sample_lf_3(ray);"), std::string::npos);
  EXPECT_EQ(out.result.interface.lightfields_used, (std::vector<int>{0, 1, 2, 3}));
}

TEST(Checker, ReflectsUniformsWithDefaults) {
  CompileOutput out = compile_text(
      "uniform LtFloat a = 0.25;\nuniform LtVec3 tint = LtVec3(1, 0.5, 0.5);\n"
      "uniform LtInt n;\nLtColor main(LtVec2 p) { return LtVec4(tint * a, LtFloat(n)); }\n");
  ASSERT_TRUE(out.result.ok) << out.human;
  const auto& u = out.result.interface.uniforms;
  ASSERT_EQ(u.size(), 3u);
  EXPECT_EQ(u[0].name, "a");
  EXPECT_EQ(u[0].default_value, std::vector<double>{0.25});
  EXPECT_EQ(u[1].default_value, (std::vector<double>{1, 0.5, 0.5}));
  EXPECT_TRUE(u[2].is_integer);
  EXPECT_TRUE(u[2].default_value.empty());
}

TEST(Checker, RenamesUserNamesAwayFromGlsl) {
  CompileOutput out = compile_text(
      "LtFloat texture(LtFloat input) { return input * 2.0; }\n"
      "LtColor main(LtVec2 p) { LtFloat sample = texture(1.0); LtFloat ls_x = sample; "
      "LtFloat a__b = ls_x; return LtVec4(a__b); }\n");
  ASSERT_TRUE(out.result.ok) << out.human;
  EXPECT_NE(out.result.glsl.find("float lsu_texture(float lsu_input)"), std::string::npos) << out.result.glsl;
  EXPECT_NE(out.result.glsl.find("lsu_sample"), std::string::npos);
  EXPECT_NE(out.result.glsl.find("lsu_ls_x"), std::string::npos);
  EXPECT_NE(out.result.glsl.find("lsu_a_x_b"), std::string::npos);
}

TEST(Checker, LineDirectivesPointAtTheSource) {
  CompileOutput out = compile_text("\n\n\nLtColor main(LtVec2 p) {\n  return LtVec4(1);\n}\n");
  ASSERT_TRUE(out.result.ok);
  EXPECT_NE(out.result.glsl.find("#line 4 1\nvec4 ls_main(vec2 p) {\n  return vec4(1);"), std::string::npos)
      << out.result.glsl;
}

TEST(Checker, ScalarSwizzlesWorkOnOldTargets) {
  CompileOutput out =
      compile_text(in_main("LtFloat f = 2.0; LtVec3 v = f.xxx; LtFloat g = f.x;"), Target::Glsl330);
  ASSERT_TRUE(out.result.ok) << out.human;
  EXPECT_NE(out.result.glsl.find("vec3(f)"), std::string::npos);
}

}  // namespace
}  // namespace lightshop::compiler::testing

namespace lightshop::compiler::testing {
namespace {

TEST(Writer, EmitsOnlyTheLibraryFunctionsUsed) {
  CompileOutput out = compile_text("LtColor main(LtVec2 p) { return LiOver(LtVec4(p, 0, 1), LtVec4(0)); }\n");
  ASSERT_TRUE(out.result.ok) << out.human;
  EXPECT_NE(out.result.glsl.find("vec4 ls_over("), std::string::npos);
  EXPECT_EQ(out.result.glsl.find("ls_xor"), std::string::npos);
  EXPECT_EQ(out.result.glsl.find("ls_time"), std::string::npos);
  CompileOutput timed = compile_text("LtColor main(LtVec2 p) { return LtVec4(LiTime()); }\n");
  ASSERT_TRUE(timed.result.ok) << timed.human;
  EXPECT_NE(timed.result.glsl.find("uniform float ls_time;"), std::string::npos);
  EXPECT_EQ(timed.result.glsl.find("ls_mouse"), std::string::npos);
  EXPECT_EQ(timed.result.glsl.find("ls_keys"), std::string::npos);
}

}  // namespace
}  // namespace lightshop::compiler::testing

namespace lightshop::compiler::testing {
namespace {

TEST(DriverLog, MapsDriverMessagesToLightShopLines) {
  SourceManager sources;
  FileId id =
      sources.add("shader.lsl", "LtColor main(LtVec2 p) {\n  LtFloat x = 1.0;\n  return LtVec4(x);\n}\n");
  DiagnosticList d = map_driver_log("0:2(12): error: something the driver dislikes\n", sources, id);
  ASSERT_EQ(d.all().size(), 1u);  // string 0 is generated code: reported without a program line
  d = map_driver_log("1:3(5): error: `x' undeclared\nERROR: 1:2: 'y' : bad\n", sources, id);
  ASSERT_EQ(d.all().size(), 2u);
  std::string text = render_human(d.all(), sources);
  EXPECT_NE(
      text.find("shader.lsl:3:3: error[E9001]: the GL driver rejected this line: error: `x' undeclared"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("shader.lsl:2:3: error[E9001]"), std::string::npos) << text;
}

}  // namespace
}  // namespace lightshop::compiler::testing
