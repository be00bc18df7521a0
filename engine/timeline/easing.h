#pragma once
// Robert Penner's easing functions (Penner, "Programming Macromedia Flash MX", 2002, ch. 7),
// normalised to u in [0, 1] -> [0, 1]. Pure maths, no YAML.
//
// Penner's convention, which is Fracaleido's: `in` accelerates from rest (slow at the key the
// segment starts from), `out` decelerates into the next key, `in_out` does both (the in curve
// on the first half, the out curve on the second). Every function maps 0 to 0 and 1 to 1
// exactly; `back` and `elastic` overshoot in between, `bounce` stays within [0, 1].
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace fracaleido::timeline {

enum class EaseCurve { None, Sine, Quad, Cubic, Quart, Quint, Expo, Circ, Back, Bounce, Elastic };
enum class EaseDirection { In, Out, InOut };

struct Ease {
  EaseCurve curve = EaseCurve::None;  // None: u unchanged
  EaseDirection direction = EaseDirection::In;

  bool operator==(const Ease&) const = default;
};

// Indexed by EaseCurve (None is "none").
inline constexpr std::array<std::string_view, 11> kEaseCurveNames = {
    "none", "sine", "quad", "cubic", "quart", "quint", "expo", "circ", "back", "bounce", "elastic"};
static_assert(kEaseCurveNames.size() == static_cast<size_t>(EaseCurve::Elastic) + 1, "a name for every EaseCurve");

// The warped u. u outside [0, 1] is clamped.
double applyEase(Ease ease, double u);

// "in_out_cubic" <-> Ease. The words are "none" and in_X, out_X, in_out_X for every curve X.
std::optional<Ease> easeFromName(std::string_view name);
std::string easeName(Ease ease);
// All 31 words, "none" first, for messages and suggestions.
const std::array<std::string_view, 31>& easeNames();

}  // namespace fracaleido::timeline
