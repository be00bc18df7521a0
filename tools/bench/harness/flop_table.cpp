#include "flop_table.h"

#include <map>
#include <string>

#include "core/errors.h"

namespace fracaleido::bench {

namespace {
// An application's FLOPs as the generated call runs it: less what its literal parameters fold away.
int executedFlops(const fractal::Operator& op) {
  int flops = op.descriptor->flops.executed;
  for (size_t i = 0; i < op.descriptor->params.size(); ++i)
    if (op.literalParams >> i & 1u) flops -= op.descriptor->params[i].foldedFlops;
  return flops;
}
}  // namespace

double flopsPerDistanceEstimate(const fractal::FractalParams& params) {
  double flops = kFlopsPerEvaluationTail;
  for (int i = 0; i < params.iterations; ++i) {
    flops += kFlopsPerIterationStep;
    for (const fractal::Operator& op : params.operators)
      if (op.iterations.contains(i)) flops += executedFlops(op);
  }
  return flops;
}

namespace {

// The opcodes this walk reads (SPIR-V 1.5 specification, section 3.32).
enum Op : uint32_t {
  kOpName = 5,
  kOpExtInstImport = 11,
  kOpExtInst = 12,
  kOpTypeFloat = 22,
  kOpTypeVector = 23,
  kOpFunction = 54,
  kOpFunctionEnd = 56,
  kOpFAdd = 129,
  kOpFSub = 131,
  kOpFMul = 133,
  kOpFDiv = 136,
  kOpVectorTimesScalar = 142,
  kOpDot = 148,
};
// GLSL.std.450 extended instructions that do arithmetic.
enum Glsl : uint32_t { kSqrt = 31, kInverseSqrt = 32, kFma = 50, kLength = 66, kDistance = 67, kNormalize = 69 };

// Opcodes whose word 1 is a result type and word 2 a result id: enough of them to know the
// type of every value an arithmetic instruction reads.
bool hasResultType(uint32_t op) {
  switch (op) {
    case 43:
    case 44:
    case 55:
    case 57:
    case 59:
    case 61:
    case 65:
    case 79:
    case 80:
    case 81:
    case 127:
    case 169:
    case 245:
    case kOpExtInst:
    case kOpFAdd:
    case kOpFSub:
    case kOpFMul:
    case kOpFDiv:
    case kOpVectorTimesScalar:
    case kOpDot:
      return true;
    default:
      return false;
  }
}

std::string literalString(std::span<const uint32_t> words) {
  std::string s;
  for (uint32_t w : words)
    for (int b = 0; b < 4; ++b) {
      const char c = static_cast<char>((w >> (8 * b)) & 0xffu);
      if (c == '\0') return s;
      s += c;
    }
  return s;
}

}  // namespace

int spirvFunctionFlops(std::span<const uint32_t> spirv, std::string_view name) {
  if (spirv.size() < 5 || spirv[0] != 0x07230203u) throw InternalError("spirvFunctionFlops: not a SPIR-V module");
  std::map<uint32_t, std::string> names;
  std::map<uint32_t, uint32_t> components;  // type id -> component count (floats and float vectors)
  std::map<uint32_t, uint32_t> typeOf;      // value id -> type id
  uint32_t glslSet = 0;
  struct Instruction {
    uint32_t op;
    std::span<const uint32_t> words;
  };
  std::vector<Instruction> instructions;
  for (size_t i = 5; i < spirv.size();) {
    const uint32_t count = spirv[i] >> 16, op = spirv[i] & 0xffffu;
    if (count == 0 || i + count > spirv.size()) throw InternalError("spirvFunctionFlops: truncated instruction");
    const std::span<const uint32_t> w = spirv.subspan(i, count);
    if (op == kOpName && count >= 3) names[w[1]] = literalString(w.subspan(2));
    if (op == kOpExtInstImport && count >= 3 && literalString(w.subspan(2)) == "GLSL.std.450") glslSet = w[1];
    if (op == kOpTypeFloat) components[w[1]] = 1;
    if (op == kOpTypeVector && components.contains(w[2])) components[w[1]] = w[3];
    if (hasResultType(op) && count >= 3) typeOf[w[2]] = w[1];
    instructions.push_back({op, w});
    i += count;
  }
  const auto width = [&](uint32_t typeId) -> int {
    const auto it = components.find(typeId);
    return it == components.end() ? 0 : static_cast<int>(it->second);  // not a float type: no FLOPs
  };
  const auto widthOfValue = [&](uint32_t id) {
    const auto it = typeOf.find(id);
    return it == typeOf.end() ? 0 : width(it->second);
  };
  int flops = -1;
  bool inside = false;
  for (const Instruction& in : instructions) {
    const auto& w = in.words;
    if (in.op == kOpFunction) {
      const auto it = names.find(w[2]);
      inside = it != names.end() && it->second.starts_with(std::string(name) + "(");
      if (inside) flops = 0;
      continue;
    }
    if (in.op == kOpFunctionEnd) {
      if (inside) return flops;
      continue;
    }
    if (!inside) continue;
    switch (in.op) {
      case kOpFAdd:
      case kOpFSub:
      case kOpFMul:
      case kOpFDiv:
      case kOpVectorTimesScalar:
        flops += width(w[1]);
        break;
      case kOpDot:
        flops += 2 * widthOfValue(w[3]) - 1;
        break;
      case kOpExtInst:
        if (w[3] != glslSet) break;
        switch (w[4]) {
          case kSqrt:
          case kInverseSqrt:
            flops += width(w[1]);
            break;
          case kFma:
            flops += 2 * width(w[1]);
            break;
          case kLength:
            flops += 2 * widthOfValue(w[5]);
            break;
          case kDistance:
            flops += 3 * widthOfValue(w[5]);
            break;
          case kNormalize:
            flops += 3 * widthOfValue(w[5]);
            break;
          default:
            break;
        }
        break;
      default:
        break;
    }
  }
  return flops;
}

}  // namespace fracaleido::bench
