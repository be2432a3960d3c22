// lsc as a process: exit codes, help, version, usage errors, outputs and diagnostics formats.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <vector>

#include "support.h"

namespace lightshop::compiler::testing {
namespace {

const std::string kLsc = LSC_PATH;

std::filesystem::path temp_dir() {
  auto dir = std::filesystem::temp_directory_path() / ("lsc_cli_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(LscCli, HelpAndVersion) {
  std::string out;
  EXPECT_EQ(run_command(kLsc + " --help", &out), 0);
  EXPECT_NE(out.find("usage: lsc"), std::string::npos);
  EXPECT_EQ(run_command(kLsc + " --version", &out), 0);
  EXPECT_EQ(out.rfind("lsc ", 0), 0u);
}

TEST(LscCli, UsageErrorsExitWithTwo) {
  std::string out;
  EXPECT_EQ(run_command(kLsc + " --bogus x.lsl", &out), 2);
  EXPECT_NE(out.find("unknown option '--bogus'"), std::string::npos);
  EXPECT_EQ(run_command(kLsc, &out), 2);
  EXPECT_EQ(run_command(kLsc + " --target glsl999 x.lsl", &out), 2);
  EXPECT_EQ(run_command(kLsc + " /nonexistent/file.lsl", &out), 2);
  EXPECT_NE(out.find("/nonexistent/file.lsl: error: cannot read the file"), std::string::npos);
  EXPECT_EQ(run_command(kLsc + " --scene /nonexistent.toml " + (test_dir() / "golden/basics.lsl").string(), &out), 2);
}

TEST(LscCli, ProgramErrorsExitWithOneInTheContractFormat) {
  auto dir = temp_dir();
  write_file(dir / "bad.lsl", "LtColor main(LtVec2 p) {\n  return LtVec4(undefinedThing);\n}\n");
  std::string out;
  EXPECT_EQ(run_command(kLsc + " " + (dir / "bad.lsl").string() + " -o " + (dir / "bad.glsl").string(), &out), 1);
  EXPECT_NE(out.find((dir / "bad.lsl").string() + ":2:17: error[E0200]: unknown name `undefinedThing`"), std::string::npos) << out;
  EXPECT_NE(out.find("                ^^^^^^^^^^^^^^"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.glsl")) << "no output on failure";
  EXPECT_EQ(run_command("(" + kLsc + " --diagnostics json " + (dir / "bad.lsl").string() + " 2>" + (dir / "d.json").string() + " >/dev/null)", &out), 1);
  auto j = nlohmann::json::parse(read_file(dir / "d.json"));
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  auto d = j["diagnostics"][0];
  EXPECT_EQ(d["line"], 2);
  EXPECT_EQ(d["column"], 17);
  EXPECT_EQ(d["end_line"], 2);
  EXPECT_EQ(d["end_column"], 31);
  EXPECT_EQ(d["code"], "E0200");
  EXPECT_EQ(d["severity"], "error");
  EXPECT_TRUE(d["notes"].is_array());
  std::filesystem::remove_all(dir);
}

TEST(LscCli, WritesOutputsAndChecks) {
  auto dir = temp_dir();
  std::string input = (test_dir() / "paper/figure2.lsl").string();
  std::string scene = (test_dir() / "paper/toy_scene.toml").string();
  std::string out;
  EXPECT_EQ(run_command(kLsc + " --scene " + scene + " " + input + " -o " + (dir / "f.glsl").string() + " --interface " +
                            (dir / "f.json").string(), &out), 0) << out;
  EXPECT_TRUE(glslang_accepts(read_file(dir / "f.glsl"), Target::Glsl450));
  auto iface = nlohmann::json::parse(read_file(dir / "f.json"));
  EXPECT_EQ(iface["lightfields_used"], nlohmann::json::array({0, 1, 2, 3}));
  EXPECT_EQ(run_command(kLsc + " --check --scene " + scene + " " + input, &out), 0);
  EXPECT_TRUE(out.empty()) << out;
  EXPECT_EQ(run_command(kLsc + " --target spirv --scene " + scene + " " + input + " -o " + (dir / "f.spv").string(), &out), 0);
  EXPECT_GT(std::filesystem::file_size(dir / "f.spv"), 100u);
  // The same input gives byte-identical output.
  EXPECT_EQ(run_command(kLsc + " --scene " + scene + " " + input + " -o " + (dir / "g.glsl").string(), &out), 0);
  EXPECT_EQ(read_file(dir / "f.glsl"), read_file(dir / "g.glsl"));
  std::filesystem::remove_all(dir);
}

// --interface reports each uniform's design metadata exactly as written, and whether it is a colour.
TEST(LscCli, InterfaceReportsUniformMetadata) {
  auto dir = temp_dir();
  write_file(dir / "m.lsl", R"(uniform LtFloat focus = 1.0 [[ float min = 0, float max = 4, float step = 0.25, string label = "Focus", string help = "Plane \"in\" focus" ]];
uniform LtColor tint = LtVec4(1);
uniform LtVec3 albedo = LtVec3(0.5) [[ string widget = "color" ]];
uniform LtInt taps = 8 [[ int min = 1, int max = 64, string widget = "slider" ]];
uniform LtBool on = true;
LtColor main(LtVec2 p) { return on ? tint * focus * LtFloat(taps) + LtVec4(albedo, 0) : LtVec4(0); }
)");
  std::string out;
  ASSERT_EQ(run_command(kLsc + " " + (dir / "m.lsl").string() + " -o " + (dir / "m.glsl").string() + " --interface " + (dir / "m.json").string(), &out), 0) << out;
  auto u = nlohmann::json::parse(read_file(dir / "m.json"))["uniforms"];
  ASSERT_EQ(u.size(), 5u);
  EXPECT_EQ(u[0]["metadata"], nlohmann::json::parse(R"({"min":0.0,"max":4.0,"step":0.25,"label":"Focus","help":"Plane \"in\" focus"})"));
  EXPECT_EQ(u[0]["color"], false);
  EXPECT_EQ(u[1]["metadata"], nlohmann::json::object());
  EXPECT_EQ(u[1]["color"], true);  // LtColor is a colour without saying so
  EXPECT_EQ(u[2]["metadata"]["widget"], "color");
  EXPECT_EQ(u[2]["color"], true);
  EXPECT_EQ(u[3]["metadata"], nlohmann::json::parse(R"({"min":1.0,"max":64.0,"widget":"slider"})"));
  EXPECT_EQ(u[4]["color"], false);
  // Bad metadata is an error with its place; the default outside the range a warning.
  write_file(dir / "bad.lsl", "uniform LtFloat x = 9.0 [[ float max = 1, float mni = 0 ]];\nLtColor main(LtVec2 p) { return LtVec4(x); }\n");
  EXPECT_EQ(run_command(kLsc + " --check " + (dir / "bad.lsl").string(), &out), 1);
  EXPECT_NE(out.find("bad.lsl:1:49: error[E0319]: unknown metadata `mni`; did you mean `min`?"), std::string::npos) << out;
  EXPECT_NE(out.find("warning[W0002]: the default of `x` (9) is above its `max` (1)"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

// Without --scene, lsc finds the scene as the language server does (the first-line directive,
// else scene.toml beside the shader) and says which one it used.
TEST(LscCli, FindsTheShadersSceneAndSaysWhich) {
  auto dir = temp_dir();
  std::filesystem::create_directories(dir / "shaders");
  std::filesystem::create_directories(dir / "scenes");
  std::filesystem::create_directories(dir / "beside");
  const std::string scene =
      "[[camera]]\nname = \"cam\"\n[[lightfield]]\nname = \"knights\"\npath = \"k.lsf\"\n";
  const std::string body =
      "LtColor main(LtVec2 p) { return LiSampleLF(knights, LiGetRay(cam, p, LtVec2(0))); }\n";
  write_file(dir / "scenes/s.toml", scene);
  write_file(dir / "shaders/a.lsl", "// lightshop: scene=../scenes/s.toml\n" + body);
  write_file(dir / "beside/scene.toml", scene);
  write_file(dir / "beside/b.lsl", body);
  std::string out;
  std::string a = (dir / "shaders/a.lsl").string();
  EXPECT_EQ(run_command(kLsc + " --check " + a, &out), 0) << out;
  EXPECT_NE(out.find(a + ": note: using scene " + (dir / "scenes/s.toml").lexically_normal().string() +
                     " (named on the shader's first line)"),
            std::string::npos)
      << out;
  EXPECT_EQ(run_command(kLsc + " --check " + (dir / "beside/b.lsl").string(), &out), 0) << out;
  EXPECT_NE(out.find("using scene " + (dir / "beside/scene.toml").string() + " (beside the shader)"),
            std::string::npos)
      << out;
  // JSON output stays one document; --no-scene checks without one.
  EXPECT_EQ(run_command(kLsc + " --check --diagnostics json " + a, &out), 0) << out;
  EXPECT_EQ(out.find("note"), std::string::npos) << out;
  EXPECT_EQ(run_command(kLsc + " --check --no-scene --color never " + a, &out), 1) << out;
  EXPECT_NE(out.find("unknown name `knights`"), std::string::npos) << out;
  // A directive naming a file that is not there is an I/O error, not a silent check without it.
  write_file(dir / "shaders/c.lsl", "// lightshop: scene=missing.toml\n" + body);
  EXPECT_EQ(run_command(kLsc + " --check " + (dir / "shaders/c.lsl").string(), &out), 2) << out;
  EXPECT_NE(out.find("missing.toml: error: cannot read the scene file"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

// A missing `;` is an insertion point: JSON gives it the one character there, so that editors
// have something to underline.
TEST(LscCli, JsonGivesAnInsertionPointOneCharacter) {
  auto dir = temp_dir();
  write_file(dir / "semi.lsl", "LtColor main(LtVec2 p) {\n  LtFloat x = 1.0\n  return LtVec4(x);\n}\n");
  std::string out;
  EXPECT_EQ(run_command("(" + kLsc + " --no-scene --diagnostics json " + (dir / "semi.lsl").string() + " 2>" +
                            (dir / "d.json").string() + " >/dev/null)",
                        &out),
            1);
  auto j = nlohmann::json::parse(read_file(dir / "d.json"));
  ASSERT_EQ(j["diagnostics"].size(), 1u) << j.dump();
  auto d = j["diagnostics"][0];
  EXPECT_EQ(d["code"], "E0100");
  EXPECT_EQ(d["line"], 2);
  EXPECT_EQ(d["column"], 18);
  EXPECT_EQ(d["end_line"], 2);
  EXPECT_EQ(d["end_column"], 19);
  std::filesystem::remove_all(dir);
}

TEST(LscCli, SceneErrorsUseTheSameFormat) {
  auto dir = temp_dir();
  write_file(dir / "scene.toml", "[[camera]]\nname = \"c\"\nfocal_distnce = 2.0\n");
  std::string out;
  EXPECT_EQ(run_command(kLsc + " --scene " + (dir / "scene.toml").string() + " " + (test_dir() / "golden/basics.lsl").string(), &out), 1);
  EXPECT_NE(out.find((dir / "scene.toml").string() + ":3:1: error[S0002]"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

// The scene's [uniforms] must fit the program's uniforms, as lsrender insists (integers in range
// for LtInt), so that lsc --scene and lsrender agree.
TEST(LscCli, SceneUniformValuesMustFitTheProgram) {
  auto dir = temp_dir();
  write_file(dir / "s.lsl", "uniform LtInt count = 3;\nLtColor main(LtVec2 p) { return LtVec4(LtFloat(count)); }\n");
  write_file(dir / "scene.toml", "[[camera]]\n[uniforms]\ncount = 2.7\n");
  std::string out;
  std::string command = kLsc + " --color never --check --scene " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string();
  EXPECT_EQ(run_command(command, &out), 1);
  EXPECT_NE(out.find("scene.toml:3:9: error[R0102]: uniform `count` is LtInt, but 2.7 is not an integer"), std::string::npos) << out;
  // The value named in the contract's drift: refused by lsc as by lsrender, C and Python.
  write_file(dir / "scene.toml", "[[camera]]\n[uniforms]\ncount = 1.5\n");
  EXPECT_EQ(run_command(command, &out), 1);
  EXPECT_NE(out.find("error[R0102]: uniform `count` is LtInt, but 1.5 is not an integer"), std::string::npos) << out;
  write_file(dir / "scene.toml", "[[camera]]\n[uniforms]\ncount = 2147483648\n");
  EXPECT_EQ(run_command(command, &out), 1);
  EXPECT_NE(out.find("is outside its range"), std::string::npos) << out;
  write_file(dir / "scene.toml", "[[camera]]\n[uniforms]\ncount = 2\n");
  EXPECT_EQ(run_command(command, &out), 0) << out;
  std::filesystem::remove_all(dir);
}

TEST(LscCli, MaxErrorsTruncates) {
  auto dir = temp_dir();
  write_file(dir / "many.lsl", "LtColor main(LtVec2 p) {\n a = 1;\n b = 1;\n c = 1;\n return LtVec4(0);\n}\n");
  std::string out;
  EXPECT_EQ(run_command(kLsc + " --max-errors 1 " + (dir / "many.lsl").string(), &out), 1);
  EXPECT_NE(out.find("2 more diagnostic(s) not shown"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lightshop::compiler::testing

namespace lightshop::compiler::testing {
namespace {

const char* kProgram = "LtColor main(LtVec2 p)\n{\n  return LtVec4(p, 0, 1);\n}\n";

TEST(LscCli, RefusesAnOutputThatIsAnInput) {
  auto dir = temp_dir() / "same";
  std::filesystem::create_directories(dir);
  write_file(dir / "s.lsl", kProgram);
  write_file(dir / "scene.toml", "[[camera]]\nname = \"cam\"\n");
  std::filesystem::create_symlink(dir / "s.lsl", dir / "link.lsl");
  std::string out;
  const std::string s = (dir / "s.lsl").string();
  for (const std::string& args :
       {s + " -o " + s, s + " -o " + (dir / "link.lsl").string(), s + " --output=" + s,
        s + " --interface " + s, "--scene " + (dir / "scene.toml").string() + " " + s + " -o " + (dir / "scene.toml").string(),
        "--format " + s + " -o " + s}) {
    EXPECT_EQ(run_command(kLsc + " " + args, &out), 2) << args;
    EXPECT_NE(out.find("refusing to overwrite it"), std::string::npos) << out;
  }
  EXPECT_EQ(read_file(dir / "s.lsl"), kProgram);
  EXPECT_EQ(read_file(dir / "scene.toml"), "[[camera]]\nname = \"cam\"\n");
  std::filesystem::remove_all(dir);
}

// lsc writes by the rule every tool writes by (input/write_file.h): never through a folder, FIFO
// or device (renaming a file over /dev/null once replaced the device node), refused before any
// work as `lsc: error[E0600]: PATH: why`; a symlink is followed, and the file it names replaced.
TEST(LscCli, OutputsThatAreNotRegularFilesAreRefused) {
  namespace fs = std::filesystem;
  auto dir = temp_dir() / "outputs";
  fs::create_directories(dir);
  write_file(dir / "s.lsl", kProgram);
  ASSERT_EQ(::mkfifo((dir / "fifo.glsl").c_str(), 0600), 0);
  fs::create_directory(dir / "folder.glsl");
  // A device is reached only through a link here: should the rule break, the link is what the
  // rename replaces, never the node.
  fs::create_symlink("/dev/null", dir / "null.glsl");
  fs::create_symlink(dir / "nowhere.glsl", dir / "dangling.glsl");
  const std::string s = (dir / "s.lsl").string();
  const std::string lsc = "timeout -k 5 60 " + kLsc;
  std::string out;
  struct Refusal {
    std::string args, path, why;
  };
  const std::string fifo = (dir / "fifo.glsl").string(), folder = (dir / "folder.glsl").string(),
                    null = (dir / "null.glsl").string(), dangling = (dir / "dangling.glsl").string();
  for (const Refusal& r : std::vector<Refusal>{
           {s + " -o " + fifo, fifo, "is a FIFO, not a regular file"},
           {s + " -o " + folder, folder, "is a folder, not a file"},
           {s + " -o " + null, null, "is a device, not a regular file"},
           {s + " --interface " + null, null, "is a device, not a regular file"},
           {s + " --target spirv -o " + fifo, fifo, "is a FIFO, not a regular file"},
           {"--format " + s + " -o " + fifo, fifo, "is a FIFO, not a regular file"},
           {s + " -o " + dangling, dangling, "is a symlink that names no file"}}) {
    EXPECT_EQ(run_command(lsc + " " + r.args, &out), 2) << r.args;
    EXPECT_NE(out.find("lsc: error[E0600]: " + r.path + ": " + r.why), std::string::npos) << r.args << "\n" << out;
  }
  EXPECT_TRUE(fs::is_symlink(dir / "null.glsl"));
  EXPECT_TRUE(fs::is_fifo(dir / "fifo.glsl"));
  EXPECT_TRUE(fs::is_empty(dir / "folder.glsl"));
  EXPECT_FALSE(fs::exists(dir / "nowhere.glsl"));
  // A link to a regular file: the file is replaced and the link stays.
  write_file(dir / "real.glsl", "old\n");
  fs::create_symlink(dir / "real.glsl", dir / "link.glsl");
  EXPECT_EQ(run_command(kLsc + " " + s + " -o " + (dir / "link.glsl").string(), &out), 0) << out;
  EXPECT_TRUE(fs::is_symlink(dir / "link.glsl"));
  EXPECT_NE(read_file(dir / "real.glsl").find("void main"), std::string::npos);
  // A name whose temporary sibling would exceed the file system's 255 bytes is refused before
  // the compile, not at the write; one that fits is written.
  const std::string long_name = (dir / (std::string(246, 'n') + ".glsl")).string();
  EXPECT_EQ(run_command(kLsc + " " + s + " -o " + long_name, &out), 2);
  EXPECT_NE(out.find("lsc: error[E0600]: " + long_name + ": the name is too long for the temporary file"),
            std::string::npos)
      << out;
  EXPECT_EQ(run_command(kLsc + " " + s + " -o " + (dir / (std::string(200, 'n') + ".glsl")).string(), &out), 0)
      << out;
  std::size_t left = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    left += e.path().filename().string().find(".tmp") != std::string::npos;
  EXPECT_EQ(left, 0u) << "no temporary file is left behind";
  fs::remove_all(dir);
}

TEST(LscCli, FormatRefusesSyntaxErrorsAndCheckChecks) {
  auto dir = temp_dir() / "format";
  std::filesystem::create_directories(dir);
  const std::string broken = "LtColor main(LtVec2 p) {\n  return LtVec4(p, 0, 1)\n  LtFloat = ;\n}\n";
  write_file(dir / "broken.lsl", broken);
  std::string out;
  EXPECT_EQ(run_command(kLsc + " --format --in-place " + (dir / "broken.lsl").string(), &out), 1);
  EXPECT_NE(out.find("error[E0100]"), std::string::npos) << out;
  EXPECT_EQ(read_file(dir / "broken.lsl"), broken) << "a file with syntax errors is never rewritten";
  EXPECT_EQ(run_command(kLsc + " --format " + (dir / "broken.lsl").string(), &out), 1);
  // A semantic error does not stop formatting (names are not the formatter's business).
  write_file(dir / "names.lsl", "LtColor main(LtVec2 p) {\nreturn LtVec4(unknownName);\n}\n");
  EXPECT_EQ(run_command(kLsc + " --format --in-place " + (dir / "names.lsl").string(), &out), 0) << out;
  EXPECT_EQ(read_file(dir / "names.lsl"), "LtColor main(LtVec2 p)\n{\n  return LtVec4(unknownName);\n}\n");
  // --check: exit 1 when the file is not formatted, 0 when it is; nothing is printed or written.
  write_file(dir / "ugly.lsl", "LtColor main(LtVec2 p){return LtVec4(p,0,1);}\n");
  EXPECT_EQ(run_command("(" + kLsc + " --format --check " + (dir / "ugly.lsl").string() + " 2>&1)", &out), 1);
  EXPECT_EQ(out, "");
  EXPECT_EQ(read_file(dir / "ugly.lsl"), "LtColor main(LtVec2 p){return LtVec4(p,0,1);}\n");
  write_file(dir / "tidy.lsl", kProgram);
  EXPECT_EQ(run_command("(" + kLsc + " --format --check " + (dir / "tidy.lsl").string() + " 2>&1)", &out), 0);
  EXPECT_EQ(out, "");
  EXPECT_EQ(run_command(kLsc + " --format --check --in-place " + (dir / "tidy.lsl").string(), &out), 2);
  std::filesystem::remove_all(dir);
}

TEST(LscCli, ScenesAndProgramsMustBeRegularFiles) {
  auto dir = temp_dir() / "special";
  std::filesystem::create_directories(dir);
  write_file(dir / "s.lsl", kProgram);
  std::filesystem::create_symlink("/dev/zero", dir / "zero.toml");
  std::filesystem::create_symlink("/dev/urandom", dir / "random.toml");
  std::filesystem::create_symlink(dir / "self.toml", dir / "self.toml");
  ASSERT_EQ(::mkfifo((dir / "fifo.toml").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((dir / "fifo.lsl").c_str(), 0600), 0);
  const std::string s = (dir / "s.lsl").string();
  // Bounded: a regression that opens a FIFO for reading fails (124) instead of hanging the suite.
  const std::string lsc = "timeout -k 5 60 " + kLsc;
  std::string out;
  for (const char* name : {"zero.toml", "random.toml", "self.toml", "fifo.toml"}) {
    EXPECT_EQ(run_command(lsc + " --scene " + (dir / name).string() + " " + s, &out), 2) << name;
    EXPECT_NE(out.find("cannot read the scene file: is a"), std::string::npos) << out;
  }
  EXPECT_NE(out.find("is a FIFO, not a regular file"), std::string::npos) << out;
  EXPECT_EQ(run_command(lsc + " " + (dir / "fifo.lsl").string(), &out), 2);
  EXPECT_NE(out.find("is a FIFO, not a regular file"), std::string::npos) << out;
  EXPECT_EQ(run_command(kLsc + " " + dir.string(), &out), 2);
  EXPECT_NE(out.find("is a folder"), std::string::npos) << out;
  // The scene size limit is lsrender's: 16 MiB.
  write_file(dir / "big.toml", "# " + std::string((16u << 20), 'x') + "\n");
  EXPECT_EQ(run_command(kLsc + " --scene " + (dir / "big.toml").string() + " " + s, &out), 2);
  EXPECT_NE(out.find("is too large"), std::string::npos) << out;
  // A dotted key 100 000 parts deep is a scene error, not a crash.
  std::string key = "a";
  for (int i = 0; i < 100000; ++i) key += ".a";
  write_file(dir / "deep.toml", key + " = 1\n");
  EXPECT_EQ(run_command(kLsc + " --scene " + (dir / "deep.toml").string() + " " + s, &out), 1);
  EXPECT_NE(out.find("deep.toml:1:128: error[S0012]"), std::string::npos) << out.substr(0, 500);
  std::filesystem::remove_all(dir);
}

TEST(LscCli, JsonDiagnosticsAreADocumentEvenWhenEmpty) {
  auto dir = temp_dir();
  write_file(dir / "clean.lsl", kProgram);
  std::string out;
  EXPECT_EQ(run_command("(" + kLsc + " --no-scene --check --diagnostics json " + (dir / "clean.lsl").string() +
                            " 2>&1)",
                        &out),
            0);
  EXPECT_EQ(nlohmann::json::parse(out), nlohmann::json::parse(R"({"diagnostics":[]})")) << out;
  std::filesystem::remove_all(dir);
}

TEST(LscCli, AnOutputBesideCheckIsAUsageError) {
  auto dir = temp_dir();
  write_file(dir / "clean.lsl", kProgram);
  std::string out;
  // --check writes nothing, so --interface (or -o) with it is a contradiction, not silently dropped.
  EXPECT_EQ(run_command(kLsc + " --no-scene --check --interface " + (dir / "i.json").string() + " " +
                            (dir / "clean.lsl").string(),
                        &out),
            2);
  EXPECT_NE(out.find("lsc: error: --interface writes a file and --check writes nothing"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "i.json"));
  std::filesystem::remove_all(dir);
}

TEST(LscCli, AnUnknownOptionGetsTheClosestKnownOne) {
  std::string out;
  EXPECT_EQ(run_command(kLsc + " --chek x.lsl", &out), 2);
  EXPECT_NE(out.find("unknown option '--chek'; did you mean `--check`?"), std::string::npos) << out;
  EXPECT_EQ(run_command(kLsc + " --diagnostic=json x.lsl", &out), 2);
  EXPECT_NE(out.find("did you mean `--diagnostics`?"), std::string::npos) << out;
  EXPECT_EQ(run_command(kLsc + " --zzzzzz x.lsl", &out), 2);
  EXPECT_EQ(out.find("did you mean"), std::string::npos) << out;
}

TEST(LscCli, AProgramOverTheSizeLimitIsE0005AsInLsrender) {
  auto dir = temp_dir();
  write_file(dir / "big.lsl", std::string(kProgram) + std::string((16u << 20) + 1 - std::string(kProgram).size(), ' '));
  ASSERT_EQ(std::filesystem::file_size(dir / "big.lsl"), (16u << 20) + 1);
  std::string out;
  EXPECT_EQ(run_command(kLsc + " --no-scene --check " + (dir / "big.lsl").string(), &out), 1);
  EXPECT_NE(out.find((dir / "big.lsl").string() + ":1:1: error[E0005]: file is 16777217 bytes; the limit is 16777216"),
            std::string::npos)
      << out.substr(0, 400);
  std::filesystem::remove_all(dir);
}

TEST(LscCli, AByteOrderMarkIsSkipped) {
  auto dir = temp_dir();
  write_file(dir / "bom.lsl", "\xEF\xBB\xBF" + std::string(kProgram));
  std::string out;
  EXPECT_EQ(run_command(kLsc + " --no-scene --check " + (dir / "bom.lsl").string(), &out), 0) << out;
  EXPECT_TRUE(out.empty()) << out;
  std::filesystem::remove_all(dir);
}

TEST(LscCli, FormatInPlaceWritesThroughASymlink) {
  auto dir = temp_dir() / "link";
  std::filesystem::create_directories(dir);
  write_file(dir / "target.lsl", "LtColor main(LtVec2 p){return LtVec4(p,0,1);}\n");
  std::filesystem::create_symlink("target.lsl", dir / "link.lsl");
  std::string out;
  EXPECT_EQ(run_command(kLsc + " --format --in-place " + (dir / "link.lsl").string(), &out), 0) << out;
  // The documented output rule: the link is followed, the file it names replaced, the link kept.
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.lsl"));
  EXPECT_EQ(std::filesystem::read_symlink(dir / "link.lsl"), "target.lsl");
  EXPECT_EQ(read_file(dir / "target.lsl"), kProgram);
  std::filesystem::remove_all(dir);
}

TEST(LscCli, GlslSamplingFunctionsPointToLiSampleLF) {
  auto dir = temp_dir();
  for (const char* call : {"texture(t, p)", "texelFetch(t, LtIVec2(0, 0), 0)", "texture2D(t, p)"}) {
    write_file(dir / "glsl.lsl", "LtColor main(LtVec2 p)\n{\n  LtInt t = 0;\n  return " + std::string(call) + ";\n}\n");
    std::string out;
    EXPECT_EQ(run_command(kLsc + " --no-scene --check " + (dir / "glsl.lsl").string(), &out), 1);
    EXPECT_NE(out.find("error[E0"), std::string::npos) << out;
    EXPECT_NE(out.find("`LiSampleLF(lightField, ray)`"), std::string::npos) << call << "\n" << out;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lightshop::compiler::testing
