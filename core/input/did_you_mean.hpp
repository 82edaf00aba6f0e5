#pragma once
#include <optional>
#include <string>
#include <vector>

namespace shapeflow {

// Levenshtein distance between two strings.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate nearest to `word`, if it is a plausible misspelling (at most a third of its letters
// differ, and at most 3).
std::optional<std::string> nearest_name(const std::string& word,
                                        const std::vector<std::string>& candidates);

// Throws the InputError for a name that is not among `names`: "unknown <what> "<name>"; did you
// mean ...? The <what>s are a, b, c".
[[noreturn]] void throw_unknown_name(const std::string& what, const std::string& name,
                                     const std::vector<std::string>& names);

}  // namespace shapeflow
