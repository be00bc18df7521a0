#include "shader/compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <atomic>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include <pwd.h>
#include <unistd.h>

#include "core/errors.h"
#include "core/hash.h"

namespace fracaleido::shader {
namespace {

namespace fs = std::filesystem;

// Bump when anything that changes the produced SPIR-V changes without changing the source
// text, the glslang version or the target (options of GlslangToSpv, message rules, ...).
constexpr int kCacheFormatVersion = 1;
constexpr uint32_t kSpirvMagic = 0x07230203;
constexpr EShLanguage kStage = EShLangCompute;
// Describes setEnvClient/setEnvTarget below; part of the cache key.
constexpr const char* kTargetEnv = "vulkan1.2/spv1.5";

// glslang's process-wide tables (built-in symbols, pool index) must be set up exactly once
// before any TShader exists; the first call is slow (docs/performance.md).
void initializeGlslangOnce() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

std::string glslangVersion() {
  const glslang::Version v = glslang::GetVersion();
  return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.patch) + v.flavor;
}

std::string cacheKeyFor(const std::string& text) {
  std::string keyed = text;
  keyed += '\0';
  keyed += "glslang " + glslangVersion();
  keyed += '\0';
  keyed += kTargetEnv;
  keyed += '\0';
  keyed += "format " + std::to_string(kCacheFormatVersion);
  return toHex(fnv1a64(keyed));
}

// ---- Mapping a glslang message back to the template line -----------------------------

struct SourceLocation {
  std::string file;
  int line = 0;
};

struct Diagnostic {
  SourceLocation loc;   // empty file when glslang gave no location (e.g. link errors)
  std::string message;  // "'x' : undeclared identifier"
};

std::string trim(std::string_view s) {
  const size_t first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const size_t last = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(first, last - first + 1));
}

// Parses "<file>:<line>: <message>", the located form of a glslang message. The file name
// may itself contain ':', so the first ":<digits>: " is taken as the separator.
std::optional<Diagnostic> parseLocated(std::string_view text) {
  for (size_t colon = text.find(':'); colon != std::string_view::npos; colon = text.find(':', colon + 1)) {
    size_t end = colon + 1;
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
    if (end == colon + 1 || text.substr(end, 2) != ": ") continue;
    const int line = std::stoi(std::string(text.substr(colon + 1, end - colon - 1)));
    return Diagnostic{{std::string(text.substr(0, colon)), line}, trim(text.substr(end + 2))};
  }
  return std::nullopt;
}

// The first "ERROR: ..." of a glslang info log. Later errors are usually consequences of the
// first ("compilation terminated"), so only the first is reported.
std::optional<Diagnostic> firstError(const std::string& log) {
  constexpr std::string_view kPrefix = "ERROR: ";
  std::istringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) {
    if (!line.starts_with(kPrefix)) continue;
    const std::string_view rest = std::string_view(line).substr(kPrefix.size());
    if (auto located = parseLocated(rest)) return located;
    return Diagnostic{{}, trim(rest)};  // e.g. a link error, which has no location
  }
  return std::nullopt;
}

// `#line N` or `#line N "file"` -> (N, file or empty). Other lines -> nullopt.
std::optional<std::pair<int, std::optional<std::string>>> parseLineDirective(std::string_view line) {
  const std::string text = trim(line);
  std::istringstream in(text);
  std::string hash, keyword;
  int number = 0;
  if (!(in >> hash)) return std::nullopt;
  if (hash == "#")
    in >> keyword;
  else if (hash.starts_with('#'))
    keyword = hash.substr(1);
  if (keyword != "line" || !(in >> number)) return std::nullopt;
  std::string rest;
  std::getline(in, rest);
  rest = trim(rest);
  if (rest.size() >= 2 && rest.front() == '"' && rest.back() == '"') return {{number, rest.substr(1, rest.size() - 2)}};
  return {{number, std::nullopt}};
}

// Finds the text of the line glslang calls `loc`. `#line N "file"` (GL_GOOGLE_cpp_style_line_
// directive) gives the FOLLOWING line the number N in `file`; lines before any directive
// belong to the top-level source, named `sourceName`.
std::optional<std::string> sourceLineAt(const std::string& text, const std::string& sourceName,
                                        const SourceLocation& loc) {
  std::istringstream lines(text);
  std::string line;
  std::string file = sourceName;
  int number = 1;
  while (std::getline(lines, line)) {
    if (auto directive = parseLineDirective(line)) {
      number = directive->first;
      if (directive->second) file = *directive->second;
      continue;
    }
    if (number == loc.line && file == loc.file) return line;
    ++number;
  }
  return std::nullopt;
}

