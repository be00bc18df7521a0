#pragma once
// Values written back into a timeline's own text (`fracaleido preview`'s "write" and "key"):
// only the characters of each value change, where the parser found it, so the file's comments,
// key order and formatting stay the user's. A key the file does not have is inserted as the
// first of its map, in the map's style (block or flow). What cannot be written that way is
// refused with an InputError located at the value: a keyframe track (add a key instead), a
// value shared through a YAML anchor or alias, a list item the file does not have.
#include <span>
#include <string>
#include <string_view>

#include "timeline/overrides.h"

namespace fracaleido::timeline {

// `text` with each override written in, in order (each as --set would read it: the value's
// YAML flow text). `displayPath` names the file in messages.
std::string writeOverrides(std::string_view text, std::span<const Override> overrides, const std::string& displayPath);

// `text` with a key at `timeSeconds` of value `value` (YAML flow text) in the track at `path`,
// in time order and in the style of the track's keys (a flow or block list, flow or block
// entries; times with an "s" if theirs have one); a key already at that time gets the value.
// A value that is no track is refused unless `makeTrack`, which turns it into one: its
// value at time 0 and the new key.
std::string addKeyframe(std::string_view text, const std::string& path, double timeSeconds, std::string_view value,
                        bool makeTrack, const std::string& displayPath);

}  // namespace fracaleido::timeline
