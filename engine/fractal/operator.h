#pragma once
// A KIFS operator is described once, by an OperatorDescriptor: its timeline name, its typed
// parameters, how they are packed for the GPU, its CPU function (the twin of
// shaders/fractal/<name>.glsl), what it may do to |p| (for the bounding sphere) and its FLOPs.
// The parser, `evaluate`, `eval`'s JSON, the renderer, the bounding sphere, the bench and the
// documentation's operator table all read the descriptors; none of them names an operator.
// Adding an operator: docs/extending.md.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace fracaleido::fractal {

// How a parameter is written and interpolated. A Direction is a vector normalised on load and
// interpolated on the unit sphere; an Angle is a number in degrees, interpolated as written.
enum class ParamKind { Number, Angle, Vector, Direction };

// The values a Number or Angle may take; out of range is an error, never a clamp.
struct NumberRange {
  enum class Kind { Any, Greater, AtLeast, Between };
  Kind kind = Kind::Any;
  float low = 0;
  float high = 0;
};

struct ParamSpec {
  std::string_view key;  // the timeline key, e.g. "min_radius2"
  ParamKind kind;
  bool required;           // the timeline must write it; else defaultValue
  glm::vec3 defaultValue;  // a number in x; for a required parameter, what a warm-up frame uses
  NumberRange range = {};  // numbers only; vectors are unconstrained, directions non-zero
  // Another Number of the same operator this one may not exceed ("" for none), checked at
  // load for constant values and at every evaluated time for tracks.
  std::string_view atMost = {};
  std::string_view meaning = {};  // one sentence for docs/timeline-format.md
  // For a parameter that most timelines leave at its default and that costs the shader time
  // to read: the packed component that holds it (slot * 4 + component; -1: none). Where the
  // timeline leaves it unwritten (and so unanimated), the generated call passes its default
  // there as a literal, which the compiler folds away (a read of the uniform block kept a
  // register busy all through the DE loop).
  int packedAt = -1;
  int foldedFlops = 0;  // with packedAt: the FLOPs of OperatorFlops that fold away with the literal
};

// The most parameters one operator has, and each operator's share of the uniform block: the
// GLSL function receives kOperatorSlots vec4s (shaders/shared/frame_abi.h, FRAC_OPERATOR_SLOTS).
inline constexpr int kMaxOperatorParams = 4;
inline constexpr int kOperatorSlots = 3;
using OperatorValues = std::array<glm::vec3, kMaxOperatorParams>;  // in ParamSpec order; numbers in x
using PackedOperator = std::array<glm::vec4, kOperatorSlots>;

// What an operator may do to a point far from the origin, which the bounding sphere's proof
// needs (boundingRadius): wherever |p| >= radius, |op(p)| >= |p| - shrink and dr is unchanged.
struct NormBound {
  float shrink = 0;  // how much closer to the origin it can bring p
  float radius = 0;  // where the promise starts (0: everywhere)
};

// FLOPs of the GLSL function, counted from shaders/fractal/<name>.glsl (an FMA counts 2, a dot
// product of n components 2n-1, sqrt and division 1, compares/min/max/clamp/abs/selects 0);
// tests/bench hold them to the compiled SPIR-V.
struct OperatorFlops {
  int executed;  // the longest path (every arm of an `if` runs on lavapipe anyway)
  int allArms;   // every branch arm added up: what a walk over its SPIR-V counts
};

struct OperatorDescriptor {
  std::string_view name;  // timeline key, GLSL function and shaders/fractal/<name>.glsl
  std::span<const ParamSpec> params;
  // The parameters as the GLSL function reads them (its d0, d1, d2).
  PackedOperator (*pack)(const OperatorValues& values);
  // The CPU twin of the GLSL function: reads the same packed slots, transforms p and dr.
  void (*apply)(const PackedOperator& slots, glm::vec3& p, float& dr);
  // nullopt where no bound is known: the march then has no bounding sphere.
  std::optional<NormBound> (*bound)(const OperatorValues& values);
  OperatorFlops flops;
};

