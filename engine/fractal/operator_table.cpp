#include "fractal/operator_table.h"

#include <cstdio>

#include "fractal/operator.h"

namespace fracaleido::fractal {
namespace {

std::string number(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(v));
  return text;
}

std::string typeOf(const ParamSpec& p) {
  switch (p.kind) {
    case ParamKind::Number:
      return "number";
    case ParamKind::Angle:
      return "angle (degrees)";
    case ParamKind::Vector:
      return "vector";
    case ParamKind::Direction:
      return "direction";
  }
  return "";
}

std::string defaultOf(const ParamSpec& p) {
  if (p.required) return "— (required)";
  const glm::vec3 v = p.defaultValue;
  if (p.kind == ParamKind::Vector || p.kind == ParamKind::Direction)
    return "`[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]`";
  return "`" + number(v.x) + "`";
}

std::string rangeOf(const OperatorDescriptor& op, const ParamSpec& p) {
  std::string range;
  switch (p.kind) {
    case ParamKind::Direction:
      range = "non-zero";
      break;
    case ParamKind::Vector:
      range = "any";
      break;
    case ParamKind::Number:
    case ParamKind::Angle:
      switch (p.range.kind) {
        case NumberRange::Kind::Any:
          range = "any";
          break;
        case NumberRange::Kind::Greater:
          range = "> " + number(p.range.low);
          break;
        case NumberRange::Kind::AtLeast:
          range = "≥ " + number(p.range.low);
          break;
        case NumberRange::Kind::Between:
          range = number(p.range.low) + " to " + number(p.range.high);
          break;
      }
  }
  if (!p.atMost.empty()) range += ", ≤ `" + std::string(p.atMost) + "`";
  for (const ParamSpec& other : op.params)
    if (other.atMost == p.key) range += ", ≥ `" + std::string(other.key) + "`";
  return range;
}

}  // namespace

std::string operatorTableMarkdown() {
  std::string table = "| Operator | Parameter | Type | Default | Range | Meaning |\n|---|---|---|---|---|---|\n";
  for (const OperatorDescriptor* op : operatorDescriptors()) {
    bool first = true;
    for (const ParamSpec& p : op->params) {
      table += "|" + (first ? " `" + std::string(op->name) + "`" : std::string()) + " | `" + std::string(p.key) +
               "` | " + typeOf(p) + " | " + defaultOf(p) + " | " + rangeOf(*op, p) + " | " + std::string(p.meaning) +
               " |\n";
      first = false;
    }
  }
  return table;
}

}  // namespace fracaleido::fractal
