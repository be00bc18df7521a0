#include "timeline/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>

#include "core/suggest.h"
#include "timeline/text.h"

namespace fracaleido::timeline::detail {

std::string readTextFile(const std::filesystem::path& path) {
  const std::string display = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(FileLoc{display}, "", "cannot read file: it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw InputError(FileLoc{display}, "",
                     "cannot read file: " + std::string(error ? std::strerror(error) : "open failed"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(FileLoc{display}, "", "cannot read file: read error");
  return text.str();
}

FileLoc locate(const YAML::Node& node, const FileLoc& fallback, const ReadContext* context) {
  if (context && node.IsDefined())
    for (const PlacedNode& placed : context->placed)
      if (placed.node.is(node)) return placed.loc;
  if (fallback.fromFlag()) return fallback;
  const YAML::Mark mark = node.Mark();
  if (node.IsNull() || mark.line < 0 || mark.column < 0) return fallback;
  return FileLoc{fallback.file, mark.line + 1, mark.column + 1};  // yaml-cpp marks are 0-based
}

std::string whereWritten(const FileLoc& loc) {
  return loc.fromFlag() ? "by " + loc.flag : "at line " + std::to_string(loc.line);
}

// yaml-cpp 0.7's LoadAll loops forever (allocating without bound) on some malformed inputs: its
// parser keeps reporting "another document" without consuming anything (found by
// tests/fuzz/timeline_fuzz). So documents are counted with the parser directly, asking for at
// most two.
std::optional<YAML::Mark> secondDocumentStart(const std::string& text) {
  // Remembers where a document's content begins (its first node), like Node::Mark() would.
  struct DocumentStart : YAML::EventHandler {
    std::optional<YAML::Mark> mark;
    void at(const YAML::Mark& m) {
      if (!mark) mark = m;
    }
    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& m, YAML::anchor_t) override { at(m); }
    void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { at(m); }
    void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { at(m); }
    void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
      at(m);
    }
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
      at(m);
    }
    void OnMapEnd() override {}
  };
  std::istringstream input(text);
  YAML::Parser parser(input);
  DocumentStart first, second;
  if (!parser.HandleNextDocument(first)) return std::nullopt;
  if (!parser.HandleNextDocument(second)) return std::nullopt;
  return second.mark.value_or(YAML::Mark::null_mark());
}

void fail(const FileLoc& loc, const std::string& path, const std::string& message) {
  throw InputError(loc, path, message);
}

void fail(const Field& field, const std::string& message) { fail(field.loc, field.path, message); }

// yaml-cpp tags a quoted (or block) scalar "!" and a plain one "?": only plain scalars can
// be numbers or booleans, as in YAML's core schema.
static bool isQuoted(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "!"; }

// The first line of a string, cut to a length that fits in a message.
static std::string excerpt(const std::string& text) {
  constexpr size_t kMax = 40;
  std::string line = text.substr(0, text.find('\n'));
  if (line.size() > kMax || line.size() < text.size()) line = line.substr(0, kMax) + "...";
  return line;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      if (isQuoted(node)) return "the string \"" + excerpt(node.Scalar()) + "\"";
      if (classifyNumber(node.Scalar()) != NumberText::NotANumber) return node.Scalar();
      return "'" + excerpt(node.Scalar()) + "'";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

std::string childPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string indexPath(const std::string& parent, size_t index) { return parent + "[" + std::to_string(index) + "]"; }

void forEachEntry(const Field& map, std::span<const std::string_view> validKeys, const EntryVisitor& visit) {
  if (map.node.IsNull()) return;
  if (!map.node.IsMap()) fail(map, "expected a map, got " + describe(map.node));
  std::vector<std::pair<std::string, FileLoc>> seen;
  for (const auto& entry : map.node) {
    const FileLoc keyLoc = locate(entry.first, map.loc, map.context);
    if (!entry.first.IsScalar()) fail(keyLoc, map.path, "expected a key name, got " + describe(entry.first));
    const std::string& key = entry.first.Scalar();
    const std::string path = childPath(map.path, key);
    const auto first = std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == key; });
    if (first != seen.end())
      fail(keyLoc, path, "duplicate key '" + key + "' (first defined " + whereWritten(first->second) + ")");
    if (std::find(validKeys.begin(), validKeys.end(), key) == validKeys.end()) {
      std::string hint = didYouMean(key, validKeys);
      if (key == "<<") hint = " (YAML merge keys are not supported)";
      if (hint.empty()) hint = " (valid keys: " + joinAlternatives(validKeys, ", ") + ")";
      fail(keyLoc, path, "unknown key" + hint);
    }
    seen.emplace_back(key, keyLoc);
    visit(key, Field{entry.second, path, locate(entry.second, keyLoc, map.context), map.context});
  }
}

void failMissingKey(const Field& map, std::string_view key) {
  fail(map, "missing required key '" + std::string(key) + "'");
}

// The number a field holds; `expected` names the kind wanted ("a number", "an integer").
static double readNumberAs(const Field& field, const std::string& expected) {
  if (!field.node.IsScalar() || isQuoted(field.node))
    fail(field, "expected " + expected + ", got " + describe(field.node));
  const std::string& text = field.node.Scalar();
  switch (classifyNumber(text)) {
    case NumberText::Finite: {
      // Everything read here ends up in a float; beyond its range it would become infinite.
      const double value = *parseNumber(text);
      if (std::abs(value) > std::numeric_limits<float>::max())
        fail(field, "expected a number between -3.4e38 and 3.4e38, got " + text);
      return value;
    }
    case NumberText::NonFinite:
      fail(field, "expected a finite number, got " + text);
    case NumberText::NotANumber:
      break;
  }
  fail(field, "expected " + expected + ", got " + describe(field.node));
}

