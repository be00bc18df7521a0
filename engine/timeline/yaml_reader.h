#pragma once
// Typed reads from yaml-cpp nodes, each failing with an InputError that names the file
// position, the dotted key path, what was expected and what was found. Internal to
// engine/timeline (the only place yaml-cpp is seen).
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/errors.h"

namespace fracaleido::audio {
class LoadedAudio;
}

namespace fracaleido::timeline {
struct DrivenValue;
}

namespace fracaleido::timeline::detail {

// A node whose place is not its yaml-cpp mark: one that --set put into the document (located
// at the flag) or a map or sequence rebuilt around such a value (at the original's place).
struct PlacedNode {
  YAML::Node node;
  FileLoc loc;
};

// What reading a value needs beyond its node: the frame rate that turns a key's `frame:` into
// seconds (read ahead of the rest of the file, since `output` may come after the tracks), and
// where the nodes --set placed are (overrides.cpp).
struct ReadContext {
  double fps = 30;
  std::vector<PlacedNode> placed;
  // Every keyframe read, for the warning about keys after the last frame (parse.cpp): what the
  // track readers note as they go (they see the context through const Fields).
  struct KeyTime {
    FileLoc loc;
    std::string path;  // "camera.position.keys[3]"
    double timeSeconds;
  };
  mutable std::vector<KeyTime> keyTimes;
  // The timeline's `audio:`, read before every value since drives read it (audio_reader.h).
  struct Audio {
    bool written = false;
    std::shared_ptr<const audio::LoadedAudio> loaded;  // nullptr: a baked timeline's file is missing
    double offsetSeconds = 0;
    std::string file;  // as written
    std::filesystem::path path;  // resolved
    FileLoc loc;                 // of `audio:`
    FileLoc fileLoc;             // of its `file:`
  };
  Audio audio;
  // Every value with an audio drive, as the readers find them (Timeline::driven).
  mutable std::vector<DrivenValue> driven;
};

// One value being read: its node, its dotted path for messages ("camera.fov"), and where it
// is. An empty value (`fov:` with nothing after it) has no useful mark of its own in
// yaml-cpp 0.7 (it points at the next line), so it is located at its key. The fields of a
// map or sequence (forEachEntry, element) inherit its context.
struct Field {
  YAML::Node node;
  std::string path;
  FileLoc loc;
  const ReadContext* context = nullptr;  // nullptr: the defaults of ReadContext
};

// Parses one YAML document (a syntax error, or a second document after '---', is an
// InputError at its place). Defined in parse.cpp; the sweep file parser reads with it too.
YAML::Node loadDocument(std::string_view text, const std::string& displayPath);

// A whole file's text; InputError(FileLoc{path}, "", "cannot read file: <reason>") when it
// cannot be read (a directory, missing, unreadable).
std::string readTextFile(const std::filesystem::path& path);

// The 1-based location of node, or fallback (same file) where yaml-cpp has no mark for it.
// A node context placed is where it was placed; inside a value from a flag (fallback is the
// flag) everything is at the flag, since the marks there count in the flag's text.
FileLoc locate(const YAML::Node& node, const FileLoc& fallback, const ReadContext* context);

// "at line 12", or "by --set output.frames=10" for a value from a flag: for messages that
// point at a second place ("first defined at line 12").
std::string whereWritten(const FileLoc& loc);

// Where a second document starts, if the text has one (one document is a timeline, or a value).
std::optional<YAML::Mark> secondDocumentStart(const std::string& text);

[[noreturn]] void fail(const FileLoc& loc, const std::string& path, const std::string& message);
[[noreturn]] void fail(const Field& field, const std::string& message);

// What a node is, for "got ...": "a sequence", "a map", "an empty value", "the string \"60\""
// (quoted), "'abc'" (plain), or the number as written ("190").
std::string describe(const YAML::Node& node);

std::string childPath(const std::string& parent, std::string_view key);
std::string indexPath(const std::string& parent, size_t index);

// Walks a map in document order and calls visit(key, value) for each entry, after checking
// that the key is a plain name, one of validKeys (else "unknown key (did you mean ...?)") and
// not a repeat of an earlier key (yaml-cpp 0.7 keeps both entries of a duplicate key; we
// reject it). An empty value (`light:`) is an empty map: every key takes its default.
using EntryVisitor = std::function<void(std::string_view key, const Field& value)>;
void forEachEntry(const Field& map, std::span<const std::string_view> validKeys, const EntryVisitor& visit);

// "missing required key 'position'", located at the map that lacks it.
[[noreturn]] void failMissingKey(const Field& map, std::string_view key);

// The n-th item of a sequence field, as its own field ("camera.position[1]"). index < size.
Field element(const Field& sequence, size_t index);

// Fails unless field is a sequence of exactly `count` items; `form` is how the message writes
// the expected value ("3 numbers [x, y, z]": "expected 3 numbers [x, y, z], got 2").
void requireSequence(const Field& field, size_t count, const std::string& form);

// For values that are a number (or vector) or a keyword, like `max_distance: auto`.
bool isWord(const Field& field, std::string_view word);  // a scalar spelling exactly `word`
bool isNumberScalar(const Field& field);                 // a plain scalar that reads as a number
// " (did you mean 'auto'?)" when field is a scalar close to word, else "".
std::string suggestWord(const Field& field, std::string_view word);

// Scalars. Numbers are plain YAML decimals (a quoted "60" is a string) and finite.
double readNumber(const Field& field);
double readIntegral(const Field& field);                // a number with no fraction (2, 2.0, 1e3)
int readInteger(const Field& field, int min, int max);  // also range-checked: "must be between"
bool readBool(const Field& field);                      // true or false
std::string readString(const Field& field);             // any scalar; not empty
// One of names (e.g. "orbit_trap", "solid"), as its index; a typo gets a suggestion.
size_t readChoice(const Field& field, std::span<const std::string_view> names);
// Seconds: 8s or 8 (> 0).
double readDurationSeconds(const Field& field);

// Range checks on a number already read from field; messages echo the number as written.
void checkGreater(const Field& field, double value, double bound);  // value > bound
void checkAtLeast(const Field& field, double value, double bound);  // value >= bound
void checkBetweenExclusive(const Field& field, double value, double lo, double hi);
void checkNonZero(const Field& field, double value);

// Sequences of numbers: [x, y, z], [r, g, b] in 0..1 (sRGB as authored), [width, height].
glm::vec3 readVec3(const Field& field);
glm::vec3 readNonZeroVec3(const Field& field);  // also "must be a non-zero vector"
glm::vec3 readColor(const Field& field);
glm::ivec2 readResolution(const Field& field, int maxSide);

}  // namespace fracaleido::timeline::detail
