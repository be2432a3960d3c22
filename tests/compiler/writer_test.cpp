// The writer's contract with a runtime: the text is written for the light-field layouts in the
// compile options (and validated so), and the program interface comes from checking alone.
#include <gtest/gtest.h>

#include "support.h"

namespace lightshop::compiler::testing {
namespace {

const char* kTwoLightFields = R"(
uniform LtFloat texture = 0.5;
LtColor main(LtVec2 currentPixel) {
  LtRay ray = LiGetRay(0, currentPixel, LtVec2(0.0));
  LtColor c = LtColor(0.0);
  for (LtInt i = 0; i < 2; i++) c += (LiSampleLF(0, ray) + LiSampleLF(1, ray)) * texture;
  while (c.a > 2.0) c *= 0.5;
  return c * LiTime();
}
)";

CompileOptions with_layouts(std::map<int, LightFieldLayout> layouts, Target target = Target::Glsl450) {
  CompileOptions options;
  options.target = target;
  options.lightfield_layouts = std::move(layouts);
  return options;
}

TEST(Writer, WritesEachLightFieldForItsLayoutAndValidatesThatText) {
  LightFieldLayout volume;
  volume.sampling = lightshop::modes::Sampling::nearest;
  volume.wrap = lightshop::modes::Wrap::repeat;
  volume.identity = false;
  volume.volume = true;
  volume.decode = lightshop::modes::Decode::srgb;
  const std::map<int, LightFieldLayout> layouts = {{0, volume}, {1, LightFieldLayout{}}};
  for (Target target : {Target::Glsl330, Target::Glsl450, Target::GlslEs300, Target::SpirV}) {
    SCOPED_TRACE(std::string(target_name(target)));
    CompileOutput out = compile_text_with(kTwoLightFields, with_layouts(layouts, target), {}, "two.lsl");
    ASSERT_TRUE(out.result.ok) << out.human;
    const std::string& glsl = out.result.glsl;
    // The defines stand at the head of the light field's own code, before anything reads them.
    const size_t lf0 = glsl.find("// library: sample_lf for light field 0\n");
    ASSERT_NE(lf0, std::string::npos) << glsl;
    const std::string head =
        "// library: sample_lf for light field 0\n#define LS_LF_0_SAMPLING 0\n#define LS_LF_0_WRAP 2\n"
        "#define LS_LF_0_IDENTITY false\n#define LS_LF_0_VOLUME\n#define LS_LF_0_DECODE 1\n";
    EXPECT_EQ(glsl.substr(lf0, head.size()), head);
    EXPECT_NE(
        glsl.find(
            "// library: sample_lf for light field 1\n#define LS_LF_1_SAMPLING 1\n#define LS_LF_1_WRAP 0\n"
            "#define LS_LF_1_IDENTITY true\n"),
        std::string::npos)
        << glsl;
    EXPECT_EQ(glsl.find("#define LS_LF_1_VOLUME"), std::string::npos);
    EXPECT_EQ(glsl.find("#define LS_LF_1_DECODE"), std::string::npos);
    // glslang accepted the text with the defines: the text a driver gets is the text checked.
    EXPECT_TRUE(glslang_accepts(glsl, target));
    EXPECT_EQ(out.result.interface.lightfield_layouts, layouts);
  }
}

// A ray table's lookup is specialised as a sample is (docs/glsl-interface.md, "Specialisation"),
// under LS_RT_ names: one id both looked up and sampled gets both blocks, and glslang takes them.
TEST(Writer, WritesARayTableLookupForItsLayout) {
  const char* program = R"(LtColor main(LtVec2 currentPixel) {
  LtRay r = LiWarpRayLookup(0, LiGetRay(0, currentPixel, LtVec2(0.0)));
  return LiSampleLF(0, r);
})";
  LightFieldLayout moved;
  moved.sampling = lightshop::modes::Sampling::nearest;
  moved.wrap = lightshop::modes::Wrap::clamp;
  moved.identity = false;
  for (Target target : {Target::Glsl330, Target::Glsl450, Target::GlslEs300, Target::SpirV}) {
    SCOPED_TRACE(std::string(target_name(target)));
    CompileOutput out = compile_text_with(program, with_layouts({{0, moved}}, target), {}, "table.lsl");
    ASSERT_TRUE(out.result.ok) << out.human;
    const std::string& glsl = out.result.glsl;
    const size_t lookup = glsl.find("// library: warp_lookup for light field 0\n");
    ASSERT_NE(lookup, std::string::npos) << glsl;
    const size_t defines = glsl.find(
        "#define LS_RT_0_SAMPLING 0\n#define LS_RT_0_WRAP 1\n#define LS_RT_0_IDENTITY false\n", lookup);
    ASSERT_NE(defines, std::string::npos) << glsl;
    EXPECT_LT(defines, glsl.find("LtRay ls_warp_lookup_0(", lookup));
    EXPECT_NE(glsl.find("#define LS_LF_0_SAMPLING 0\n#define LS_LF_0_WRAP 1\n"), std::string::npos);
    EXPECT_TRUE(glslang_accepts(glsl, target));
    // Without layouts (lsc's output) the uniforms decide.
    CompileOutput plain = compile_text_with(program, with_layouts({}, target), {}, "table.lsl");
    ASSERT_TRUE(plain.result.ok) << plain.human;
    EXPECT_EQ(plain.result.glsl.find("#define LS_RT_"), std::string::npos);
  }
}

