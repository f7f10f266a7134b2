#pragma once
// Small text helpers shared by error messages.

#include <string>
#include <string_view>
#include <vector>

#include "kitewake/core/export.hpp"

namespace kitewake {

// Levenshtein distance (insertions, deletions, substitutions).
KITEWAKE_API std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word` if it is close enough to be a likely typo
// (distance at most max(2, |word| / 3), or one a prefix of the other);
// empty otherwise.
KITEWAKE_API std::string nearest(std::string_view word, const std::vector<std::string>& candidates);

// "; did you mean 'X'?" or "" when nothing is close.
KITEWAKE_API std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

// `text` on one line: newlines, tabs and other control characters as C
// escapes (\n, \t, \x01), so that a value quoted in an error message
// cannot split the message's one line per problem.
KITEWAKE_API std::string one_line(std::string_view text);

// "a, b, c"
KITEWAKE_API std::string join(const std::vector<std::string>& items, std::string_view sep = ", ");

}  // namespace kitewake
