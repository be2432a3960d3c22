#pragma once
// Expected diagnostics written in a failing input beside the lines they refer to, for every fail
// suite (programs: tests/compiler/fail/, scenes: tests/scene/fail/). After the comment marker
// (`//` in a program, `#` in a scene file):
//   ~ error[CODE]@COL: fragment    a diagnostic on this line, at column COL (in characters)
//   ~^ ...  ~^^ ...  ~v ...        the same for the line above (two above, below)
//   ~ warning[CODE]@COL: fragment  a warning
//   ~ note@COL: fragment           a note pointing at this line and column
//   ~ note: fragment               a note without a place, on its diagnostic's line
// A line may hold several (a diagnostic and its notes). The check is exhaustive: every
// diagnostic and note produced must be expected, and every expectation met.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "lightshop/diagnostics/diagnostics.h"

namespace lightshop::test_support {

struct Expectation {
  uint32_t line = 0;
  uint32_t column = 0;   // 0: none written (only a note without a place may omit it)
  std::string severity;  // error, warning or note
  std::string code;      // empty for notes
  std::string fragment;
};
std::vector<Expectation> parse_expectations(const std::string& text, const std::string& comment);

// One diagnostic or note as produced, reduced to what an expectation states.
struct Produced {
  uint32_t line = 0;
  uint32_t column = 0;  // 0 for a note without a place
  std::string severity;
  std::string code;
  std::string message;
};
// The diagnostics and notes that lie in `file` (notes elsewhere, such as in a scene, are left
// to that file's suite); a note without a place gets its diagnostic's line.
std::vector<Produced> produced_in(const DiagnosticList& diagnostics, const SourceManager& sources,
                                  FileId file);

// What does not match, one line each: produced but not expected, expected but not produced, an
// expectation without its column. Empty when all is as expected.
std::vector<std::string> mismatches(const std::vector<Expectation>& expected,
                                    const std::vector<Produced>& produced);

// The files of `folder` whose names end in `extension` (".lsl", ".toml"), sorted: a fail suite.
std::vector<std::filesystem::path> files_in(const std::filesystem::path& folder,
                                            const std::string& extension);

}  // namespace lightshop::test_support
