#include "timeline/text_edit.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>
#include <vector>

#include "core/errors.h"
#include "core/number_text.h"
#include "timeline/override_tree.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

using detail::PathStep;

// Where a value is in the text, and how it was reached.
struct Found {
  YAML::Node node;
  size_t begin = 0;     // its first character
  size_t end = 0;       // one past its last (trailing spaces and comments not included)
  bool inFlow = false;  // inside a flow collection ([...] or {...})
  FileLoc loc;
};

// What the walk stopped at when the path leaves the file: the deepest map that is there.
struct Missing {
  YAML::Node map;
  size_t step = 0;  // the first step that is not in the file
  bool inFlow = false;
  FileLoc loc;
};

size_t posOf(const YAML::Node& node) { return static_cast<size_t>(node.Mark().pos); }

FileLoc locOf(const YAML::Node& node, const std::string& displayPath) {
  const YAML::Mark m = node.Mark();
  return {displayPath, m.line + 1, m.column + 1};
}

// The end of the value that starts at `begin`: a quoted scalar to its closing quote, a flow
// collection to its matching bracket, a plain scalar to the end of its line or its comment (and,
// inside a flow collection, to the next ',', ']' or '}').
size_t valueEnd(std::string_view text, size_t begin, bool inFlow) {
  size_t i = begin;
  if (i >= text.size()) return i;
  const char c = text[i];
  if (c == '"' || c == '\'') {
    for (++i; i < text.size(); ++i) {
      if (c == '"' && text[i] == '\\') {
        ++i;
      } else if (text[i] == c) {
        if (c == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
          ++i;  // '' inside single quotes
        } else {
          return i + 1;
        }
      }
    }
    return i;
  }
  if (c == '[' || c == '{') {
    int depth = 0;
    char quote = 0;
    for (; i < text.size(); ++i) {
      const char d = text[i];
      if (quote) {
        if (d == '\\' && quote == '"')
          ++i;
        else if (d == quote)
          quote = 0;
      } else if (d == '"' || d == '\'') {
        quote = d;
      } else if (d == '[' || d == '{') {
        ++depth;
      } else if ((d == ']' || d == '}') && --depth == 0) {
        return i + 1;
      }
    }
    return i;
  }
  size_t end = i;
  for (; i < text.size(); ++i) {
    const char d = text[i];
    if (d == '\n' || d == '\r') break;
    if (d == '#' && i > begin && (text[i - 1] == ' ' || text[i - 1] == '\t')) break;
    if (inFlow && (d == ',' || d == ']' || d == '}')) break;
    if (d != ' ' && d != '\t') end = i + 1;
  }
  return end;
}

bool usesAnchor(std::string_view text, size_t begin) {
  return begin < text.size() && (text[begin] == '&' || text[begin] == '*');
}

// Walks `steps` from the root; a Found when every step is in the file, else a Missing.
std::variant<Found, Missing> walk(std::string_view text, const YAML::Node& root, const std::vector<PathStep>& steps,
                                  const std::string& path, const std::string& displayPath) {
  YAML::Node node = root;
  bool inFlow = false;
  for (size_t i = 0; i < steps.size(); ++i) {
    if (usesAnchor(text, posOf(node)) && i > 0)
      throw InputError(locOf(node, displayPath), path, "is shared through a YAML anchor or alias: write it by hand");
    if (node.IsMap() && node.Style() == YAML::EmitterStyle::Flow) inFlow = true;
    if (node.IsSequence() && node.Style() == YAML::EmitterStyle::Flow) inFlow = true;
    if (steps[i].index) {
      if (!node.IsSequence() || *steps[i].index >= node.size())
        throw InputError(locOf(node, displayPath), path,
                         "has no item [" + std::to_string(*steps[i].index) +
                             "] in the file: a list item is written in the file itself");
      node = node[*steps[i].index];
      continue;
    }
    if (node.IsMap() && node["keys"] && i > 0)
      throw InputError(locOf(node, displayPath), path, "is a keyframe track: add a key at this time instead");
    if (!node.IsMap() || !node[steps[i].key]) {
      if (!node.IsMap() && !(node.IsNull() && i == 0))
        throw InputError(locOf(node, displayPath), path,
                         "is not a map in the file, so it has no '" + steps[i].key + "'");
      return Missing{node, i, inFlow, locOf(node, displayPath)};
    }
    node = node[steps[i].key];
  }
  if (node.IsMap() && node["keys"])
    throw InputError(locOf(node, displayPath), path, "is a keyframe track: add a key at this time instead");
  if (node.IsMap() && node["value"]) {  // {value: 2, audio: {...}}: the value, its drive stays
    if (usesAnchor(text, posOf(node)))
      throw InputError(locOf(node, displayPath), path, "is shared through a YAML anchor or alias: write it by hand");
    if (node.Style() == YAML::EmitterStyle::Flow) inFlow = true;
    node = node["value"];
  }
  const size_t begin = posOf(node);
  if (usesAnchor(text, begin))
    throw InputError(locOf(node, displayPath), path, "is shared through a YAML anchor or alias: write it by hand");
  return Found{node, begin, valueEnd(text, begin, inFlow), inFlow, locOf(node, displayPath)};
}

