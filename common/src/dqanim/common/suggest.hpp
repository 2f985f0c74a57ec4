#pragma once
/// \file
/// "Did you mean …?" for misspelt keys and names: the one copy every module uses (scene keys,
/// resource-policy limit names).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dqanim {

/// The optimal-string-alignment edit distance between a and b: the fewest insertions, deletions,
/// substitutions and swaps of two adjacent bytes turning a into b. Comparison is case-sensitive
/// and bytewise. Cost O(|a|·|b|); inputs longer than 256 bytes are compared by their first 256.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` by editDistance() (ties: the earlier candidate), when it is
/// close enough to be a plausible typo: distance ≤ max(1, |word| / 3) (so "colr" → "color",
/// "backgound" → "background", but nothing for "xyz"). Case differences alone ("Color") always
/// match. Empty when no candidate is close enough.
std::optional<std::string> closestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates);

}  // namespace dqanim
