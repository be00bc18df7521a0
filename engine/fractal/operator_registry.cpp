// The list of every operator and the generic operations on operator values.
#include <algorithm>
#include <cmath>
#include <string>

#include <glm/gtc/constants.hpp>

#include "core/errors.h"
#include "fractal/operator.h"

namespace fracaleido::fractal {

// Each defined in operators/<name>.cpp.
namespace operators {
extern const OperatorDescriptor kPlaneFold;
extern const OperatorDescriptor kRotation;
extern const OperatorDescriptor kBoxFold;
extern const OperatorDescriptor kSphereFold;
extern const OperatorDescriptor kTranslate;
}  // namespace operators

namespace {
// A new operator is one line here. The order is the order generated shaders include their
// functions in, so appending keeps every existing shader's text (and SPIR-V cache key) as it is.
const OperatorDescriptor* const kDescriptors[] = {&operators::kPlaneFold, &operators::kRotation, &operators::kBoxFold,
                                                  &operators::kSphereFold, &operators::kTranslate};
}  // namespace

std::span<const OperatorDescriptor* const> operatorDescriptors() { return kDescriptors; }

const OperatorDescriptor* findOperator(std::string_view name) {
  for (const OperatorDescriptor* op : kDescriptors)
    if (op->name == name) return op;
  return nullptr;
}

const OperatorDescriptor& operatorNamed(std::string_view name) {
  const OperatorDescriptor* op = findOperator(name);
  if (!op) throw InternalError("unknown operator '" + std::string(name) + "'");
  return *op;
}

std::vector<std::string_view> operatorNames() {
  std::vector<std::string_view> names;
  for (const OperatorDescriptor* op : kDescriptors) names.push_back(op->name);
  return names;
}

int paramIndex(const OperatorDescriptor& op, std::string_view key) {
  for (size_t i = 0; i < op.params.size(); ++i)
    if (op.params[i].key == key) return static_cast<int>(i);
  return -1;
}

static size_t checkedIndex(const OperatorDescriptor& op, std::string_view key) {
  const int index = paramIndex(op, key);
  if (index < 0) throw InternalError(std::string(op.name) + " has no parameter '" + std::string(key) + "'");
  return static_cast<size_t>(index);
}

float Operator::number(std::string_view key) const { return values[checkedIndex(*descriptor, key)].x; }
glm::vec3 Operator::vector(std::string_view key) const { return values[checkedIndex(*descriptor, key)]; }
glm::vec3& Operator::at(std::string_view key) { return values[checkedIndex(*descriptor, key)]; }

Operator makeOperator(const OperatorDescriptor& descriptor, std::initializer_list<ParamValue> values) {
  if (values.size() > descriptor.params.size())
    throw InternalError(std::string(descriptor.name) + " has " + std::to_string(descriptor.params.size()) +
                        " parameters, not " + std::to_string(values.size()));
  Operator op{&descriptor, {}, {}, 0};
  for (size_t i = 0; i < descriptor.params.size(); ++i) op.values[i] = descriptor.params[i].defaultValue;
  size_t i = 0;
  for (const ParamValue& value : values) op.values[i++] = value.value;
  return op;
}

Operator makeOperator(std::string_view name, std::initializer_list<ParamValue> values) {
  return makeOperator(operatorNamed(name), values);
}

PackedOperator pack(const Operator& op) { return op.descriptor->pack(op.values); }

void apply(const Operator& op, glm::vec3& p, float& dr) { op.descriptor->apply(pack(op), p, dr); }

OperatorStack stackOf(std::span<const Operator> operators) {
  OperatorStack stack;
  for (const Operator& op : operators) stack.push_back({op.descriptor, !op.iterations.all(), op.literalParams});
  return stack;
}

glm::mat3 rotationMatrix(glm::vec3 a, float angleDegrees) {
  // Rodrigues' formula, written out so the convention is visible: R = cI + s[a]x + (1-c) a a^T.
  const float angle = angleDegrees * glm::pi<float>() / 180.0f;
  const float c = std::cos(angle), s = std::sin(angle), k = 1.0f - c;
  // glm is column-major: m[column][row].
  glm::mat3 m;
  m[0] = {c + k * a.x * a.x, k * a.x * a.y + s * a.z, k * a.x * a.z - s * a.y};
  m[1] = {k * a.x * a.y - s * a.z, c + k * a.y * a.y, k * a.y * a.z + s * a.x};
  m[2] = {k * a.x * a.z + s * a.y, k * a.y * a.z - s * a.x, c + k * a.z * a.z};
  return m;
}

}  // namespace fracaleido::fractal
