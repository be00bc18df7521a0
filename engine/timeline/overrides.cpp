// --set PATH=VALUE: the path grammar, and applying a value to the document by rebuilding the
// maps and sequences on its path (override_tree.h).
#include "timeline/overrides.h"

#include <charconv>
#include <optional>
#include <vector>

#include "core/errors.h"
#include "timeline/override_tree.h"

namespace fracaleido::timeline {

namespace {

using detail::PathStep;

bool isNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

}  // namespace

// name ('[' digits ']')* ('.' name ('[' digits ']')*)*, e.g. fractal.operators[3].sphere_fold.min_radius2.
std::optional<std::vector<PathStep>> detail::parsePath(std::string_view path) {
  std::vector<PathStep> steps;
  size_t i = 0;
  while (true) {
    const size_t nameStart = i;
    while (i < path.size() && isNameChar(path[i])) ++i;
    if (i == nameStart) return std::nullopt;  // "", ".a", "a..b", "a.", "[0]"
    steps.push_back({std::string(path.substr(nameStart, i - nameStart)), std::nullopt});
    while (i < path.size() && path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string_view::npos || close == i + 1) return std::nullopt;
      size_t index = 0;
      const char* first = path.data() + i + 1;
      const char* last = path.data() + close;
      const auto [end, ec] = std::from_chars(first, last, index);
      if (ec != std::errc() || end != last || *first == '+') return std::nullopt;  // "[x]", "[-1]", "[1 ]", too big
      steps.push_back({"", index});
      i = close + 1;
    }
    if (i == path.size()) return steps;
    if (path[i] != '.') return std::nullopt;  // "a]b", "a[0]b", "a b"
    ++i;
  }
}

namespace {

const std::string kPathForm =
    "names joined by '.', each followed by any [INDEX]es, as `eval` prints them "
    "(fractal.operators[3].sphere_fold.min_radius2)";

std::vector<PathStep> parsePathOrThrow(std::string_view path) {
  std::optional<std::vector<PathStep>> steps = detail::parsePath(path);
  if (!steps) throw UsageError("--set", "malformed path '" + std::string(path) + "': expected " + kPathForm);
  return *steps;
}

}  // namespace

Override parseOverride(std::string_view argument) {
  const size_t equals = argument.find('=');
  if (equals == std::string_view::npos)
    throw UsageError("--set", "expected PATH=VALUE (e.g. fractal.scale=2.1), got '" + std::string(argument) + "'");
  Override result{std::string(argument.substr(0, equals)), std::string(argument.substr(equals + 1)), {}};
  if (result.path.empty())
    throw UsageError("--set", "expected PATH=VALUE (e.g. fractal.scale=2.1), got no path before '=' in '" +
                                  std::string(argument) + "'");
  parsePathOrThrow(result.path);
  return result;
}

std::string flagText(const Override& override) {
  return override.flag.empty() ? "--set " + override.path + "=" + override.value : override.flag;
}

