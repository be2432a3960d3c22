// SPIR-V from `lsc --target spirv` loaded as a host would load it on OpenGL 4.5 with
// ARB_gl_spirv (docs/glsl-interface.md, "SPIR-V"): glShaderBinary and glSpecializeShader, uniforms
// set through the locations the program interface reports (a SPIR-V module has no names to look
// up), and the drawn pixel compared with the value the program computes by hand.
#include <EGL/egl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "harness.h"
#include "lightshop/compiler/compiler.h"

namespace lightshop::test {
namespace {

constexpr GLenum kShaderBinaryFormatSpirV = 0x9551;  // GL_SHADER_BINARY_FORMAT_SPIR_V
constexpr GLenum kNumExtensions = 0x821D;            // GL_NUM_EXTENSIONS
using ShaderBinaryFn = void (*)(GLsizei, const GLuint*, GLenum, const void*, GLsizei);
using SpecializeShaderFn = void (*)(GLuint, const GLchar*, GLuint, const GLuint*, const GLuint*);
using GetStringiFn = const GLubyte* (*)(GLenum, GLuint);

bool has_extension(const std::string& name) {
  auto get = reinterpret_cast<GetStringiFn>(eglGetProcAddress("glGetStringi"));
  GLint n = 0;
  context().gl().GetIntegerv(kNumExtensions, &n);
  for (GLint i = 0; i < n; ++i)
    if (get && name == reinterpret_cast<const char*>(get(GL_EXTENSIONS, GLuint(i)))) return true;
  return false;
}

// A full-screen triangle; SPIR-V programs cannot mix in GLSL stages, so it is SPIR-V too, made by
// glslangValidator (OpenGL rules) — independent of LightShop's compiler.
std::vector<char> vertex_spirv(std::string& log) {
  auto dir = std::filesystem::temp_directory_path() / ("spirv_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "v.vert")
      << "#version 450\nvoid main() {\n"
         "  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);\n"
         "  gl_Position = vec4(p, 0.0, 1.0);\n}\n";
  std::string cmd =
      "glslangValidator -G -o " + (dir / "v.spv").string() + " " + (dir / "v.vert").string() + " 2>&1";
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[512];
    std::string output;
    while (fgets(buf, sizeof buf, p)) output += buf;
    if (pclose(p) != 0) log += output;  // it names the file it read even when all is well
  }
  std::ifstream in(dir / "v.spv", std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  std::filesystem::remove_all(dir);
  return bytes;
}

GLuint spirv_shader(const rt::Gl& gl, GLenum stage, const void* data, size_t bytes, std::string& log) {
  auto binary = reinterpret_cast<ShaderBinaryFn>(eglGetProcAddress("glShaderBinary"));
  auto specialize = reinterpret_cast<SpecializeShaderFn>(eglGetProcAddress("glSpecializeShaderARB"));
  GLuint s = gl.CreateShader(stage);
  binary(1, &s, kShaderBinaryFormatSpirV, data, GLsizei(bytes));
  specialize(s, "main", 0, nullptr, nullptr);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char buf[2048] = {};
    gl.GetShaderInfoLog(s, sizeof buf, nullptr, buf);
    log += buf;
  }
  return s;
}

TEST(Spirv, LoadsThroughArbGlSpirvWithExplicitLocations) {
  if (!has_extension("GL_ARB_gl_spirv"))
    GTEST_SKIP() << "this GL (" << context().description() << ") does not offer GL_ARB_gl_spirv";
  const rt::Gl& gl = context().gl();
  compiler::SourceManager sources;
  compiler::FileId id =
      sources.add("s.lsl",
                  "uniform LtFloat level = 0.25;\nuniform LtBool bright;\n"
                  "LtColor main(LtVec2 p) {\n  if (bright) return LtVec4(level, 0.5, p.x / 8.0, 1.0);\n"
                  "  return LtVec4(0.0, 0.0, 0.0, 1.0);\n}\n");
  compiler::CompileOptions options;
  options.target = compiler::Target::SpirV;
  compiler::CompileResult r = compiler::compile(sources, id, options);
  ASSERT_TRUE(r.ok) << compiler::render_human(r.diagnostics.all(), sources, 10);
  std::string log;
  std::vector<char> vert = vertex_spirv(log);
  ASSERT_FALSE(vert.empty()) << log;
  GLuint vs = spirv_shader(gl, GL_VERTEX_SHADER, vert.data(), vert.size(), log);
  GLuint fs = spirv_shader(gl, GL_FRAGMENT_SHADER, r.spirv.data(), r.spirv.size() * 4, log);
  ASSERT_EQ(log, "");
  GLuint program = gl.CreateProgram();
  gl.AttachShader(program, vs);
  gl.AttachShader(program, fs);
  gl.LinkProgram(program);
  GLint linked = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
  ASSERT_TRUE(linked);
  const auto& locations = r.interface.spirv_locations;
  ASSERT_TRUE(locations.count("level") && locations.count("ls_bool_bright") &&
              locations.count("ls_viewport_origin"));

  GLuint texture = 0, framebuffer = 0, vao = 0;
  gl.GenTextures(1, &texture);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.TexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, 2);
  gl.GenFramebuffers(1, &framebuffer);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  ASSERT_EQ(gl.CheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  gl.GenVertexArrays(1, &vao);
  gl.BindVertexArray(vao);
  gl.Viewport(0, 0, 8, 2);
  gl.UseProgram(program);
  const float level = 0.75f, origin[2] = {0.0f, 0.0f};
  gl.Uniform1fv(locations.at("level"), 1, &level);
  gl.Uniform1i(locations.at("ls_bool_bright"), 1);
  gl.Uniform2fv(locations.at("ls_viewport_origin"), 1, origin);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  unsigned char pixels[8 * 2 * 4] = {};
  gl.ReadPixels(0, 0, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
  for (int x = 0; x < 8; ++x) {
    const unsigned char* px = pixels + 4 * x;
    EXPECT_NEAR(px[0], 0.75 * 255, 1.0) << x;
    EXPECT_NEAR(px[1], 0.5 * 255, 1.0) << x;
    EXPECT_NEAR(px[2], (x + 0.5) / 8.0 * 255, 1.0) << x;  // the pixel centre, as GLSL's gl_FragCoord
    EXPECT_EQ(px[3], 255) << x;
  }
  gl.Uniform1i(locations.at("ls_bool_bright"), 0);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.ReadPixels(0, 0, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  EXPECT_EQ(pixels[0], 0);
  EXPECT_EQ(pixels[3], 255);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.DeleteVertexArrays(1, &vao);
  gl.DeleteFramebuffers(1, &framebuffer);
  gl.DeleteTextures(1, &texture);
  gl.DeleteProgram(program);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
}

}  // namespace
}  // namespace lightshop::test
