#pragma once
// "did you mean ...?" for typos in keys, operator names and flags.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace fracaleido {

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions).
int editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word`, if it is close enough to be a plausible typo:
// at most 1 edit for words up to 4 characters, at most a third of the length beyond.
std::optional<std::string> nearestName(std::string_view word, std::span<const std::string_view> candidates);

// " (did you mean 'light'?)"-style suffix, or "" when nothing is close.
std::string didYouMean(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace fracaleido
