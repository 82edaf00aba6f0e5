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

}  // namespace shapeflow
