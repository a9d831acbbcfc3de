// "Did you mean ...?" for a mistyped name: the candidate nearest to a word
// by edit distance, when it is near enough to be a likely typo.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sixdof::reference {

// Levenshtein distance (insertions, deletions, substitutions; case-sensitive).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate with the smallest edit distance to `word` (the first of
// equals), if that distance is at most max(2, |word| / 3): beyond, a
// suggestion is more often wrong than helpful.
std::optional<std::string> nearest_name(std::string_view word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sixdof::reference
