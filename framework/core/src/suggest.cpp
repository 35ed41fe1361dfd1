#include "chladni/suggest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace chladni {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment distance: typos are mostly one insertion, deletion,
  // substitution or swap of neighbouring letters.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  auto low = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = low(a[i - 1]) == low(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && low(a[i - 1]) == low(b[j - 2]) && low(a[i - 2]) == low(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::optional<std::string> did_you_mean(std::string_view word,
                                        const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::size_t dist = edit_distance(word, c);
    if (!best || dist < best_distance) {
      best = c;
      best_distance = dist;
    }
  }
  // Accept up to a third of the longer word's letters wrong (at least one, at most three).
  const std::size_t longest = best ? std::max(word.size(), best->size()) : 0;
  const std::size_t allowed = std::clamp<std::size_t>(longest / 3, 1, 3);
  if (!best || best_distance > allowed) return std::nullopt;
  return best;
}

std::string unknown_name_message(std::string_view what, std::string_view word,
                                 const std::vector<std::string>& candidates) {
  std::string msg = fmt::format("unknown {} '{}'", what, word);
  if (auto guess = did_you_mean(word, candidates))
    msg += fmt::format("; did you mean '{}'?", *guess);
  msg += fmt::format(" (valid: {})", fmt::join(candidates, ", "));
  return msg;
}

}  // namespace chladni
