#pragma once
// Random well-typed LightShop programs for differential testing (in the manner of Csmith and
// GraphicsFuzz): every construct of the language and every library function, deterministic from a
// seed, and free of what GLSL leaves undefined, so that any two correct implementations agree.
//
// What keeps the programs meaningful (docs/debugging.md, "Differential testing"):
// - no undefined behaviour: integer `/` and `%` get positive operands, shifts counts in [0, 31],
//   indices are clamped, float → int conversions are of bounded values, loops are bounded;
// - no NaN or infinity: every partial function gets a domain it is defined on (`log(abs(x) + 0.5)`),
//   and float magnitudes are kept below 64 (`clamp(e, -64.0, 64.0)` where a bound could grow);
// - no amplified rounding: functions that are discontinuous (`floor`, `step`, comparisons,
//   `LtInt(x)`, branch conditions, …) only see *exact* values — values that no rounding touched on
//   any implementation (dyadic literals, pixel coordinates, integers and sums and products of
//   these within 22 significant bits); transcendental results never decide control flow.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace lightshop::difftest {

struct GeneratorOptions {
  int max_functions = 3;        // helper functions besides main
  int max_statements = 8;       // per block
  int max_block_depth = 3;
  int max_expression_depth = 3;
  // When set, a program it refuses is generated again from seeds derived from this one (the same
  // seed always gives the same program), up to kGeneratorTries programs in all. lsdiff passes the
  // compiler's checks that a random program can fail however well-typed it is: the complexity
  // budget and the loops one after another and nested (docs/language.md, "Limits").
  std::function<bool(const std::string& text)> accept;
};
inline constexpr int kGeneratorTries = 16;

struct GeneratedProgram {
  std::string text;
  // Construct or library function name -> times the program uses it.
  std::map<std::string, int> coverage;
};

// The scene every generated program is checked and rendered against (`lsdiff` builds it):
// camera `view` (id 0, a thin lens over a light field of cards) and `ballcam` (id 1, looking into
// the glass ball's ray table), colour light field `cards` (id 0), ray table `ball` (id 1) and
// `flat` (id 2, synth's plane with its exact depth, wrap clamp), whose depth programs read.
GeneratedProgram generate_program(uint64_t seed, const GeneratorOptions& options = {});

// Every construct the generator knows: the keys a coverage report lists (with the library's
// function names, which the caller adds).
const std::vector<std::string>& construct_names();

}  // namespace lightshop::difftest
