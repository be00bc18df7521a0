#pragma once
// How the media plug-in becomes a loaded library (media_library.h decides which and when).
#include <span>
#include <string>
#include <string_view>

#include "output/media_api.h"

namespace fracaleido::output {

// Where the plug-in's bytes are put for dlopen, which wants a path:
//  - MemoryFile: a memfd (memfd_create), opened as /proc/self/fd/N: nothing touches the disk;
//  - TemporaryFile: a file in the temporary folder ($TMPDIR, else /tmp), removed as soon as it
//    is loaded: for systems that refuse to map memory files executable (vm.memfd_noexec) or
//    have no /proc.
enum class PluginCarrier { MemoryFile, TemporaryFile };

// Loads the plug-in `bytes` (a fracaleido-media.so) through `carrier`. Throws Failure with the
// reason ("memfd_create: ...", the loader's message).
const MediaApi* openPluginBytes(std::span<const unsigned char> bytes, PluginCarrier carrier);

// Opens the libraries named in `sonames` (one per line), in that order, each on its own and
// kept open, so that a plug-in that needs them loads faster after. Only a hint: a library
// that does not open is left to the plug-in's own load (which names what is wrong). Returns
// how many opened.
int openLibrariesInOrder(std::string_view sonames);

// Loads the plug-in file at `path`, checks that it is of this build and returns its table.
// `name` is how messages call it. Throws Failure("cannot load the media plug-in 'NAME': ...").
const MediaApi* openPluginFile(const std::string& path, const std::string& name);

}  // namespace fracaleido::output