YAML::Node load(std::string_view text, const std::string& displayPath) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InputError({displayPath, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
}

std::string oneLine(std::string_view value, const std::string& path, const std::string& displayPath) {
  std::string v(value);
  while (!v.empty() && (v.back() == ' ' || v.back() == '\n')) v.pop_back();
  while (!v.empty() && v.front() == ' ') v.erase(v.begin());
  if (v.find('\n') != std::string::npos)
    throw InputError({displayPath}, path, "a value of more than one line is written in the file itself");
  return v;
}

// The text of steps[from...] = value as a nested map: flow ("a: {b: v}") or block lines.
std::string nestedFlow(const std::vector<PathStep>& steps, size_t from, const std::string& value) {
  std::string text = steps.back().key + ": " + value;
  for (size_t i = steps.size() - 1; i-- > from;) text = steps[i].key + ": {" + text + "}";
  return text;
}

std::string nestedBlock(const std::vector<PathStep>& steps, size_t from, const std::string& value,
                        const std::string& indent) {
  std::string text;
  std::string at = indent;
  for (size_t i = from; i + 1 < steps.size(); ++i) {
    text += at + steps[i].key + ":\n";
    at += "  ";
  }
  return text + at + steps.back().key + ": " + value + "\n";
}

size_t lineStart(std::string_view text, size_t pos) {
  const size_t newline = text.rfind('\n', pos == 0 ? 0 : pos - 1);
  return pos == 0 || newline == std::string_view::npos ? 0 : newline + 1;
}

// `text` with the missing keys steps[m.step...] = value inserted into m.map.
std::string insertMissing(std::string_view text, const Missing& m, const std::vector<PathStep>& steps,
                          const std::string& value, const std::string& path) {
  for (size_t i = m.step; i < steps.size(); ++i)
    if (steps[i].index)
      throw InputError(m.loc, path, "is not in the file, and a list item is written in the file itself");
  std::string out(text);
  const bool root = m.step == 0;
  if (root || m.map.IsNull()) {
    if (!root) throw InputError(m.loc, path, "is an empty value in the file: write the map there by hand");
    if (!out.empty() && out.back() != '\n') out += '\n';
    return out + nestedBlock(steps, 0, value, "");
  }
  if (m.map.Style() == YAML::EmitterStyle::Flow || m.inFlow) {
    const size_t open = posOf(m.map);  // its '{'
    if (open >= out.size() || out[open] != '{')
      throw InputError(m.loc, path, "is not in the file, and its map cannot be written into here");
    const bool empty = m.map.size() == 0;
    out.insert(open + 1, nestedFlow(steps, m.step, value) + (empty ? "" : ", "));
    return out;
  }
  // A block map: the new key first, at its first key's indentation, above the comment lines
  // that belong to that first key.
  const YAML::Node firstKey = m.map.begin()->first;
  size_t at = lineStart(text, posOf(firstKey));
  while (at > 0) {
    const size_t previous = lineStart(text, at - 1);
    const size_t content = text.find_first_not_of(" \t", previous);
    if (content >= at || text[content] != '#') break;
    at = previous;
  }
  out.insert(at, nestedBlock(steps, m.step, value, std::string(static_cast<size_t>(firstKey.Mark().column), ' ')));
  return out;
}

std::vector<PathStep> stepsOf(const std::string& path) {
  std::optional<std::vector<PathStep>> steps = detail::parsePath(path);
  if (!steps) throw UsageError("--set", "malformed path '" + path + "'");
  return *steps;
}

std::string writeOne(std::string_view text, const Override& o, const std::string& displayPath) {
  const std::string value = oneLine(o.value, o.path, displayPath);
  const YAML::Node root = load(text, displayPath);
  std::vector<PathStep> steps = stepsOf(o.path);
  // output.frames and output.duration replace each other, as with --set: rename the other key.
  for (const auto& [given, other] : {std::pair{"output.frames", "duration"}, std::pair{"output.duration", "frames"}}) {
    if (o.path != given || !root.IsMap() || !root["output"].IsMap() || !root["output"][other]) continue;
    for (const auto& entry : root["output"])
      if (entry.first.Scalar() == other) {
        const size_t begin = posOf(entry.first);
        const size_t end = valueEnd(text, posOf(entry.second), root["output"].Style() == YAML::EmitterStyle::Flow);
        std::string out(text);
        out.replace(begin, end - begin, steps.back().key + ": " + value);
        return out;
      }
  }
  const std::variant<Found, Missing> where = walk(text, root, steps, o.path, displayPath);
  if (const Found* f = std::get_if<Found>(&where)) {
    std::string out(text);
    out.replace(f->begin, f->end - f->begin, value);
    return out;
  }
  return insertMissing(text, std::get<Missing>(where), steps, value, o.path);
}

std::string timeText(double t, bool withUnit) { return shortestNumber(t) + (withUnit ? "s" : ""); }

}  // namespace

