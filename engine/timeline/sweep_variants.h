#pragma once
// The variants of a sweep (docs/sweeps.md), as numbers and as the text each value is written
// with: into the timeline (a YAML flow value for the override), into manifest.csv and
// manifest.json, onto the contact sheet. Pure and deterministic: the same sweep file gives the
// same variants with any compiler and standard library.
#include <string>
#include <vector>

#include "timeline/sweep_file.h"

namespace fracaleido::timeline {

struct SweepVariant {
  int index = 0;                   // 0-based, in the order below
  std::vector<SweepValue> values;  // one per axis, in the axes' order
};

// The values product and zip take from an axis: its `values`, or its range's `steps` values.
// Every value is rounded to single precision, which is what the timeline holds (so `eval` of
// a variant prints the same numbers as the manifest).
std::vector<SweepValue> axisValues(const SweepAxis& axis);

// product: every combination, nested loops in the order the axes are listed (the last axis
// varies fastest). zip: the i-th value of every axis. random: `count` draws; per variant, per
// axis in order, one uniform number u in [0, 1) from std::mt19937_64 seeded with `seed` (the
// top 53 bits of one output, times 2^-53); a range takes from + u (to - from) (each component
// with the same u; log: true interpolates log(value)), a values list takes value
// floor(u * count).
std::vector<SweepVariant> sweepVariants(const SweepFile& sweep);

// "2.1", or "[1, 0, 0]" for a vector: a YAML flow value, the shortest text that reads back as
// the same single-precision number.
std::string sweepValueYaml(const SweepValue& value);
// "2.1", or "1 0 0" for a vector (one CSV cell).
std::string sweepValueCsv(const SweepValue& value);
// "2.1", or "[1, 0, 0]": a JSON number or array.
std::string sweepValueJson(const SweepValue& value);

}  // namespace fracaleido::timeline
