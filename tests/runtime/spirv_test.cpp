// SPIR-V from `lsc --target spirv` loaded as a host would load it on OpenGL 4.5 with
// ARB_gl_spirv (docs/glsl-interface.md, "SPIR-V"): glShaderBinary and glSpecializeShader, uniforms
// set through the locations the program interface reports (a SPIR-V module has no names to look
// up), and the drawn pixels (and the loop status at output location 1) compared with the values
// the program computes by hand.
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
#include "run_command.h"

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
  std::string output;
  // It names the file it read even when all is well: its output matters only on failure.
  if (lightshop::test_support::run_command(
          "glslangValidator -G -o " + (dir / "v.spv").string() + " " + (dir / "v.vert").string(), &output) !=
      0)
    log += output;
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

// A SPIR-V program of the full-screen vertex stage and `fragment`, drawn into an 8×2 RGBA8
// target (and an R32I one at location 1 for the loop status, as the runtime reads it).
class SpirvProgram {
 public:
  explicit SpirvProgram(const std::vector<uint32_t>& fragment) : gl_(context().gl()) {
    std::vector<char> vert = vertex_spirv(log_);
    if (vert.empty()) return;
    GLuint vs = spirv_shader(gl_, GL_VERTEX_SHADER, vert.data(), vert.size(), log_);
    GLuint fs = spirv_shader(gl_, GL_FRAGMENT_SHADER, fragment.data(), fragment.size() * 4, log_);
    program_ = gl_.CreateProgram();
    gl_.AttachShader(program_, vs);
    gl_.AttachShader(program_, fs);
    gl_.LinkProgram(program_);
    GLint linked = 0;
    gl_.GetProgramiv(program_, GL_LINK_STATUS, &linked);
    if (!linked) log_ += "the program does not link";
    gl_.DeleteShader(vs);
    gl_.DeleteShader(fs);
    gl_.GenTextures(2, textures_);
    gl_.BindTexture(GL_TEXTURE_2D, textures_[0]);
    gl_.TexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, 2);
    gl_.BindTexture(GL_TEXTURE_2D, textures_[1]);
    gl_.TexStorage2D(GL_TEXTURE_2D, 1, GL_R32I, 8, 2);
    gl_.GenFramebuffers(1, &framebuffer_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, textures_[0], 0);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, textures_[1], 0);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    gl_.DrawBuffers(2, buffers);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      log_ += "incomplete framebuffer";
    gl_.GenVertexArrays(1, &vao_);
    gl_.BindVertexArray(vao_);
    gl_.Viewport(0, 0, 8, 2);
    gl_.UseProgram(program_);
  }
  ~SpirvProgram() {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.DeleteVertexArrays(1, &vao_);
    gl_.DeleteFramebuffers(1, &framebuffer_);
    gl_.DeleteTextures(2, textures_);
    gl_.DeleteProgram(program_);
  }
  const std::string& log() const { return log_; }

  // Draws; the colour target's pixels (RGBA8) and the status target's.
  void draw(unsigned char (&pixels)[8 * 2 * 4], GLint (&status)[8 * 2]) {
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl_.ReadPixels(0, 0, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT1);
    gl_.ReadPixels(0, 0, 8, 2, GL_RED_INTEGER, GL_INT, status);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  }

 private:
  const rt::Gl& gl_;
  std::string log_;
  GLuint program_ = 0, framebuffer_ = 0, vao_ = 0, textures_[2] = {};
};

compiler::CompileResult compile_spirv(const std::string& program, std::string& human) {
  SourceManager sources;
  FileId id = sources.add("s.lsl", program);
  compiler::CompileOptions options;
  options.target = compiler::Target::SpirV;
  compiler::CompileResult r = compiler::compile(sources, id, options);
  human = render_human(r.diagnostics.all(), sources, 10);
  return r;
}