// Structs (docs/language.md, "Structs"): declared where the program declares them, under `lss_`
// names that nothing else in GLSL has, fields that are GLSL words renamed, arrays of structs and
// structs of arrays, equality; glslang takes the text on every target.
TEST(Writer, StructsAreWrittenForEveryTarget) {
  const std::string program = R"(struct Layer { LtColor color; LtFloat weight; LtVec3 texture; };
struct Stack { Layer layers[2]; LtFloat w[2]; };
const Layer kClear = Layer(LtVec4(0.0), 0.0, LtVec3(1.0));
Stack stacked(Layer a) { return Stack(Layer[2](a, kClear), LtFloat[2](1.0, 2.0)); }
LtColor main(LtVec2 currentPixel) {
  Stack s = stacked(Layer(LtVec4(currentPixel, 0.0, 1.0), 1, LtVec3(0.0)));
  s.layers[1].texture.y = s.w[1];
  Stack t = s;
  return s == t && s.layers[0] != kClear ? s.layers[0].color * s.layers[1].texture.y : LtVec4(0.0);
})";
  for (Target target : {Target::Glsl330, Target::Glsl450, Target::GlslEs300, Target::SpirV}) {
    SCOPED_TRACE(std::string(target_name(target)));
    CompileOptions options;
    options.target = target;
    CompileOutput out = compile_text_with(program, options, {}, "structs.lsl");
    ASSERT_TRUE(out.result.ok) << out.human;
    const std::string& glsl = out.result.glsl;
    EXPECT_NE(glsl.find("struct lss_Layer {\n  vec4 color;\n  float weight;\n  vec3 lsu_texture;\n};\n"),
              std::string::npos)
        << glsl;
    EXPECT_NE(glsl.find("struct lss_Stack {\n  lss_Layer layers[2];\n  float w[2];\n};\n"),
              std::string::npos);
    EXPECT_LT(glsl.find("struct lss_Stack"), glsl.find("const lss_Layer kClear = lss_Layer("));
    EXPECT_NE(glsl.find("s.layers[1].lsu_texture.y = s.w[1];"), std::string::npos);
    EXPECT_NE(glsl.find("lss_Layer(vec4(currentPixel, 0.0, 1.0), 1.0, vec3(0.0))"), std::string::npos);
    EXPECT_TRUE(glslang_accepts(glsl, target));
  }
}

