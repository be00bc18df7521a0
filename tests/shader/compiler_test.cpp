// ShaderCompiler: glslang at run time and the on-disk SPIR-V cache. Hand-written GLSL keeps
// these tests independent of the generator (codegen_test.cpp covers generated sources).
#include "shader/compiler.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <thread>

#include "core/errors.h"

namespace fracaleido::shader {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kSpirvMagic = 0x07230203;

ShaderSource validShader(float value = 1.0f) {
  return {"probe.comp",
          "#version 450\n"
          "#extension GL_GOOGLE_cpp_style_line_directive : require\n"
          "layout(local_size_x = 8, local_size_y = 8) in;\n"
          "layout(std430, binding = 0) buffer Out { float values[]; };\n"
          "void main() { values[gl_GlobalInvocationID.x] = " +
              std::to_string(value) + "; }\n",
          {}};
}

// The error sits in an "included" file whose lines are numbered by a #line directive.
ShaderSource brokenShader() {
  return {"broken.comp",
          "#version 450\n"
          "#extension GL_GOOGLE_cpp_style_line_directive : require\n"
          "layout(local_size_x = 8, local_size_y = 8) in;\n"
          "#line 1 \"fractal/broken.glsl\"\n"
          "float helper(float x) {\n"
          "  return x * undefinedThing;\n"
          "}\n"
          "#line 20 \"broken.comp\"\n"
          "void main() { helper(1.0); }\n",
          {}};
}

std::vector<char> readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
}

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) files.push_back(entry.path().filename());
  return files;
}

class CompilerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("fracaleido-compiler-test-" + std::to_string(random()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path cacheDir() const { return dir_ / "spirv"; }

  fs::path dir_;
};

TEST_F(CompilerTest, ValidComputeShaderCompilesToSpirv) {
  const CompiledShader shader = ShaderCompiler(std::nullopt).compile(validShader());
  ASSERT_GT(shader.spirv.size(), 5u);  // the SPIR-V header alone is 5 words
  EXPECT_EQ(shader.spirv[0], kSpirvMagic);
  EXPECT_EQ(shader.spirv[1], 0x00010500u) << "SPIR-V 1.5 was asked for";
  EXPECT_FALSE(shader.fromCache);
  EXPECT_EQ(shader.cacheKey.size(), 16u);
  EXPECT_EQ(shader.cacheKey.find_first_not_of("0123456789abcdef"), std::string::npos);
}

TEST_F(CompilerTest, SecondCompileComesFromCacheWithIdenticalWords) {
  const ShaderCompiler compiler(cacheDir());
  const CompiledShader first = compiler.compile(validShader());
  EXPECT_FALSE(first.fromCache);
  EXPECT_TRUE(fs::exists(cacheDir() / (first.cacheKey + ".spv")));

  const CompiledShader second = ShaderCompiler(cacheDir()).compile(validShader());
  EXPECT_TRUE(second.fromCache);
  EXPECT_EQ(second.cacheKey, first.cacheKey);
  EXPECT_EQ(second.spirv, first.spirv);
}

TEST_F(CompilerTest, CacheLeavesOnlyTheKeyedFile) {
  const CompiledShader shader = ShaderCompiler(cacheDir()).compile(validShader());
  EXPECT_EQ(filesIn(cacheDir()), std::vector<fs::path>{shader.cacheKey + ".spv"}) << "no temp files left";
  const std::vector<char> bytes = readBytes(cacheDir() / (shader.cacheKey + ".spv"));
  EXPECT_EQ(bytes.size(), shader.spirv.size() * sizeof(uint32_t));
}

TEST_F(CompilerTest, DifferentSourceGivesDifferentKey) {
  const ShaderCompiler compiler(cacheDir());
  const CompiledShader a = compiler.compile(validShader(1.0f));
  const CompiledShader b = compiler.compile(validShader(2.0f));
  EXPECT_NE(a.cacheKey, b.cacheKey);
  EXPECT_FALSE(b.fromCache);
  EXPECT_NE(a.spirv, b.spirv);
}

TEST_F(CompilerTest, KeyDependsOnTextOnlyNotOnName) {
  ShaderSource renamed = validShader();
  renamed.name = "other.comp";
  EXPECT_EQ(ShaderCompiler(std::nullopt).compile(renamed).cacheKey,
            ShaderCompiler(std::nullopt).compile(validShader()).cacheKey);
}

TEST_F(CompilerTest, BrokenShaderNamesTemplateLineAndQuotesIt) {
  try {
    ShaderCompiler(cacheDir()).compile(brokenShader());
    FAIL() << "expected InternalError";
  } catch (const InternalError& error) {
    EXPECT_EQ(std::string(error.what()),
              "internal error: generated shader 'broken.comp' does not compile (please report this as a bug):\n"
              "fractal/broken.glsl:2: 'undefinedThing' : undeclared identifier\n"
              "    return x * undefinedThing;");
  }
  EXPECT_FALSE(fs::exists(cacheDir()) && !fs::is_empty(cacheDir())) << "nothing cached for a failed compile";
}

// The generator's real output: a line broken inside an included template is reported in that
// template's own numbering (codegen.h promises #line directives for every include).
TEST_F(CompilerTest, ErrorInAGeneratedShaderNamesTheIncludedTemplate) {
  const fractal::StackEntry stack[] = {&fractal::operatorNamed("plane_fold")};
  ShaderSource source = generateMarchShader(stack);
  // Find `#line N "fractal/plane_fold.glsl"` and break the line that follows it (line N).
  const std::string tail = " \"fractal/plane_fold.glsl\"\n";
  const size_t tailAt = source.text.find(tail);
  ASSERT_NE(tailAt, std::string::npos) << source.text;
  const size_t directiveAt = source.text.rfind("#line ", tailAt);
  ASSERT_NE(directiveAt, std::string::npos);
  const std::string lineNumber = source.text.substr(directiveAt + 6, tailAt - directiveAt - 6);
  source.text.insert(tailAt + tail.size(), "int broken = undefinedThing;\n");
  try {
    ShaderCompiler(std::nullopt).compile(source);
    FAIL() << "expected InternalError";
  } catch (const InternalError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("\nfractal/plane_fold.glsl:" + lineNumber +
                        ": 'undefinedThing' : undeclared identifier\n"
                        "    int broken = undefinedThing;"),
              std::string::npos)
        << what;
  }
}