TEST(Spirv, LoadsThroughArbGlSpirvWithExplicitLocations) {
  if (!has_extension("GL_ARB_gl_spirv"))
    GTEST_SKIP() << "this GL (" << context().description() << ") does not offer GL_ARB_gl_spirv";
  const rt::Gl& gl = context().gl();
  std::string human;
  compiler::CompileResult r = compile_spirv(
      "uniform LtFloat level = 0.25;\nuniform LtBool bright;\n"
      "LtColor main(LtVec2 p) {\n  if (bright) return LtVec4(level, 0.5, p.x / 8.0, 1.0);\n"
      "  return LtVec4(0.0, 0.0, 0.0, 1.0);\n}\n",
      human);
  ASSERT_TRUE(r.ok) << human;
  SpirvProgram program(r.spirv);
  ASSERT_EQ(program.log(), "");
  const auto& locations = r.interface.spirv_locations;
  ASSERT_TRUE(locations.count("level") && locations.count("ls_bool_bright") &&
              locations.count("ls_viewport_origin"));
  const float level = 0.75f, origin[2] = {0.0f, 0.0f};
  gl.Uniform1fv(locations.at("level"), 1, &level);
  gl.Uniform1i(locations.at("ls_bool_bright"), 1);
  gl.Uniform2fv(locations.at("ls_viewport_origin"), 1, origin);
  unsigned char pixels[8 * 2 * 4] = {};
  GLint status[8 * 2] = {};
  program.draw(pixels, status);
  EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
  for (int x = 0; x < 8; ++x) {
    const unsigned char* px = pixels + 4 * x;
    EXPECT_NEAR(px[0], 0.75 * 255, 1.0) << x;
    EXPECT_NEAR(px[1], 0.5 * 255, 1.0) << x;
    EXPECT_NEAR(px[2], (x + 0.5) / 8.0 * 255, 1.0) << x;  // the pixel centre, as GLSL's gl_FragCoord
    EXPECT_EQ(px[3], 255) << x;
  }
  gl.Uniform1i(locations.at("ls_bool_bright"), 0);
  program.draw(pixels, status);
  EXPECT_EQ(pixels[0], 0);
  EXPECT_EQ(pixels[3], 255);
}

// The loop status reaches a SPIR-V host at output location 1 as it reaches the runtime: 0 where the
// loop finished, loop_status_code(0, Limit) where it ran into the language's iteration limit.
TEST(Spirv, TheLoopStatusIsWrittenToLocationOne) {
  if (!has_extension("GL_ARB_gl_spirv"))
    GTEST_SKIP() << "this GL (" << context().description() << ") does not offer GL_ARB_gl_spirv";
  const rt::Gl& gl = context().gl();
  std::string human;
  compiler::CompileResult r = compile_spirv(
      "uniform LtInt n = 10;\n"
      "LtColor main(LtVec2 p) {\n  LtInt m = 0;\n  while (m < n) { m += 1; }\n"
      "  return LtVec4(LtFloat(m) / 100.0, p.y / 2.0, 0.0, 1.0);\n}\n",
      human);
  ASSERT_TRUE(r.ok) << human;
  ASSERT_EQ(r.interface.loops.size(), 1u);
  SpirvProgram program(r.spirv);
  ASSERT_EQ(program.log(), "");
  const auto& locations = r.interface.spirv_locations;
  ASSERT_TRUE(locations.count("n") && locations.count("ls_viewport_origin"));
  const float origin[2] = {0.0f, 0.0f};
  gl.Uniform2fv(locations.at("ls_viewport_origin"), 1, origin);
  unsigned char pixels[8 * 2 * 4] = {};
  GLint status[8 * 2] = {};
  gl.Uniform1i(locations.at("n"), compiler::kLoopIterationLimit + 1);
  program.draw(pixels, status);
  EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
  const int expected = compiler::loop_status_code(0, compiler::LoopStop::Limit);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(status[i], expected) << i;
  // Then a loop that finishes: every pixel's status is written again, as 0.
  gl.Uniform1i(locations.at("n"), 50);
  program.draw(pixels, status);
  EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(status[i], 0) << i;
    EXPECT_NEAR(pixels[4 * i], 0.5 * 255, 1.0) << i;
    EXPECT_NEAR(pixels[4 * i + 1], (i / 8 + 0.5) / 2.0 * 255, 1.0) << i;  // row i / 8
  }
}

}  // namespace
}  // namespace lightshop::test