bool isWord(const Field& field, std::string_view word) { return field.node.IsScalar() && field.node.Scalar() == word; }

bool isNumberScalar(const Field& field) {
  return field.node.IsScalar() && !isQuoted(field.node) &&
         classifyNumber(field.node.Scalar()) != NumberText::NotANumber;
}

std::string suggestWord(const Field& field, std::string_view word) {
  if (!field.node.IsScalar()) return "";
  const std::string_view candidates[] = {word};
  return didYouMean(field.node.Scalar(), candidates);
}

double readNumber(const Field& field) { return readNumberAs(field, "a number"); }

double readIntegral(const Field& field) {
  const double value = readNumberAs(field, "an integer");
  if (value != std::floor(value)) fail(field, "expected an integer, got " + field.node.Scalar());
  return value;
}

int readInteger(const Field& field, int min, int max) {
  const double value = readIntegral(field);
  if (value < min || value > max)
    fail(field,
         "must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " + field.node.Scalar());
  return static_cast<int>(value);
}

bool readBool(const Field& field) {
  if (field.node.IsScalar() && !isQuoted(field.node)) {
    if (field.node.Scalar() == "true") return true;
    if (field.node.Scalar() == "false") return false;
  }
  fail(field, "expected true or false, got " + describe(field.node));
}

std::string readString(const Field& field) {
  if (!field.node.IsScalar()) fail(field, "expected a string, got " + describe(field.node));
  if (field.node.Scalar().empty()) fail(field, "must not be empty");
  return field.node.Scalar();
}

size_t readChoice(const Field& field, std::span<const std::string_view> names) {
  const std::string expected = "expected " + quotedAlternatives(names);
  if (!field.node.IsScalar()) fail(field, expected + ", got " + describe(field.node));
  const std::string& text = field.node.Scalar();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == text) return i;
  fail(field, expected + ", got " + describe(field.node) + didYouMean(text, names));
}

double readDurationSeconds(const Field& field) {
  const std::optional<double> seconds =
      field.node.IsScalar() ? parseSignedSeconds(field.node.Scalar()) : std::optional<double>();
  if (!seconds) fail(field, "expected a time in seconds (8s or 8), got " + describe(field.node));
  checkGreater(field, *seconds, 0);
  return *seconds;
}

void checkGreater(const Field& field, double value, double bound) {
  if (!(value > bound)) fail(field, "must be greater than " + formatNumber(bound) + ", got " + field.node.Scalar());
}

void checkAtLeast(const Field& field, double value, double bound) {
  if (!(value >= bound)) fail(field, "must be at least " + formatNumber(bound) + ", got " + field.node.Scalar());
}

void checkBetweenExclusive(const Field& field, double value, double lo, double hi) {
  if (!(value > lo && value < hi))
    fail(field, "must be between " + formatNumber(lo) + " and " + formatNumber(hi) + " (exclusive), got " +
                    field.node.Scalar());
}

void checkNonZero(const Field& field, double value) {
  if (value == 0) fail(field, "must not be zero, got " + field.node.Scalar());
}

Field element(const Field& sequence, size_t index) {
  const YAML::Node& items = sequence.node;  // const: a non-const operator[] may insert
  const YAML::Node node = items[index];
  return Field{node, indexPath(sequence.path, index), locate(node, sequence.loc, sequence.context), sequence.context};
}

void requireSequence(const Field& field, size_t count, const std::string& form) {
  if (field.node.IsSequence()) {
    if (field.node.size() != count) fail(field, "expected " + form + ", got " + std::to_string(field.node.size()));
    return;
  }
  // "got 5" would read as a count here, so a lone number is named as such.
  fail(field, "expected " + form + ", got " +
                  (isNumberScalar(field) ? "a single number " + field.node.Scalar() : describe(field.node)));
}

glm::vec3 readVec3(const Field& field) {
  requireSequence(field, 3, "3 numbers [x, y, z]");
  glm::vec3 v;
  for (size_t i = 0; i < 3; ++i) v[static_cast<glm::length_t>(i)] = static_cast<float>(readNumber(element(field, i)));
  return v;
}

glm::vec3 readNonZeroVec3(const Field& field) {
  const glm::vec3 v = readVec3(field);
  if (v == glm::vec3(0)) {
    const YAML::Node& items = field.node;
    std::string written;
    for (size_t i = 0; i < 3; ++i) written += (i ? ", " : "") + items[i].Scalar();
    fail(field, "must be a non-zero vector, got [" + written + "]");
  }
  return v;
}

glm::vec3 readColor(const Field& field) {
  requireSequence(field, 3, "3 numbers [r, g, b]");
  glm::vec3 c;
  for (size_t i = 0; i < 3; ++i) {
    const Field channel = element(field, i);
    const double value = readNumber(channel);
    if (value < 0 || value > 1) fail(channel, "must be between 0 and 1, got " + channel.node.Scalar());
    c[static_cast<glm::length_t>(i)] = static_cast<float>(value);
  }
  return c;
}

glm::ivec2 readResolution(const Field& field, int maxSide) {
  requireSequence(field, 2, "2 integers [width, height]");
  return {readInteger(element(field, 0), 1, maxSide), readInteger(element(field, 1), 1, maxSide)};
}

}  // namespace fracaleido::timeline::detail