// Every operator, in a fixed order (the order generated shaders include their functions in).
std::span<const OperatorDescriptor* const> operatorDescriptors();
const OperatorDescriptor* findOperator(std::string_view name);   // nullptr if unknown
const OperatorDescriptor& operatorNamed(std::string_view name);  // InternalError if unknown
std::vector<std::string_view> operatorNames();
// The index of a parameter in the descriptor's list, -1 if it has none of that key.
int paramIndex(const OperatorDescriptor& op, std::string_view key);

// The iterations of the estimator an operator applies in, 0-based and inclusive (the rest of
// the iteration, scale, offset and dr, runs in every one): all of them unless the timeline
// says `iterations: [first, last]`, as Mandelbulber2's hybrid slots start and stop.
inline constexpr int kLastIteration = std::numeric_limits<int>::max();
struct IterationRange {
  int first = 0;
  int last = kLastIteration;

  bool all() const { return first == 0 && last == kLastIteration; }
  bool contains(int iteration) const { return iteration >= first && iteration <= last; }
  bool operator==(const IterationRange&) const = default;
};

// One operator of a stack as a shader is generated for it: which one, and whether it applies
// in some iterations only (the shader then tests each iteration against its range, which the
// uniform block holds: a new range needs no new shader, a range where there was none does).
struct StackEntry {
  StackEntry(const OperatorDescriptor* op, bool inSomeIterations = false,  // NOLINT(google-explicit-constructor)
             uint32_t literals = 0)
      : descriptor(op), ranged(inSomeIterations), literalParams(literals) {}

  const OperatorDescriptor* descriptor = nullptr;
  bool ranged = false;
  uint32_t literalParams = 0;  // bit i: parameter i (one with a packedAt) is passed as its default, a literal

  const OperatorDescriptor* operator->() const { return descriptor; }
  operator const OperatorDescriptor*() const { return descriptor; }  // NOLINT(google-explicit-constructor)
  bool operator==(const StackEntry&) const = default;
};

// Which operators, in order: what a shader is generated for.
using OperatorStack = std::vector<StackEntry>;
using OperatorStackView = std::span<const StackEntry>;

// A number or a vector, so that an operator's values can be listed as {normal} or {0.25f, 1.0f}.
struct ParamValue {
  ParamValue(float number) : value(number, 0, 0) {}  // NOLINT(google-explicit-constructor)
  ParamValue(glm::vec3 vector) : value(vector) {}    // NOLINT(google-explicit-constructor)
  glm::vec3 value;
};

// One operator with plain values: what a frame evaluates to.
struct Operator {
  const OperatorDescriptor* descriptor = nullptr;
  OperatorValues values{};
  IterationRange iterations{};
  uint32_t literalParams = 0;  // as StackEntry's: which parameters the timeline left at their defaults

  std::string_view name() const { return descriptor->name; }
  float number(std::string_view key) const;      // InternalError for an unknown key
  glm::vec3 vector(std::string_view key) const;  // InternalError for an unknown key
  glm::vec3& at(std::string_view key);           // to change one value (tests)
};

// The operator with its parameters' values in ParamSpec order; the ones not given take their
// defaults. Directions are taken as given (the caller normalises).
Operator makeOperator(const OperatorDescriptor& descriptor, std::initializer_list<ParamValue> values = {});
Operator makeOperator(std::string_view name, std::initializer_list<ParamValue> values = {});

PackedOperator pack(const Operator& op);
// The CPU reference: packs and applies (DistanceEstimator packs once instead).
void apply(const Operator& op, glm::vec3& p, float& dr);

OperatorStack stackOf(std::span<const Operator> operators);

// Rotation by angleDegrees counter-clockwise about the unit axis: 90 degrees about +z maps +x
// to +y.
glm::mat3 rotationMatrix(glm::vec3 unitAxis, float angleDegrees);

}  // namespace fracaleido::fractal