// Display rays (docs/glsl-interface.md, "Display rays"): with the option, the camera's lens moves
// by ls_display_shift in both halves of the ray and main sets the pixel's view up first, on every
// target; without it, nothing of it is written (the golden files hold the text without it).
TEST(Writer, DisplayRaysMoveTheCameraInBothHalvesOfTheRayOnEveryTarget) {
  for (Target target : {Target::Glsl330, Target::Glsl450, Target::GlslEs300, Target::SpirV}) {
    SCOPED_TRACE(std::string(target_name(target)));
    CompileOptions options;
    options.target = target;
    options.display_rays = true;
    CompileOutput out = compile_text_with(kTwoLightFields, options, {}, "two.lsl");
    ASSERT_TRUE(out.result.ok) << out.human;
    const std::string& glsl = out.result.glsl;
    EXPECT_NE(glsl.find("return toImage * ls_cameras[camera].focalScale - ls_display_shift(camera);"),
              std::string::npos)
        << glsl;
    EXPECT_NE(glsl.find("ls_cameras[camera].position + lensOffset + ls_display_shift(camera)"),
              std::string::npos);
    const size_t setup = glsl.find("  ls_display_setup(gl_FragCoord.xy - ls_viewport_origin);\n");
    ASSERT_NE(setup, std::string::npos) << glsl;
    EXPECT_LT(setup, glsl.find("  ls_fragColor = ls_main("));
    EXPECT_TRUE(glslang_accepts(glsl, target));
    CompileOptions plain;
    plain.target = target;
    CompileOutput without = compile_text_with(kTwoLightFields, plain, {}, "two.lsl");
    ASSERT_TRUE(without.result.ok) << without.human;
    EXPECT_EQ(without.result.glsl.find("ls_display"), std::string::npos);
  }
  // A program that makes no camera ray has nothing to move, and main sets nothing up.
  CompileOptions options;
  options.display_rays = true;
  CompileOutput flat =
      compile_text_with("LtColor main(LtVec2 p) { return LtColor(1.0); }\n", options, {}, "flat.lsl");
  ASSERT_TRUE(flat.result.ok) << flat.human;
  EXPECT_EQ(flat.result.glsl.find("ls_display"), std::string::npos) << flat.result.glsl;
}

// Depth out (docs/glsl-interface.md): main() writes gl_FragDepth from the named light fields'
// depth along the named camera's centre ray, which are then read as LiSampleDepth reads them —
// also in a program that calls neither LiGetRay nor LiSampleDepth itself.
TEST(Writer, DepthOutputWritesFragDepthFromTheNamedLightFields) {
  for (Target target : {Target::Glsl450, Target::GlslEs300}) {
    SCOPED_TRACE(std::string(target_name(target)));
    CompileOptions options;
    options.target = target;
    options.depth_output = CompileOptions::DepthOutput{0, {1}};
    CompileOutput out = compile_text_with(kTwoLightFields, options, {}, "two.lsl");
    ASSERT_TRUE(out.result.ok) << out.human;
    const std::string& glsl = out.result.glsl;
    EXPECT_NE(glsl.find("uniform mat4 ls_depth_view_projection;"), std::string::npos) << glsl;
    EXPECT_NE(
        glsl.find("LtRay ls_depth_ray = ls_get_ray(0, gl_FragCoord.xy - ls_viewport_origin, vec2(0.0));"),
        std::string::npos)
        << glsl;
    EXPECT_NE(glsl.find("ls_sample_depth_1(ls_depth_ray)"), std::string::npos) << glsl;
    EXPECT_EQ(glsl.find("ls_sample_depth_0"), std::string::npos) << glsl;
    EXPECT_NE(glsl.find("gl_FragDepth = clamp("), std::string::npos) << glsl;
    EXPECT_TRUE(glslang_accepts(glsl, target));
    EXPECT_EQ(out.result.interface.lightfields_depth, std::vector<int>{1});

    const char* plain = "LtColor main(LtVec2 p) { return LtVec4(p.x, 0.0, 0.0, 1.0); }\n";
    options.depth_output = CompileOptions::DepthOutput{0, {0}};
    CompileOutput bare = compile_text_with(plain, options, {}, "plain.lsl");
    ASSERT_TRUE(bare.result.ok) << bare.human;
    EXPECT_NE(bare.result.glsl.find("ls_sample_depth_0(ls_depth_ray)"), std::string::npos)
        << bare.result.glsl;
    EXPECT_TRUE(glslang_accepts(bare.result.glsl, target));
  }
  CompileOutput off = compile_text(kTwoLightFields);
  ASSERT_TRUE(off.result.ok) << off.human;
  EXPECT_EQ(off.result.glsl.find("gl_FragDepth"), std::string::npos);
  EXPECT_TRUE(off.result.interface.lightfields_depth.empty());
}

