// "did you mean": the closest candidate to a misspelt or misremembered name.
//
// Two kinds of slip, tried in this order:
//  - a misspelling (`LiSampelLF`): edit distance, with a missing `Li`/`Lt` prefix forgiven;
//  - a misremembered name (`LiGetCameraRay` for `LiGetRay`, `LiCompositeOver` for `LiOver`,
//    `LiSampleLightField` for `LiSampleLF`): the names share their words, so the candidate whose
//    words the name contains (or that contains the name's words) is the one meant.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "lightshop/compiler/vocabulary.h"

namespace lightshop::compiler {
namespace {

char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
}
bool is_upper(char c) {
  return c >= 'A' && c <= 'Z';
}
bool is_lower(char c) {
  return c >= 'a' && c <= 'z';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// Names compared: longer ones get no suggestion (closest_match).
constexpr size_t kMaxCompared = 64;

// Damerau–Levenshtein (optimal string alignment); a case difference costs half. Both at most
// kMaxCompared characters: three rows on the stack, no allocation (a program of many unknown
// names asks this for each against every name in scope).
double edit_distance(std::string_view a, std::string_view b) {
  double rows[3][kMaxCompared + 1];
  double *before = rows[0], *previous = rows[1], *current = rows[2];
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = double(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = double(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      double cost = a[i - 1] == b[j - 1] ? 0 : lower(a[i - 1]) == lower(b[j - 1]) ? 0.5 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        current[j] = std::min(current[j], before[j - 2] + 1);
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

// Lower-case words of an identifier, split at `_`, at lower→upper and letter↔digit changes, and
// before the last capital of a capital run followed by a lower-case letter:
// `LiGetCameraRay` → li get camera ray, `LiSampleLF` → li sample lf, `HTTPServer` → http server.
// `words` is cleared and refilled, so that a caller comparing one name with many reuses one vector.
void words_of(std::string_view name, std::vector<std::string>& words) {
  words.clear();
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(word);
    word.clear();
  };
  for (size_t i = 0; i < name.size(); ++i) {
    char c = name[i];
    if (c == '_') {
      flush();
      continue;
    }
    if (i > 0 && !word.empty()) {
      char p = name[i - 1];
      bool boundary = (is_upper(c) && (is_lower(p) || is_digit(p))) || (is_digit(c) != is_digit(p)) ||
                      (is_upper(c) && is_upper(p) && i + 1 < name.size() && is_lower(name[i + 1]));
      if (boundary) flush();
    }
    word += lower(c);
  }
  flush();
}

// `candidate` is `name` with the library's prefix `prefix` (`LiSampleLF` for `SampleLF`), compared
// without building the prefixed name (closest_match asks this of every candidate).
bool is_prefixed(std::string_view candidate, std::string_view prefix, std::string_view name) {
  return candidate.size() == prefix.size() + name.size() && candidate.substr(0, prefix.size()) == prefix &&
         candidate.substr(prefix.size()) == name;
}

// The library's namespaces (`Li` functions, `Lt` types) say nothing about which name is meant.
bool is_namespace_word(const std::string& w) {
  return w == "li" || w == "lt";
}

// Equal, or one a prefix of the other of at least three letters (`cam`, `camera`).
bool words_match(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const std::string& shorter = a.size() < b.size() ? a : b;
  const std::string& longer = a.size() < b.size() ? b : a;
  return shorter.size() >= 3 && longer.compare(0, shorter.size(), shorter) == 0;
}

// An abbreviation of consecutive words by their initials: `lf` for light field.
bool abbreviates(const std::string& w, const std::vector<std::string>& in) {
  if (w.size() < 2 || w.size() > in.size()) return false;
  for (size_t start = 0; start + w.size() <= in.size(); ++start) {
    bool all = true;
    for (size_t k = 0; k < w.size() && all; ++k) all = in[start + k][0] == w[k];
    if (all) return true;
  }
  return false;
}

// How many of `of`'s words some word of `in` matches.
size_t matched_words(const std::vector<std::string>& of, const std::vector<std::string>& in,
                     size_t* content) {
  size_t n = 0;
  for (const std::string& w : of)
    if (std::any_of(in.begin(), in.end(), [&](const std::string& v) { return words_match(w, v); }) ||
        abbreviates(w, in)) {
      ++n;
      if (!is_namespace_word(w)) ++*content;
    }
  return n;
}

}  // namespace

std::string closest_match(std::string_view name, const std::vector<std::string>& candidates) {
  if (name.size() > kMaxCompared) return {};
  std::string best;
  double best_distance = 1e9;
  double limit = std::max(1.0, std::floor(double(name.size()) / 3.0));
  for (const std::string& c : candidates) {
    if (c == name || c.size() > kMaxCompared) continue;
    const bool prefixed = is_prefixed(c, "Li", name) || is_prefixed(c, "Lt", name);
    // The distance is at least the difference in length: past the limit, not worth computing.
    const double length_gap = std::abs(double(c.size()) - double(name.size()));
    if (!prefixed && length_gap > limit) continue;
    double dist = edit_distance(name, c);
    // A missing library prefix (`SampleLF` for `LiSampleLF`) is a common slip: allow it.
    if (prefixed) dist = std::min(dist, 1.0);
    if (dist <= limit && dist < best_distance) {
      best_distance = dist;
      best = c;
    }
  }
  if (!best.empty()) return best;

  // No near spelling: look for a candidate made of the name's words, or containing all of them.
  // The one sharing the most meaningful words wins; ties go to the nearer spelling.
  std::vector<std::string> name_words, c_words;
  words_of(name, name_words);
  size_t best_shared = 0;
  for (const std::string& c : candidates) {
    if (c == name || c.size() > kMaxCompared) continue;
    words_of(c, c_words);
    size_t c_content = 0, name_content = 0;
    // The candidate's namespace may be left out (`SampleLightField` for `LiSampleLF`).
    size_t c_namespace_words = size_t(std::count_if(c_words.begin(), c_words.end(), is_namespace_word));
    bool candidate_inside_name =
        matched_words(c_words, name_words, &c_content) >= c_words.size() - c_namespace_words &&
        c_content == c_words.size() - c_namespace_words;
    bool name_inside_candidate = matched_words(name_words, c_words, &name_content) == name_words.size();
    if (!candidate_inside_name && !name_inside_candidate) continue;
    size_t shared = std::max(c_content, name_content);
    if (shared == 0) continue;
    double dist = edit_distance(name, c);
    if (shared > best_shared || (shared == best_shared && dist < best_distance)) {
      best_shared = shared;
      best_distance = dist;
      best = c;
    }
  }
  return best;
}

std::vector<std::string> options_in_usage(std::string_view usage) {
  std::vector<std::string> options;
  auto option_char = [](char c) { return is_lower(c) || is_upper(c) || is_digit(c) || c == '-'; };
  for (size_t i = 0; i < usage.size(); ++i) {
    // An option starts with `-` after a space, `[`, `|`, `(` or a line's start.
    if (usage[i] != '-' || (i > 0 && usage[i - 1] != ' ' && usage[i - 1] != '[' && usage[i - 1] != '|' &&
                            usage[i - 1] != '(' && usage[i - 1] != '\n' && usage[i - 1] != ','))
      continue;
    size_t end = i + 1;
    while (end < usage.size() && option_char(usage[end])) ++end;
    std::string option(usage.substr(i, end - i));
    while (!option.empty() && option.back() == '-') option.pop_back();
    const bool named =
        option.size() >= 2 && option != "--" &&
        (is_lower(option[1]) || is_upper(option[1]) || (option.size() > 2 && option[1] == '-'));
    if (named && std::find(options.begin(), options.end(), option) == options.end())
      options.push_back(option);
    i = end;
  }
  return options;
}

std::string option_suggestion(std::string_view option, std::string_view usage) {
  std::string_view name = option.substr(0, option.find('='));
  std::string best = closest_match(name, options_in_usage(usage));
  return best.empty() || best == name ? std::string() : "; did you mean `" + best + "`?";
}

}  // namespace lightshop::compiler
