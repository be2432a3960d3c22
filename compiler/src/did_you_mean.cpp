// "did you mean": the closest candidate to a misspelt name.
#include <algorithm>
#include <cmath>

#include "lightshop/compiler/vocabulary.h"

namespace lightshop::compiler {

std::string closest_match(std::string_view name, const std::vector<std::string>& candidates) {
  auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; };
  auto distance = [&](std::string_view a, std::string_view b) {
    // Damerau–Levenshtein (optimal string alignment), case differences cost half.
    std::vector<std::vector<double>> d(a.size() + 1, std::vector<double>(b.size() + 1));
    for (size_t i = 0; i <= a.size(); ++i) d[i][0] = double(i);
    for (size_t j = 0; j <= b.size(); ++j) d[0][j] = double(j);
    for (size_t i = 1; i <= a.size(); ++i)
      for (size_t j = 1; j <= b.size(); ++j) {
        double cost = a[i - 1] == b[j - 1] ? 0 : lower(a[i - 1]) == lower(b[j - 1]) ? 0.5 : 1;
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
          d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    return d[a.size()][b.size()];
  };
  if (name.size() > 64) return {};
  std::string best;
  double best_distance = 1e9;
  double limit = std::max(1.0, std::floor(double(name.size()) / 3.0));
  for (const std::string& c : candidates) {
    if (c == name || c.size() > 64) continue;
    double dist = distance(name, c);
    // A missing library prefix (`SampleLF` for `LiSampleLF`) is a common slip: allow it.
    if ((c == "Li" + std::string(name)) || (c == "Lt" + std::string(name))) dist = std::min(dist, 1.0);
    if (dist <= limit && dist < best_distance) {
      best_distance = dist;
      best = c;
    }
  }
  return best;
}

}  // namespace lightshop::compiler
