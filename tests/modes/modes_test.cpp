// The light-field mode table (modes/modes.def) and its derived forms: the enums the scene and
// light-field libraries share, the spellings of scene files, the numbers of LiAttributeLF and the
// constants of the GLSL library.
#include "lightshop/modes/modes.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <type_traits>

#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/sampler.h"
#include "lightshop/scene/scene.h"
#include "lightshop/stdlib/snippets.h"

namespace ls = lightshop;
namespace modes = lightshop::modes;

namespace {

// One type from the scene file to the sampler: no conversion between two orders.
static_assert(std::is_same_v<ls::scene::Sampling, ls::lightfield::Sampling>);
static_assert(std::is_same_v<ls::scene::Wrap, ls::lightfield::Wrap>);

template <modes::Mode E>
void expect_round_trips() {
  std::set<int> values;
  std::set<std::string_view> texts;
  int rows = 0;
  for (const modes::ModeInfo& m : modes::kAll) {
    if (m.type != modes::Traits<E>::type) continue;
    ++rows;
    EXPECT_TRUE(values.insert(m.value).second) << m.type << " repeats the value " << m.value;
    EXPECT_TRUE(texts.insert(m.text).second) << m.type << " repeats the text " << m.text;
    std::optional<E> parsed = modes::parse<E>(m.text);
    ASSERT_TRUE(parsed) << m.text;
    EXPECT_EQ(modes::value(*parsed), m.value);
    EXPECT_EQ(modes::name(*parsed), m.text);
    EXPECT_EQ(modes::from_value<E>(m.value), parsed);
  }
  EXPECT_GE(rows, 2) << modes::Traits<E>::type;
  EXPECT_FALSE(modes::parse<E>("no such mode"));
  EXPECT_FALSE(modes::from_value<E>(-1));
  EXPECT_FALSE(modes::name(modes::Traits<E>::default_value).empty());
}

TEST(Modes, EveryRowRoundTripsThroughTextAndValue) {
  expect_round_trips<modes::Sampling>();
  expect_round_trips<modes::Wrap>();
  expect_round_trips<modes::Content>();
  expect_round_trips<modes::Decode>();
  expect_round_trips<modes::Layout>();
  expect_round_trips<modes::Kind>();
  EXPECT_EQ(modes::choices<modes::Wrap>(), "\"border\", \"clamp\" or \"repeat\"");
  // The manifest's spelling (docs/lightfield-format.md) is the light-field library's.
  EXPECT_STREQ(ls::lightfield::to_string(ls::lightfield::Content::ray_table), "ray-table");
}

TEST(Modes, GlslLibraryHoldsTheTablesIntegers) {
  // Every `@<TYPE>_<NAME>@` is replaced when the snippets are read; none is left for the driver.
  for (const ls::stdlib::Snippet& s : ls::stdlib::snippets())
    for (const modes::ModeTypeInfo& t : modes::kTypes) {
      std::string placeholder = "@" + std::string(t.type) + "_";
      for (char& c : placeholder) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      EXPECT_EQ(s.body.find(placeholder), std::string::npos) << s.name << " keeps " << placeholder;
    }
  // The blend tests the quadralinear value and the border and repeat wraps by the table's numbers.
  const ls::stdlib::Snippet* common = ls::stdlib::find_snippet("lf_common");
  ASSERT_TRUE(common);
  auto has = [&](const std::string& text) { return common->body.find(text) != std::string::npos; };
  EXPECT_TRUE(has("sampling == " + std::to_string(modes::value(modes::Sampling::quadralinear)) + " ? 1.0"));
  EXPECT_TRUE(has("wrap == " + std::to_string(modes::value(modes::Wrap::repeat)) + " ? idx"));
  EXPECT_TRUE(has("decode == " + std::to_string(modes::value(modes::Decode::srgb)) + " ? ls_srgb_decode"));
  // The specialisation defines are the same numbers.
  ls::stdlib::LightFieldLayout layout;
  layout.sampling = modes::Sampling::nearest;
  layout.wrap = modes::Wrap::clamp;
  layout.decode = modes::Decode::square_root;
  const ls::stdlib::Snippet* sample = ls::stdlib::find_snippet("sample_lf");
  ASSERT_TRUE(sample);
  ls::stdlib::SnippetParameters p;
  p.layout = &layout;
  const std::string text = ls::stdlib::instantiate(*sample, p);
  EXPECT_NE(text.find("#define LS_LF_0_SAMPLING 0\n#define LS_LF_0_WRAP 1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#define LS_LF_0_DECODE 2\n"), std::string::npos);
}

TEST(Modes, AttributeNumbersAreTheTablesAndNothingElse) {
  ls::scene::LightFieldRef lf;
  EXPECT_EQ(lf.sampling, modes::Sampling::quadralinear);
  EXPECT_EQ(lf.wrap, modes::Wrap::border);
  const double nearest[] = {0}, repeat[] = {2}, half[] = {1.5}, three[] = {3};
  EXPECT_EQ(ls::scene::set_lightfield_attribute(lf, "sampling", nearest), "");
  EXPECT_EQ(lf.sampling, modes::Sampling::nearest);
  EXPECT_EQ(ls::scene::set_lightfield_attribute(lf, "wrap", repeat), "");
  EXPECT_EQ(lf.wrap, modes::Wrap::repeat);
  EXPECT_EQ(ls::scene::set_lightfield_attribute(lf, "sampling", half),
            "`sampling` is 0 (nearest) or 1 (quadralinear)");
  EXPECT_EQ(ls::scene::set_lightfield_attribute(lf, "wrap", three),
            "`wrap` is 0 (border), 1 (clamp) or 2 (repeat)");
  EXPECT_EQ(lf.sampling, modes::Sampling::nearest);
  EXPECT_EQ(lf.wrap, modes::Wrap::repeat);
}

TEST(Modes, SceneFilesSpellEveryModeAsTheTableDoes) {
  for (const auto& [text, sampling] : modes::options<modes::Sampling>())
    for (const auto& [wrap_text, wrap] : modes::options<modes::Wrap>()) {
      ls::SourceManager sources;
      ls::DiagnosticList diagnostics;
      const std::string scene = "[[lightfield]]\npath = \"p\"\nsampling = \"" + std::string(text) +
                                "\"\nwrap = \"" + std::string(wrap_text) + "\"\n";
      std::optional<ls::scene::Scene> s =
          ls::scene::parse_scene(sources, sources.add("/s/scene.toml", scene), "/s/scene.toml", diagnostics);
      ASSERT_TRUE(s) << scene;
      EXPECT_EQ(s->lightfields.at(0).sampling, sampling);
      EXPECT_EQ(s->lightfields.at(0).wrap, wrap);
      const std::string back = ls::scene::to_toml(*s, "/s");
      EXPECT_NE(back.find("sampling = '" + std::string(text) + "'"), std::string::npos) << back;
      EXPECT_NE(back.find("wrap = '" + std::string(wrap_text) + "'"), std::string::npos) << back;
    }
}

}  // namespace
