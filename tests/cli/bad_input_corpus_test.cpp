// The bad-input corpus: every file under tests/cli/bad_inputs/ is one hostile or mistaken
// input, run through the real executable. Each must end with exit code 2, exactly the message
// in its .expected file, and nothing written: no output and no temporary file.
//
// A case is NN-name.expected (the whole stderr) with, beside it,
//   NN-name.yaml  its timeline (else tests/cli/fixtures/tiny.yaml), and
//   NN-name.args  command lines after `fracaleido`, one run per line (else one run:
//                 `still {TIMELINE} --time 0 -o {OUT}/still.png`; a subset of the timelines also
//                 runs `render` through its .args: each start of the executable costs ~0.4 s of CPU).
// In both files {TIMELINE} is the timeline's path and {OUT} an empty folder the test watches.
//
// The runs see no Vulkan driver at all (VK_DRIVER_FILES points nowhere): bad input must be
// found before any device work, so a case that reached Vulkan would fail with exit 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(FRACALEIDO_TEST_DATA) / "cli" / "bad_inputs";
const fs::path kTiny = fs::path(FRACALEIDO_TEST_DATA) / "cli" / "fixtures" / "tiny.yaml";
const std::string kNoVulkan = "VK_DRIVER_FILES=/nonexistent.json VK_ICD_FILENAMES=/nonexistent.json";

struct CorpusCase {
  std::string name;  // NN-name
};

void PrintTo(const CorpusCase& c, std::ostream* os) { *os << c.name; }

std::vector<CorpusCase> corpusCases() {
  std::vector<CorpusCase> cases;
  for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus))
    if (entry.path().extension() == ".expected") cases.push_back({entry.path().stem().string()});
  std::sort(cases.begin(), cases.end(), [](const CorpusCase& a, const CorpusCase& b) { return a.name < b.name; });
  return cases;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

std::vector<std::string> nonEmptyLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

class BadInputCorpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(BadInputCorpus, ExitsTwoWithTheExactMessageAndWritesNothing) {
  const std::string& name = GetParam().name;
  const fs::path timeline = fs::exists(kCorpus / (name + ".yaml")) ? kCorpus / (name + ".yaml") : kTiny;
  std::vector<std::string> commandLines;
  if (const fs::path args = kCorpus / (name + ".args"); fs::exists(args))
    commandLines = nonEmptyLines(readWholeFile(args));
  else
    commandLines = {"still '{TIMELINE}' --time 0 -o '{OUT}/still.png'"};

  const std::string expectedTemplate = readWholeFile(kCorpus / (name + ".expected"));
  ASSERT_FALSE(expectedTemplate.empty()) << name << ".expected is empty";
  ASSERT_FALSE(commandLines.empty()) << name << ".args is empty";
  for (const std::string& line : commandLines) {
    TempDir out;
    const auto fill = [&](const std::string& text) {
      return replaceAll(replaceAll(text, "{TIMELINE}", timeline.string()), "{OUT}", out.path().string());
    };
    const CommandResult result = runFracaleido(fill(line), kNoVulkan);
    EXPECT_EQ(result.exitCode, 2) << fill(line) << "\n" << result.err;
    EXPECT_EQ(result.err, fill(expectedTemplate)) << fill(line);
    EXPECT_EQ(result.out, "") << fill(line);
    EXPECT_EQ(fileCount(out.path()), 0u) << fill(line) << ": an output or temporary file was left";
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputCorpus, ::testing::ValuesIn(corpusCases()),
                         [](const ::testing::TestParamInfo<CorpusCase>& param) {
                           std::string id = "c" + param.param.name;
                           std::replace(id.begin(), id.end(), '-', '_');
                           return id;
                         });

TEST(BadInputCorpusSize, HoldsAtLeastSixtyCases) { EXPECT_GE(corpusCases().size(), 60u); }

// Every timeline and command line in the folder belongs to a case (a stray file would be a
// case that never runs).
TEST(BadInputCorpusSize, EveryFileBelongsToACase) {
  for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() == ".wav") continue;  // audio that cases name (tiny.wav)
    const fs::path stem = entry.path().parent_path() / entry.path().stem();
    EXPECT_TRUE(fs::exists(stem.string() + ".expected")) << entry.path() << " has no .expected";
  }
}

}  // namespace
}  // namespace fracaleido::testing