std::string writeOverrides(std::string_view text, std::span<const Override> overrides, const std::string& displayPath) {
  std::string out(text);
  for (const Override& o : overrides) out = writeOne(out, o, displayPath);
  return out;
}

std::string addKeyframe(std::string_view text, const std::string& path, double timeSeconds, std::string_view valueText,
                        bool makeTrack, const std::string& displayPath) {
  const std::string value = oneLine(valueText, path, displayPath);
  const YAML::Node root = load(text, displayPath);
  const std::vector<PathStep> steps = stepsOf(path);
  // Walk by hand to the value: a track is what walk() refuses.
  YAML::Node node = root;
  bool inFlow = false;
  for (const PathStep& step : steps) {
    if (node.Style() == YAML::EmitterStyle::Flow) inFlow = true;
    const YAML::Node next = step.index
                                ? (node.IsSequence() && *step.index < node.size() ? node[*step.index] : YAML::Node())
                                : (node.IsMap() ? node[step.key] : YAML::Node());
    if (!next) throw InputError(locOf(node, displayPath), path, "is not in the file: write it first, then add keys");
    node = next;
  }
  if (usesAnchor(text, posOf(node)))
    throw InputError(locOf(node, displayPath), path, "is shared through a YAML anchor or alias: write it by hand");
  std::string out(text);
  if (node.IsMap() && node["value"] && !node["keys"]) {
    // A constant with an audio drive: `value: 2` becomes `keys: [...]`, the drive stays.
    if (!makeTrack)
      throw InputError(locOf(node, displayPath), path,
                       "is a constant (with an audio drive), not a track: make it a track to add a key");
    if (node.Style() == YAML::EmitterStyle::Flow) inFlow = true;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar() || entry.first.Scalar() != "value") continue;
      const size_t keyBegin = posOf(entry.first), valueBegin = posOf(entry.second);
      const size_t end = valueEnd(text, valueBegin, inFlow);
      const std::string old(text.substr(valueBegin, end - valueBegin));
      const std::string keys = timeSeconds == 0
                                   ? "value: " + value
                                   : "keys: [{time: 0, value: " + old + "}, {time: " + timeText(timeSeconds, false) +
                                         ", value: " + value + "}]";
      out.replace(keyBegin, end - keyBegin, keys);
    }
    return out;
  }
  if (!(node.IsMap() && node["keys"])) {
    if (!makeTrack)
      throw InputError(locOf(node, displayPath), path, "is a constant, not a track: make it a track to add a key");
    const size_t begin = posOf(node), end = valueEnd(text, begin, inFlow);
    const std::string old(text.substr(begin, end - begin));
    const std::string track = timeSeconds == 0
                                  ? value
                                  : "{keys: [{time: 0, value: " + old + "}, {time: " + timeText(timeSeconds, false) +
                                        ", value: " + value + "}]}";
    out.replace(begin, end - begin, track);
    return out;
  }
  const YAML::Node keys = node["keys"];
  if (!keys.IsSequence() || keys.size() == 0)
    throw InputError(locOf(keys, displayPath), path + ".keys", "expected a list of keys to add one to");
  // The keys' times, the one before which the new key goes, and a key already at that time.
  size_t before = keys.size();
  bool withUnit = false;
  for (size_t i = 0; i < keys.size(); ++i) {
    const YAML::Node key = keys[i];
    const std::string timeScalar = key.IsMap() && key["time"] ? key["time"].Scalar() : "";
    withUnit = !timeScalar.empty() && timeScalar.back() == 's';
    const std::optional<double> t = parseTimeSeconds(timeScalar);
    if (!t) throw InputError(locOf(key, displayPath), path, "a key without a time it can be placed by");
    if (std::abs(*t - timeSeconds) < 1e-9) {
      const YAML::Node old = key["value"];
      const bool flowKey =
          inFlow || keys.Style() == YAML::EmitterStyle::Flow || key.Style() == YAML::EmitterStyle::Flow;
      const size_t begin = posOf(old), end = valueEnd(text, begin, flowKey);
      out.replace(begin, end - begin, value);
      return out;
    }
    if (*t > timeSeconds && before == keys.size()) before = i;
  }
  const std::string entry = "{time: " + timeText(timeSeconds, withUnit) + ", value: " + value + "}";
  if (inFlow || keys.Style() == YAML::EmitterStyle::Flow) {
    if (before < keys.size()) {
      out.insert(posOf(keys[before]), entry + ", ");
    } else {
      const YAML::Node last = keys[keys.size() - 1];
      out.insert(valueEnd(text, posOf(last), true), ", " + entry);
    }
    return out;
  }
  // A block list: a line "- {...}" (or a block map's lines) at the neighbours' indentation.
  const YAML::Node neighbour = keys[before < keys.size() ? before : keys.size() - 1];
  const size_t dashLine = lineStart(text, posOf(neighbour));
  const std::string indent(text.substr(dashLine, text.find('-', dashLine) - dashLine));
  std::string lines;
  if (neighbour.Style() == YAML::EmitterStyle::Flow) {
    lines = indent + "- " + entry + "\n";
  } else {
    const std::string inner = indent + "  ";
    lines = indent + "- time: " + timeText(timeSeconds, withUnit) + "\n" + inner + "value: " + value + "\n";
  }
  if (before < keys.size()) {
    out.insert(dashLine, lines);
  } else {
    // After the last key's last line: the next line that is not more indented than its dash.
    size_t at = text.find('\n', posOf(neighbour));
    while (at != std::string_view::npos && at + 1 < text.size()) {
      const size_t next = at + 1;
      const size_t content = text.find_first_not_of(" \t", next);
      if (content == std::string_view::npos || text[content] == '\n') break;
      if (content - next <= indent.size()) break;
      at = text.find('\n', next);
    }
    const size_t insertAt = at == std::string_view::npos ? text.size() : at + 1;
    if (insertAt == text.size() && !out.empty() && out.back() != '\n') out += '\n';
    out.insert(std::min(insertAt, out.size()), lines);
  }
  return out;
}

}  // namespace fracaleido::timeline
