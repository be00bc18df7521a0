#include "timeline/text.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include "core/number_text.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline::detail {

static std::string lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The YAML core-schema decimal grammar, checked by hand because std::from_chars also accepts
// "inf", "nan" and "1." variants that YAML would read as strings, and rejects a leading '+'.
static bool isDecimal(std::string_view t) {
  size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  size_t digits = 0;
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    size_t exponentDigits = 0;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++exponentDigits;
    if (exponentDigits == 0) return false;
  }
  return i == t.size();
}

static bool isNonFiniteSpelling(std::string_view text) {
  std::string t = lowercase(text);
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  return t == ".inf" || t == ".nan" || t == "inf" || t == "nan" || t == "infinity";
}

// Parses a text isDecimal() accepted. nullopt when it does not fit a finite double.
static std::optional<double> decimalValue(std::string_view t) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

NumberText classifyNumber(std::string_view text) {
  if (isDecimal(text)) return decimalValue(text) ? NumberText::Finite : NumberText::NonFinite;
  return isNonFiniteSpelling(text) ? NumberText::NonFinite : NumberText::NotANumber;
}

std::optional<double> parseNumber(std::string_view text) {
  if (!isDecimal(text)) return std::nullopt;
  return decimalValue(text);
}

std::optional<double> parseSignedSeconds(std::string_view text) {
  if (!text.empty() && text.back() == 's') text.remove_suffix(1);
  return parseNumber(text);
}

std::string formatNumber(double value) { return shortestNumber(value); }

std::string formatNumber(float value) { return shortestNumber(value); }

std::string formatSeconds(double seconds) {
  const double rounded = std::round(seconds * 1000.0) / 1000.0;
  return formatNumber(rounded == 0.0 ? 0.0 : rounded) + " s";  // never "-0 s"
}

std::string formatVector(glm::vec3 v) {
  return "[" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + "]";
}

std::string joinAlternatives(std::span<const std::string_view> names, std::string_view lastSeparator) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? std::string(lastSeparator) : std::string(", ");
    out += names[i];
  }
  return out;
}

std::string quotedAlternatives(std::span<const std::string_view> names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += "'" + std::string(names[i]) + "'";
  }
  return out;
}

}  // namespace fracaleido::timeline::detail

namespace fracaleido::timeline {

std::optional<double> parseTimeSeconds(std::string_view text) {
  const std::optional<double> seconds = detail::parseSignedSeconds(text);
  if (!seconds || *seconds < 0) return std::nullopt;
  return *seconds + 0.0;  // "-0" reads as 0, not -0
}

}  // namespace fracaleido::timeline
