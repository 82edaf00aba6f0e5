#include "core/input/did_you_mean.hpp"

#include <algorithm>
#include <numeric>

#include "core/error.hpp"

namespace shapeflow {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> nearest_name(const std::string& word,
                                        const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = std::min<std::size_t>(3, std::max<std::size_t>(1, word.size() / 3));
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d <= best_distance && (!best || d < best_distance)) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

void throw_unknown_name(const std::string& what, const std::string& name,
                        const std::vector<std::string>& names) {
  std::string message = "unknown " + what + " \"" + name + "\"";
  if (auto guess = nearest_name(name, names)) message += "; did you mean " + *guess + "?";
  message += names.empty() ? "" : "; the " + what + "s are";
  for (std::size_t i = 0; i < names.size(); ++i) message += (i ? ", " : " ") + names[i];
  throw InputError(message);
}

}  // namespace shapeflow