[[noreturn]] void throwCompileError(const ShaderSource& source, const std::string& log) {
  std::string message =
      "internal error: generated shader '" + source.name + "' does not compile (please report this as a bug):\n";
  const std::optional<Diagnostic> error = firstError(log);
  if (!error) {
    message += trim(log);
  } else if (error->loc.file.empty()) {
    message += error->message;
  } else {
    message += error->loc.file + ":" + std::to_string(error->loc.line) + ": " + error->message;
    if (auto quoted = sourceLineAt(source.text, source.name, error->loc)) message += "\n    " + trim(*quoted);
  }
  throw InternalError(message);
}

// ---- glslang --------------------------------------------------------------------------

std::vector<uint32_t> compileWithGlslang(const ShaderSource& source) {
  initializeGlslangOnce();
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);

  glslang::TShader shader(kStage);
  const char* text = source.text.c_str();
  const int length = static_cast<int>(source.text.size());
  // Naming the string makes messages before the first #line say "march.comp:N".
  const char* name = source.name.c_str();
  shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, kStage, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_2);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_5);
  if (!shader.parse(GetDefaultResources(), 100, false, messages)) throwCompileError(source, shader.getInfoLog());

  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) throwCompileError(source, program.getInfoLog());

  std::vector<uint32_t> spirv;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions options;  // defaults: no debug info, no optimizer (the driver optimises)
  glslang::GlslangToSpv(*program.getIntermediate(kStage), spirv, &logger, &options);
  if (spirv.empty()) throwCompileError(source, "ERROR: SPIR-V generation failed: " + logger.getAllMessages());
  return spirv;
}

// ---- The disk cache (best effort: every error here means "no cache") ------------------

bool looksLikeSpirv(const std::vector<uint32_t>& words) { return !words.empty() && words[0] == kSpirvMagic; }

std::optional<std::vector<uint32_t>> readCached(const fs::path& file) {
  std::error_code ec;
  const uintmax_t size = fs::file_size(file, ec);
  if (ec || size == 0 || size % sizeof(uint32_t) != 0) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::vector<uint32_t> words(static_cast<size_t>(size) / sizeof(uint32_t));
  in.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(size));
  if (!in || !looksLikeSpirv(words)) return std::nullopt;
  return words;
}

// A name no other thread or process picks at the same time, in the cache dir itself so the
// rename below stays on one file system (and is therefore atomic).
fs::path uniqueTempPath(const fs::path& finalPath) {
  static std::atomic<unsigned> counter{0};
  static thread_local std::mt19937_64 random{std::random_device{}()};
  fs::path temp = finalPath;
  temp += ".tmp-" + toHex(random() ^ counter.fetch_add(1));
  return temp;
}

// Readers never see a half-written file: write a temp file, then rename it over the key.
void writeCached(const fs::path& dir, const fs::path& file, const std::vector<uint32_t>& words) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return;
  const fs::path temp = uniqueTempPath(file);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(words.data()),
              static_cast<std::streamsize>(words.size() * sizeof(uint32_t)));
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      return;
    }
  }
  fs::rename(temp, file, ec);
  if (ec) fs::remove(temp, ec);
}

std::optional<fs::path> environmentPath(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return fs::path(value);
}

}  // namespace

fs::path defaultSpirvCacheDir() {
  if (auto dir = environmentPath("FRACALEIDO_CACHE_DIR")) return *dir;
  if (auto xdg = environmentPath("XDG_CACHE_HOME")) return *xdg / "fracaleido" / "spirv";
  if (auto home = environmentPath("HOME")) return *home / ".cache" / "fracaleido" / "spirv";
  // $HOME unset (a stripped-down batch environment): the account's home from the password
  // database is what $HOME would have said.
  if (const passwd* account = getpwuid(getuid()); account != nullptr && account->pw_dir != nullptr)
    return fs::path(account->pw_dir) / ".cache" / "fracaleido" / "spirv";
  return fs::temp_directory_path() / ("fracaleido-spirv-" + std::to_string(getuid()));
}

ShaderCompiler::ShaderCompiler(std::optional<fs::path> cacheDir) : cacheDir_(std::move(cacheDir)) {}

CompiledShader ShaderCompiler::compile(const ShaderSource& source) const {
  CompiledShader result;
  result.cacheKey = cacheKeyFor(source.text);
  std::optional<fs::path> cacheFile;
  if (cacheDir_) cacheFile = *cacheDir_ / (result.cacheKey + ".spv");

  if (cacheFile) {
    if (auto cached = readCached(*cacheFile)) {
      result.spirv = std::move(*cached);
      result.fromCache = true;
      return result;
    }
  }
  // Missing or corrupt (truncated, wrong magic): compile and overwrite.
  result.spirv = compileWithGlslang(source);
  if (cacheFile) writeCached(*cacheDir_, *cacheFile, result.spirv);
  return result;
}

}  // namespace fracaleido::shader
