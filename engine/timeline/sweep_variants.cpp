#include "timeline/sweep_variants.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "timeline/text.h"

namespace fracaleido::timeline {
namespace {

// What the timeline will hold: a float (and never -0, which would print as "-0").
double toStored(double value) { return static_cast<double>(static_cast<float>(value)) + 0.0; }

SweepValue stored(SweepValue value) {
  for (double& v : value) v = toStored(v);
  return value;
}

// The point a fraction u (0..1) of the way along the range, each component alike.
SweepValue alongRange(const SweepRange& range, double u) {
  SweepValue value(range.from.size());
  for (size_t c = 0; c < value.size(); ++c) {
    const double from = range.from[c], to = range.to[c];
    value[c] = range.log ? std::exp(std::log(from) + (std::log(to) - std::log(from)) * u) : from + (to - from) * u;
  }
  return stored(std::move(value));
}

// u in [0, 1) from one 64-bit output: its top 53 bits, exactly representable in a double.
// std::uniform_real_distribution is not used: its algorithm differs between standard libraries.
double unitInterval(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1p-53; }

std::string joined(const SweepValue& value, const std::string& separator) {
  std::string text;
  for (size_t c = 0; c < value.size(); ++c)
    text += (c ? separator : "") + detail::formatNumber(static_cast<float>(value[c]));
  return text;
}

}  // namespace

std::vector<SweepValue> axisValues(const SweepAxis& axis) {
  std::vector<SweepValue> values;
  if (!axis.range) {
    for (const SweepValue& value : axis.values) values.push_back(stored(value));
    return values;
  }
  const SweepRange& range = *axis.range;
  for (int i = 0; i < range.steps; ++i) {
    // The ends exactly as written, whatever the log/exp round trip does to them.
    if (i == 0)
      values.push_back(stored(range.from));
    else if (i == range.steps - 1)
      values.push_back(stored(range.to));
    else
      values.push_back(alongRange(range, static_cast<double>(i) / (range.steps - 1)));
  }
  return values;
}

std::vector<SweepVariant> sweepVariants(const SweepFile& sweep) {
  std::vector<SweepVariant> variants;
  if (sweep.mode == SweepMode::Random) {
    std::mt19937_64 engine(sweep.seed);
    for (int i = 0; i < sweep.count; ++i) {
      SweepVariant variant{i, {}};
      for (const SweepAxis& axis : sweep.axes) {
        const double u = unitInterval(engine);
        if (axis.range) {
          variant.values.push_back(alongRange(*axis.range, u));
        } else {
          const size_t n = axis.values.size();
          variant.values.push_back(
              stored(axis.values[std::min(n - 1, static_cast<size_t>(u * static_cast<double>(n)))]));
        }
      }
      variants.push_back(std::move(variant));
    }
    return variants;
  }
  std::vector<std::vector<SweepValue>> values;
  for (const SweepAxis& axis : sweep.axes) values.push_back(axisValues(axis));
  if (sweep.mode == SweepMode::Zip) {
    for (size_t i = 0; i < values.front().size(); ++i) {
      SweepVariant variant{static_cast<int>(i), {}};
      for (const auto& axis : values) variant.values.push_back(axis[i]);
      variants.push_back(std::move(variant));
    }
    return variants;
  }
  // Product: an odometer over the axes, the last digit turning fastest.
  std::vector<size_t> digit(values.size(), 0);
  for (int index = 0;; ++index) {
    SweepVariant variant{index, {}};
    for (size_t a = 0; a < values.size(); ++a) variant.values.push_back(values[a][digit[a]]);
    variants.push_back(std::move(variant));
    size_t a = values.size();
    while (a > 0 && ++digit[a - 1] == values[a - 1].size()) digit[--a] = 0;
    if (a == 0) return variants;
  }
}

std::string sweepValueYaml(const SweepValue& value) {
  return value.size() == 1 ? joined(value, "") : "[" + joined(value, ", ") + "]";
}

std::string sweepValueCsv(const SweepValue& value) { return joined(value, " "); }

std::string sweepValueJson(const SweepValue& value) { return sweepValueYaml(value); }

}  // namespace fracaleido::timeline
