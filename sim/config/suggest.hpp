// "Did you mean ...?" for unknown configuration keys.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace blursim::config {

// Levenshtein edit distance (insertions, deletions, substitutions, each cost 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The known key closest to `unknown`: an exact match of the last path component in another group
// wins (a key put under the wrong parent), else the smallest edit distance if it is small enough
// to be a plausible typo. Empty when nothing is close.
std::optional<std::string> closest_key(std::string_view unknown,
                                       const std::vector<std::string>& known);

}  // namespace blursim::config