TEST_F(CompilerTest, ErrorBeforeAnyLineDirectiveNamesTheSource) {
  const ShaderSource source{"plain.comp",
                            "#version 450\n"
                            "layout(local_size_x = 1) in;\n"
                            "void main() { int x = 1.5; }\n",
                            {}};
  try {
    ShaderCompiler(std::nullopt).compile(source);
    FAIL() << "expected InternalError";
  } catch (const InternalError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("\nplain.comp:3: "), std::string::npos) << what;
    EXPECT_NE(what.find("\n    void main() { int x = 1.5; }"), std::string::npos) << what;
  }
}

TEST_F(CompilerTest, LinkErrorIsAnInternalError) {
  const ShaderSource source{"nomain.comp", "#version 450\nlayout(local_size_x = 1) in;\nvoid helper() {}\n", {}};
  try {
    ShaderCompiler(std::nullopt).compile(source);
    FAIL() << "expected InternalError";
  } catch (const InternalError& error) {
    const std::string what = error.what();
    EXPECT_EQ(what.rfind("internal error: generated shader 'nomain.comp' does not compile", 0), 0u) << what;
    EXPECT_NE(what.find("entry point"), std::string::npos) << what;
  }
}

TEST_F(CompilerTest, UnwritableCacheDirStillCompiles) {
  const fs::path blocker = dir_ / "a-regular-file";
  writeBytes(blocker, "not a directory");
  const ShaderCompiler compiler(blocker / "spirv");
  const CompiledShader first = compiler.compile(validShader());
  EXPECT_EQ(first.spirv.at(0), kSpirvMagic);
  EXPECT_FALSE(first.fromCache);
  EXPECT_FALSE(compiler.compile(validShader()).fromCache);
}

TEST_F(CompilerTest, CorruptCacheFilesAreRecompiledAndOverwritten) {
  const ShaderCompiler compiler(cacheDir());
  const CompiledShader original = compiler.compile(validShader());
  const fs::path file = cacheDir() / (original.cacheKey + ".spv");

  const std::string corruptions[] = {
      std::string(),                       // empty
      std::string("abc"),                  // not a multiple of 4 bytes
      std::string("\0\0\0\0\1\2\3\4", 8),  // wrong magic
  };
  for (const std::string& corrupt : corruptions) {
    writeBytes(file, corrupt);
    const CompiledShader again = compiler.compile(validShader());
    EXPECT_FALSE(again.fromCache) << "corrupt file of " << corrupt.size() << " bytes was trusted";
    EXPECT_EQ(again.spirv, original.spirv);
    EXPECT_TRUE(compiler.compile(validShader()).fromCache) << "the cache file was not rewritten";
  }
}

// Frames of a sweep may compile their shaders from several threads at once, all racing on
// one cache folder.
TEST_F(CompilerTest, ConcurrentCompilesAgreeWithSerialOnes) {
  constexpr int kThreads = 4;
  const ShaderCompiler compiler(cacheDir());
  std::vector<std::vector<uint32_t>> expected;
  for (int i = 0; i < kThreads; ++i)
    expected.push_back(ShaderCompiler(std::nullopt).compile(validShader(float(i))).spirv);

  std::vector<std::vector<uint32_t>> results(kThreads * 2);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads * 2; ++t)
    threads.emplace_back([&, t] { results[size_t(t)] = compiler.compile(validShader(float(t % kThreads))).spirv; });
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads * 2; ++t) EXPECT_EQ(results[size_t(t)], expected[size_t(t % kThreads)]) << t;
  EXPECT_EQ(filesIn(cacheDir()).size(), size_t(kThreads)) << "one file per key, no temp files";
}

TEST_F(CompilerTest, NoCacheDirNeverReadsFromCache) {
  const ShaderCompiler compiler(std::nullopt);
  EXPECT_FALSE(compiler.compile(validShader()).fromCache);
  EXPECT_FALSE(compiler.compile(validShader()).fromCache);
}

// Sets (or unsets, for nullptr) an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      setenv(name, value, 1);
    else
      unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_, old_->c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(DefaultSpirvCacheDir, FollowsEnvironmentPrecedence) {
  {
    ScopedEnv explicitDir("FRACALEIDO_CACHE_DIR", "/explicit/dir");
    ScopedEnv xdg("XDG_CACHE_HOME", "/xdg");
    EXPECT_EQ(defaultSpirvCacheDir(), fs::path("/explicit/dir"));
  }
  {
    ScopedEnv explicitDir("FRACALEIDO_CACHE_DIR", nullptr);
    ScopedEnv xdg("XDG_CACHE_HOME", "/xdg");
    EXPECT_EQ(defaultSpirvCacheDir(), fs::path("/xdg/fracaleido/spirv"));
  }
  {
    ScopedEnv explicitDir("FRACALEIDO_CACHE_DIR", nullptr);
    ScopedEnv xdg("XDG_CACHE_HOME", nullptr);
    ScopedEnv home("HOME", "/home/someone");
    EXPECT_EQ(defaultSpirvCacheDir(), fs::path("/home/someone/.cache/fracaleido/spirv"));
  }
}

}  // namespace
}  // namespace fracaleido::shader
