#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace motion::config {

/// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
/// neighbouring characters each cost 1, so the common typo "peroid" is one edit from "period".
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to `word`, if it is near enough to be a plausible typo: at most
/// max(1, |candidate| / 3) edits and fewer than the longer one's length, or one is a prefix of
/// the other of at least 3 characters ("prio" for "priority"). The fewest edits win; ties go to
/// the earlier candidate, so results are stable.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

/// "; did you mean 'x'?" for the closest match, or "" when nothing is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace motion::config
