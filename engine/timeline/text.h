#pragma once
// Text helpers of the timeline module that need no YAML: numbers and times as a timeline
// writes them, and numbers as messages print them. Internal to engine/timeline.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

namespace fracaleido::timeline::detail {

enum class NumberText { Finite, NonFinite, NotANumber };

// Classifies a plain YAML scalar. Finite numbers are YAML 1.2 core-schema decimals: an
// optional sign, digits with an optional fraction (or a bare fraction, ".5") and an optional
// exponent. NonFinite is what should be rejected by name rather than as garbage: .inf, .nan
// (any case, any sign) and decimals too large for a double (1e400).
NumberText classifyNumber(std::string_view text);

// The value of a Finite number text; nullopt for anything else.
std::optional<double> parseNumber(std::string_view text);

// "2.5s" or "2.5" (seconds, possibly negative); nullopt for anything else.
std::optional<double> parseSignedSeconds(std::string_view text);

// Shortest text that reads back as the same value: 0.1f -> "0.1", 2.0 -> "2".
std::string formatNumber(double value);
std::string formatNumber(float value);
std::string formatVector(glm::vec3 v);  // "[x, y, z]"
// A time in messages, to the millisecond: "0.033 s" for frame 1 at 30 fps, not 0.03333333333333333.
std::string formatSeconds(double seconds);

// "a, b or c" for lists in messages.
std::string joinAlternatives(std::span<const std::string_view> names, std::string_view lastSeparator = " or ");
// "'a', 'b' or 'c'" for the words a value may be.
std::string quotedAlternatives(std::span<const std::string_view> names);

}  // namespace fracaleido::timeline::detail
