#include "shader/codegen.h"

#include <algorithm>
#include <array>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "embedded_shaders.h"

namespace fracaleido::shader {
namespace {

constexpr std::string_view kIncludeDirective = "//@include";
constexpr std::string_view kInjectDirective = "//@inject";
constexpr std::string_view kLineExtension = "#extension GL_GOOGLE_cpp_style_line_directive";
constexpr int kMaxIncludeDepth = 8;

std::string_view trim(std::string_view s) {
  const size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const size_t last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::string lineDirective(int line, std::string_view file) {
  return "#line " + std::to_string(line) + " \"" + std::string(file) + "\"\n";
}

// Expands one file's text into `out`. `fileName` is what #line directives call it.
class Expander {
 public:
  Expander(std::string rootName, std::span<const Injection> injections)
      : rootName_(std::move(rootName)), injections_(injections) {}

  void expand(std::string_view text, std::string_view fileName, int depth, std::string& out) {
    if (depth > kMaxIncludeDepth)
      throw InternalError("shader template '" + rootName_ + "': includes nested deeper than " +
                          std::to_string(kMaxIncludeDepth) + " (a cycle?) at '" + std::string(fileName) + "'");
    std::istringstream lines{std::string(text)};
    std::string line;
    int lineNumber = 0;
    while (std::getline(lines, line)) {
      ++lineNumber;
      const std::string_view directive = trim(line);
      if (directive.starts_with(kIncludeDirective)) {
        const std::string name = quotedName(directive.substr(kIncludeDirective.size()), fileName, lineNumber);
        const auto included = embedded::shaderFile(name);
        if (!included)
          throw InternalError("shader template '" + std::string(fileName) + "' line " + std::to_string(lineNumber) +
                              ": includes unknown file '" + name + "'");
        out += lineDirective(1, name);
        expand(*included, name, depth + 1, out);
        out += lineDirective(lineNumber + 1, fileName);
      } else if (directive.starts_with(kInjectDirective)) {
        const std::string name{trim(directive.substr(kInjectDirective.size()))};
        const Injection* injection = find(name);
        if (!injection)
          throw InternalError("shader template '" + std::string(fileName) + "' line " + std::to_string(lineNumber) +
                              ": nothing to inject for '" + name + "'");
        used_.insert(name);
        const std::string generatedName = "generated " + name;
        out += lineDirective(1, generatedName);
        expand(injection->code, generatedName, depth + 1, out);
        out += lineDirective(lineNumber + 1, fileName);
      } else if (directive.starts_with("//@")) {
        throw InternalError("shader template '" + std::string(fileName) + "' line " + std::to_string(lineNumber) +
                            ": unknown directive '" + std::string(directive) + "'");
      } else {
        out += line;
        out += '\n';
        // Name the root file as soon as #line may carry a file name.
        if (directive.starts_with(kLineExtension)) out += lineDirective(lineNumber + 1, fileName);
      }
    }
  }

  void checkAllInjectionsUsed() const {
    for (const Injection& injection : injections_)
      if (!used_.contains(injection.name))
        throw InternalError("shader template '" + rootName_ + "' has no '//@inject " + injection.name + "' marker");
  }

 private:
  std::string quotedName(std::string_view rest, std::string_view fileName, int lineNumber) const {
    const std::string_view quoted = trim(rest);
    if (quoted.size() < 2 || quoted.front() != '"' || quoted.back() != '"')
      throw InternalError("shader template '" + std::string(fileName) + "' line " + std::to_string(lineNumber) +
                          ": expected //@include \"file\"");
    return std::string(quoted.substr(1, quoted.size() - 2));
  }

  const Injection* find(const std::string& name) const {
    for (const Injection& injection : injections_)
      if (injection.name == name) return &injection;
    return nullptr;
  }

  std::string rootName_;
  std::span<const Injection> injections_;
  std::set<std::string> used_;
};

// The GLSL function of each distinct operator in the stack, in a fixed order.
std::string operatorFunctions(fractal::OperatorStackView stack) {
  std::string code;
  for (const fractal::OperatorDescriptor* op : fractal::operatorDescriptors())
    if (std::ranges::any_of(stack, [&](const fractal::StackEntry& entry) { return entry.descriptor == op; }))
      code += "//@include \"fractal/" + std::string(op->name) + ".glsl\"\n";
  return code;
}

std::vector<Injection> operatorInjections(fractal::OperatorStackView stack) {
  return {{"OPERATOR_FUNCTIONS", operatorFunctions(stack)},
          {"OPERATOR_CALLS", operatorCalls(stack)},
          {"DISTANCE_CHAINS", distanceChains()}};
}

// "A", "B", ...: the suffix of chain k's variables.
std::string chainName(int k) { return std::string(1, static_cast<char>('A' + k)); }

// One statement per chain, `pattern` with every '#' replaced by the chain's name.
std::string perChain(int chains, std::string_view pattern, std::string_view indent = "  ") {
  std::string code;
  for (int k = 0; k < chains; ++k) {
    std::string line(pattern);
    for (size_t at = line.find('#'); at != std::string::npos; at = line.find('#', at))
      line.replace(at, 1, chainName(k));
    code += std::string(indent) + line + "\n";
  }
  return code;
}

// "vec3 pA, vec3 pB": the chains' names after `prefix`, each with `type`.
std::string chainList(int chains, std::string_view type, std::string_view prefix) {
  std::string list;
  for (int k = 0; k < chains; ++k)
    list += (k ? ", " : "") + std::string(type) + (type.empty() ? "" : " ") + std::string(prefix) + chainName(k);
  return list;
}

// length(p#) / abs(dr#) of chains first..first+count-1, as one vector.
std::string chainDistances(int first, int count) {
  std::string list;
  for (int k = first; k < first + count; ++k)
    list += std::string(k > first ? ", " : "") + "length(p" + chainName(k) + ") / abs(dr" + chainName(k) + ")";
  return "vec" + std::to_string(count) + "(" + list + ")";
}

// distanceEstimate at `chains` points in one loop of distanceEstimateStep, chain by chain.
std::string distanceEstimateChains(int chains, std::string_view name) {
  const bool eight = chains == 8;
  const std::string result = eight ? "vec4" : "vec" + std::to_string(chains);
  std::string code = result + " " + std::string(name) + "(" + chainList(chains, "vec3", "p") +
                     (eight ? ", out vec4 second" : "") + ") {\n";
  code += "  bool atPosition = u.flags.x != 0;\n";
  code += perChain(chains, "vec3 offset# = atPosition ? p# : u.fractal.xyz;");
  code += "  float scale = u.fractal.w;\n  float absScale = abs(scale);\n";
  code += perChain(chains, "float dr# = 1.0;");
  code += "  int i = 0;\n  do {\n";
  code += perChain(chains, "distanceEstimateStep(p#, dr#, offset#, scale, absScale, i);", "    ");
  code += "  } while (++i < u.sizes.w);\n";
  if (eight) code += "  second = " + chainDistances(4, 4) + ";\n";
  code += "  return " + chainDistances(0, eight ? 4 : chains) + ";\n}\n\n";
  return code;
}

// orbitTrapWeights at `chains` points in one loop of orbitTrapStep, chain by chain.
std::string orbitTrapChains(int chains, std::string_view name) {
  std::string code = "void " + std::string(name) + "(" + chainList(chains, "vec3", "hit") + ", " +
                     chainList(chains, "out vec3", "weights") + ") {\n";
  code += perChain(chains, "vec3 p# = orbitTrapStart(hit#);");
  code += perChain(chains, "float dr# = 1.0;");
  code += "  int i = 0;\n  do {\n";
  code += perChain(chains, "orbitTrapStep(p#, dr#, i);", "    ");
  code += "  } while (++i < 8);\n";
  code += perChain(chains, "weights# = orbitTrapWeightsOf(hit#, p#);");
  return code + "}\n\n";
}

}  // namespace

std::string distanceChains() {
  return distanceEstimateChains(2, "distanceEstimatePair") + distanceEstimateChains(4, "distanceEstimateQuad") +
         distanceEstimateChains(8, "distanceEstimateOct") + orbitTrapChains(2, "orbitTrapWeightsPair") +
         orbitTrapChains(4, "orbitTrapWeightsQuad");
}

namespace {
// Operator `index`'s packed slot `slot` as the generated call passes it: the uniform block's
// vec4, or with the components of the entry's literal parameters written as their defaults.
std::string slotArgument(const fractal::StackEntry& entry, size_t index, size_t slot) {
  const std::string data = "u.operatorData[" + std::to_string(index * fractal::kOperatorSlots + slot) + "]";
  std::array<bool, 4> literal{};
  const fractal::OperatorDescriptor& op = *entry.descriptor;
  for (size_t i = 0; i < op.params.size(); ++i) {
    const int at = op.params[i].packedAt;
    if ((entry.literalParams >> i & 1u) && at >= 0 && static_cast<size_t>(at) / 4 == slot)
      literal[static_cast<size_t>(at) % 4] = true;
  }
  if (std::ranges::none_of(literal, [](bool b) { return b; })) return data;
  fractal::OperatorValues defaults{};
  for (size_t i = 0; i < op.params.size(); ++i) defaults[i] = op.params[i].defaultValue;
  const glm::vec4 packed = op.pack(defaults)[slot];
  std::string code = "vec4(";
  for (size_t c = 0; c < 4; ++c) {
    std::ostringstream value;
    value.precision(9);
    value << std::showpoint << packed[static_cast<glm::length_t>(c)];
    code += (c ? ", " : "") + (literal[c] ? value.str() : data + "." + "xyzw"[c]);
  }
  return code + ")";
}
}  // namespace

std::string operatorCalls(fractal::OperatorStackView stack) {
  if (stack.empty()) return "// (no operators)\n";
  std::string code;
  for (size_t i = 0; i < stack.size(); ++i) {
    const std::string range = "u.operatorIterations[" + std::to_string(i) + "]";
    if (stack[i].ranged) code += "if (i >= " + range + ".x && i <= " + range + ".y) ";
    code += std::string(stack[i]->name) + "(p, dr";
    for (size_t k = 0; k < fractal::kOperatorSlots; ++k) code += ", " + slotArgument(stack[i], i, k);
    code += ");\n";
  }
  return code;
}

ShaderSource expandTemplate(const std::string& templateName, std::span<const Injection> injections) {
  const auto text = embedded::shaderFile(templateName);
  if (!text) throw InternalError("unknown shader template '" + templateName + "'");
  Expander expander(templateName, injections);
  ShaderSource source{templateName, {}, {}};
  expander.expand(*text, templateName, 0, source.text);
  expander.checkAllInjectionsUsed();
  return source;
}

namespace {
// A frame pass's template: its bindings injected (BINDINGS) and carried.
ShaderSource expandPass(const std::string& templateName, std::vector<Injection> injections, PassBindings bindings) {
  injections.push_back({"BINDINGS", bindingDeclarations(bindings)});
  ShaderSource source = expandTemplate(templateName, injections);
  source.bindings = std::move(bindings);
  return source;
}

// The injections of a template that marches FRAC_MARCH_RAYS rays per invocation, for the stack.
std::vector<Injection> raysInjections(const std::string& templateName, fractal::OperatorStackView stack,
                                      int raysPerInvocation, std::vector<Injection> more = {}) {
  if (raysPerInvocation != 2 && raysPerInvocation != 4 && raysPerInvocation != 8)
    throw InternalError(templateName + ": " + std::to_string(raysPerInvocation) + " rays per invocation (2, 4 or 8)");
  std::vector<Injection> injections = operatorInjections(stack);
  injections.push_back({"MARCH_RAYS", "#define FRAC_MARCH_RAYS " + std::to_string(raysPerInvocation) + "\n"});
  injections.insert(injections.end(), more.begin(), more.end());
  return injections;
}
}  // namespace

ShaderSource generateMarchShader(fractal::OperatorStackView stack, const MarchShaderChoices& choices) {
  const MarchPart part = choices.part;
  if (part != MarchPart::Whole && choices.raysPerInvocation != 8)
    throw InternalError("march.comp: in parts only with eight rays per invocation, not " +
                        std::to_string(choices.raysPerInvocation));
  const int phase = part == MarchPart::Whole ? 0 : part == MarchPart::First ? 1 : 2;
  const bool early = choices.endRowsEarly && part == MarchPart::First;
  const auto flag = [](const char* name, bool on) { return std::string("#define ") + name + (on ? " 1\n" : " 0\n"); };
  return expandPass("march.comp",
                    raysInjections("march.comp", stack, choices.raysPerInvocation,
                                   {{"MARCH_PHASE", "#define FRAC_MARCH_PHASE " + std::to_string(phase) + "\n"},
                                    {"MARCH_EARLY", flag("FRAC_MARCH_EARLY", early)},
                                    {"SUBGROUP_APPEND", flag("FRAC_SUBGROUP_APPEND", choices.subgroupAppends)},
                                    {"STEPS_AOV", flag("FRAC_STEPS_AOV", choices.stepsAov)},
                                    {"GLOW", flag("FRAC_GLOW", choices.glow)}}),
                    marchBindings(part != MarchPart::Whole, choices.glow));
}

ShaderSource generateDeThroughputShader(fractal::OperatorStackView stack, int raysPerInvocation) {
  return expandTemplate("de_throughput.comp", raysInjections("de_throughput.comp", stack, raysPerInvocation));
}

ShaderSource generateSurfaceShader(fractal::OperatorStackView stack, int chains, int coloringFlag, bool deAo) {
  if (chains != 2 && chains != 4 && chains != 8)
    throw InternalError("surface.comp: " + std::to_string(chains) + " DE chains for the normals (2, 4 or 8)");
  if (coloringFlag < FRAC_COLORING_SOLID || coloringFlag > FRAC_COLORING_POINT_TRAP)
    throw InternalError("surface.comp: colouring " + std::to_string(coloringFlag));
  std::vector<Injection> injections = operatorInjections(stack);
  injections.push_back({"SURFACE_CHAINS", "#define FRAC_SURFACE_CHAINS " + std::to_string(chains) + "\n"});
  injections.push_back({"SURFACE_MODES", "#define FRAC_SURFACE_COLORING " + std::to_string(coloringFlag) +
                                             "\n#define FRAC_SURFACE_DE_AO " + (deAo ? "1" : "0") + "\n"});
  return expandPass("surface.comp", std::move(injections), surfaceBindings());
}

ShaderSource generateShadowShader(fractal::OperatorStackView stack, int raysPerInvocation) {
  if (raysPerInvocation != 2 && raysPerInvocation != 4)
    throw InternalError("shadow.comp: " + std::to_string(raysPerInvocation) + " rays an invocation (2 or 4)");
  std::vector<Injection> injections = operatorInjections(stack);
  injections.push_back({"SHADOW_RAYS", "#define FRAC_SHADOW_RAYS " + std::to_string(raysPerInvocation) + "\n"});
  return expandPass("shadow.comp", std::move(injections), shadowBindings());
}

ShaderSource generateMarchConeShader(fractal::OperatorStackView stack, bool stepsAov, int chains, bool glow) {
  if (chains != 2 && chains != 8)
    throw InternalError("march_cone.comp: " + std::to_string(chains) + " cones per invocation (2 or 8)");
  std::vector<Injection> injections = operatorInjections(stack);
  injections.push_back({"CONE_CHAINS", "#define FRAC_CONE_CHAINS " + std::to_string(chains) + "\n"});
  injections.push_back({"STEPS_AOV", std::string("#define FRAC_STEPS_AOV ") + (stepsAov ? "1" : "0") + "\n"});
  injections.push_back({"GLOW", std::string("#define FRAC_GLOW ") + (glow ? "1" : "0") + "\n"});
  return expandPass("march_cone.comp", std::move(injections), coneBindings());
}

ShaderSource generateShadeShader(bool aovOutputs) {
  return expandPass("shade.comp",
                    {{"AOV_OUTPUTS", std::string("#define FRAC_AOV_OUTPUTS ") + (aovOutputs ? "1" : "0") + "\n"}},
                    shadeBindings(aovOutputs));
}

ShaderSource generateHbaoShader() { return expandPass("hbao.comp", {}, hbaoBindings()); }

ShaderSource generateAoBlurShader() { return expandPass("ao_blur.comp", {}, aoBlurBindings()); }

ShaderSource generateDistanceProbeShader(fractal::OperatorStackView stack) {
  return expandTemplate("distance_probe.comp", operatorInjections(stack));
}

ShaderSource generateDistanceGridShader(fractal::OperatorStackView stack) {
  return expandTemplate("de_grid.comp", operatorInjections(stack));
}

}  // namespace fracaleido::shader