namespace detail {
namespace {

// One override being applied: its steps, its value (already parsed and placed) and its flag.
struct Setting {
  std::vector<PathStep> steps;
  YAML::Node value;
  FileLoc flag;
};

YAML::Node setAt(const Setting& s, ReadContext& context, const YAML::Node& node, bool present, const FileLoc& loc,
                 size_t step, const std::string& path);

[[noreturn]] void failAt(const Setting& s, const std::string& path, const std::string& message) {
  throw InputError(s.flag, path, message);
}

// node (a map, or nothing yet) with the key of s.steps[step] set; a missing key is created
// at the end of the map, as if the file had it last.
YAML::Node setKey(const Setting& s, ReadContext& context, const YAML::Node& node, bool present, const FileLoc& loc,
                  size_t step, const std::string& path) {
  const std::string& key = s.steps[step].key;
  if (present && !node.IsMap() && !node.IsNull())
    failAt(s, path, "expected a map to set '" + key + "' in, got " + describe(node));
  const std::string keyPath = childPath(path, key);
  YAML::Node map(YAML::NodeType::Map);
  bool found = false;
  if (node.IsMap()) {
    for (const auto& entry : node) {
      if (found || !entry.first.IsScalar() || entry.first.Scalar() != key) {
        map.force_insert(entry.first, entry.second);
        continue;
      }
      // The first of duplicate keys: the reader reports the second one as a duplicate.
      found = true;
      const FileLoc valueLoc = locate(entry.second, locate(entry.first, loc, &context), &context);
      map.force_insert(entry.first, setAt(s, context, entry.second, true, valueLoc, step + 1, keyPath));
    }
  }
  if (!found) {
    const YAML::Node keyNode(key);
    context.placed.push_back({keyNode, s.flag});
    map.force_insert(keyNode, setAt(s, context, YAML::Node(), false, s.flag, step + 1, keyPath));
  }
  return map;
}

// node (a sequence) with item s.steps[step] set. Only items that exist can be set: a list
// that grew by --set would change what the list means (the operator stack, a track's keys).
YAML::Node setItem(const Setting& s, ReadContext& context, const YAML::Node& node, bool present, const FileLoc& loc,
                   size_t step, const std::string& path) {
  const size_t index = *s.steps[step].index;
  const std::string item = "[" + std::to_string(index) + "]";
  if (!present)
    failAt(s, path, "is not in the timeline, so it has no item " + item + " (set the whole value: " + path + "=...)");
  if (node.IsMap() && node["keys"])
    failAt(s, path,
           "is a keyframe track, not a list: set the whole value (it replaces the track) or one key's, " + path +
               ".keys[0].value");
  if (!node.IsSequence()) failAt(s, path, "expected a sequence to set item " + item + " of, got " + describe(node));
  if (index >= node.size())
    failAt(s, path,
           "has no item " + item + " (" +
               (node.size() == 0
                    ? std::string("it is empty")
                    : "it has " + std::to_string(node.size()) + ": [0] to [" + std::to_string(node.size() - 1) + "]") +
               ")");
  YAML::Node sequence(YAML::NodeType::Sequence);
  size_t i = 0;
  for (const YAML::Node& element : node) {
    if (i == index)
      sequence.push_back(
          setAt(s, context, element, true, locate(element, loc, &context), step + 1, indexPath(path, i)));
    else
      sequence.push_back(element);
    ++i;
  }
  return sequence;
}

// node (at loc, named path; present: written in the document) with s.steps[step...] set.
YAML::Node setAt(const Setting& s, ReadContext& context, const YAML::Node& node, bool present, const FileLoc& loc,
                 size_t step, const std::string& path) {
  if (step == s.steps.size()) {
    // A plain value for one written `{value: 2, audio: {...}}` replaces its `value:` and keeps
    // the drive, as writing it in the file would; a map (a track, another drive) replaces all.
    if (present && node.IsMap() && node["value"] && !node["keys"] && !s.value.IsMap()) {
      YAML::Node map(YAML::NodeType::Map);
      for (const auto& entry : node)
        map.force_insert(entry.first,
                         entry.first.IsScalar() && entry.first.Scalar() == "value" ? s.value : entry.second);
      context.placed.push_back({map, loc});
      return map;
    }
    return s.value;
  }
  YAML::Node rebuilt = s.steps[step].index ? setItem(s, context, node, present, loc, step, path)
                                           : setKey(s, context, node, present, loc, step, path);
  // A map created for a missing key is the flag's; a rebuilt one stays where it was written.
  context.placed.push_back({rebuilt, present ? loc : s.flag});
  return rebuilt;
}

YAML::Node parseValue(const Override& override, const FileLoc& flag) {
  YAML::Node value;
  std::optional<YAML::Mark> second;
  try {
    // An empty value loads as a node-less Null, which has no identity to place: make one.
    value = YAML::Load(override.value);
    if (value.IsNull()) value = YAML::Node(YAML::NodeType::Null);
    second = secondDocumentStart(override.value);
  } catch (const YAML::Exception& e) {
    throw InputError(flag, override.path, "the value is not valid YAML: " + e.msg);
  }
  if (second) throw InputError(flag, override.path, "expected one value, found a second YAML document (after '---')");
  return value;
}

}  // namespace

YAML::Node applyOverrides(const YAML::Node& root, const FileLoc& rootLoc, std::span<const Override> overrides,
                          ReadContext& context) {
  YAML::Node document = root;
  for (const Override& override : overrides) {
    if (!document.IsMap() && !document.IsNull()) return document;
    // The length is output.frames or output.duration, never both: setting one replaces the other.
    for (const auto& [given, other] : {std::pair{"output.frames", "duration"}, std::pair{"output.duration", "frames"}})
      if (override.path == given && document.IsMap() && document["output"].IsMap()) document["output"].remove(other);
    Setting s{parsePathOrThrow(override.path), YAML::Node(), FileLoc{}};
    s.flag.flag = flagText(override);
    s.value = parseValue(override, s.flag);
    context.placed.push_back({s.value, s.flag});
    document = setAt(s, context, document, true, locate(document, rootLoc, &context), 0, "");
  }
  return document;
}

}  // namespace detail
}  // namespace fracaleido::timeline