TEST(Writer, WithoutLayoutsTheUniformsDecideAndNothingIsDefined) {
  CompileOutput out = compile_text(kTwoLightFields);
  ASSERT_TRUE(out.result.ok) << out.human;
  // The only defines are the library's own mode declarations, which read the uniforms when no
  // layout is given; no layout of any light field is defined.
  for (const char* layout_define : {"_SAMPLING ", "_WRAP ", "_IDENTITY ", "_VOLUME", "_SPHERE", "_DECODE "})
    for (const char* id : {"0", "1"})
      EXPECT_EQ(out.result.glsl.find(std::string("#define LS_LF_") + id + layout_define), std::string::npos)
          << layout_define << "\n"
          << out.result.glsl;
  EXPECT_NE(out.result.glsl.find("int sampling = ls_lightfield_0.sampling;"), std::string::npos)
      << out.result.glsl;
  EXPECT_TRUE(out.result.interface.lightfield_layouts.empty());
}

TEST(Writer, ALayoutForALightFieldTheProgramDoesNotReadIsNotWritten) {
  CompileOutput out =
      compile_text_with("LtColor main(LtVec2 p) { return LiSampleLF(1, LiGetRay(0, p, LtVec2(0.0))); }\n",
                        with_layouts({{0, LightFieldLayout{}}, {1, LightFieldLayout{}}}), {}, "one.lsl");
  ASSERT_TRUE(out.result.ok) << out.human;
  EXPECT_EQ(out.result.glsl.find("LS_LF_0_"), std::string::npos);
  EXPECT_NE(out.result.glsl.find("#define LS_LF_1_SAMPLING 1\n"), std::string::npos);
  EXPECT_EQ(out.result.interface.lightfield_layouts.size(), 1u);
  EXPECT_EQ(out.result.interface.lightfield_layouts.count(1), 1u);
}

TEST(Writer, TheInterfaceComesFromCheckingAlone) {
  CompileOptions check = with_layouts({{0, LightFieldLayout{}}});
  check.check_only = true;
  check.validate = false;
  CompileOutput checked = compile_text_with(kTwoLightFields, check, {}, "two.lsl");
  CompileOutput written =
      compile_text_with(kTwoLightFields, with_layouts({{0, LightFieldLayout{}}}), {}, "two.lsl");
  ASSERT_TRUE(checked.result.ok && written.result.ok) << checked.human << written.human;
  EXPECT_TRUE(checked.result.glsl.empty());
  const ProgramInterface &a = checked.result.interface, &b = written.result.interface;
  ASSERT_EQ(a.uniforms.size(), 1u);
  // `texture` is a GLSL built-in: the namer's side map renames it, and the interface says so.
  EXPECT_EQ(a.uniforms[0].glsl_name, "lsu_texture");
  EXPECT_NE(written.result.glsl.find("uniform float lsu_texture;"), std::string::npos);
  EXPECT_EQ(b.uniforms[0].glsl_name, "lsu_texture");
  EXPECT_EQ(a.lightfields_used, (std::vector<int>{0, 1}));
  EXPECT_EQ(b.lightfields_used, a.lightfields_used);
  EXPECT_EQ(a.lightfield_layouts, b.lightfield_layouts);
  // Two loops, in the order their statuses number them.
  ASSERT_EQ(a.loops.size(), 2u);
  ASSERT_EQ(b.loops.size(), 2u);
  EXPECT_LT(a.loops[0].begin, a.loops[1].begin);
  for (size_t i = 0; i < 2; ++i) EXPECT_EQ(a.loops[i].begin, b.loops[i].begin);
  EXPECT_TRUE(a.uses_time && b.uses_time);
  EXPECT_TRUE(a.uses_resolution && b.uses_resolution);  // LiGetRay reads the resolution
  EXPECT_FALSE(a.uses_mouse || a.uses_keys);
}

// A function of `lines` statements of arithmetic, about 12 units of the complexity estimate each.
std::string arithmetic_function(int lines) {
  std::string f = "LtFloat work(LtFloat x) {\n";
  for (int i = 0; i < lines; ++i) f += "  x = x * 0.5 + x * 0.25 + 0.125;\n";
  return f + "  return x;\n}\n";
}

size_t occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A loop with no loop inside makes two iterations a pass (its body written twice, with an
// iteration counter) while its body is light; from kHeavyLoopBody units on, one iteration a
// pass and no counter, and the complexity estimate counts the body once (docs/language.md,
// "Loops and their limit").
TEST(Writer, AHeavyLoopMakesOneIterationAPass) {
  auto program = [](int lines, bool loop) {
    return arithmetic_function(lines) + "LtColor main(LtVec2 p) {\n  LtFloat x = p.x;\n" +
           (loop ? "  for (LtInt i = 0; i < 3; ++i) { x = work(x); }\n" : "  x = work(x);\n") +
           "  return LtVec4(x);\n}\n";
  };
  CompileOutput light = compile_text(program(10, true)), heavy = compile_text(program(100, true));
  CompileOutput light_once = compile_text(program(10, false)), heavy_once = compile_text(program(100, false));
  ASSERT_TRUE(light.result.ok && heavy.result.ok && light_once.result.ok && heavy_once.result.ok)
      << light.human << heavy.human;
  EXPECT_EQ(occurrences(light.result.glsl, "x = work(x);"), 2u);
  EXPECT_EQ(occurrences(light.result.glsl, "if (++ls_n0 > 100000)"), 2u);
  EXPECT_EQ(occurrences(heavy.result.glsl, "x = work(x);"), 1u);
  EXPECT_EQ(occurrences(heavy.result.glsl, "++ls_n0"), 0u);
  // The loop's own statements are a few units: the body counts twice in the light loop, once
  // in the heavy one.
  const int64_t light_body = light_once.result.interface.complexity;
  const int64_t heavy_body = heavy_once.result.interface.complexity;
  ASSERT_LT(light_body, kHeavyLoopBody);
  ASSERT_GE(heavy_body, kHeavyLoopBody);
  EXPECT_GT(light.result.interface.complexity, 2 * light_body - 20);
  EXPECT_LT(heavy.result.interface.complexity, heavy_body + 20);
  // A light-field sample is heavy by itself.
  CompileOutput sampled = compile_text_with(
      "LtColor main(LtVec2 p) {\n  LtColor c = LtVec4(0);\n"
      "  for (LtInt i = 0; i < 4; ++i) { c += LiSampleLF(0, LiGetRay(0, p, LtVec2(0))); }\n  return c;\n}\n",
      with_layouts({{0, LightFieldLayout{}}}), {}, "sampled.lsl");
  ASSERT_TRUE(sampled.result.ok) << sampled.human;
  EXPECT_EQ(occurrences(sampled.result.glsl, "++ls_n0"), 0u);
}

}  // namespace
}  // namespace lightshop::compiler::testing
