#pragma once
// Opens the media plug-in (media_api.h) once per process, on a thread of its own, so that a
// job's first frame renders while the dynamic loader works through OpenImageIO's libraries.
#include <filesystem>
#include <vector>

#include "output/media_api.h"

namespace fracaleido::output {

// Starts opening the plug-in on a background thread and returns at once; later calls do
// nothing. A job calls it once its renderer is built: Vulkan's drivers are loaded by then, and
// glibc's loader takes one lock for every dlopen, so starting earlier would hold them up.
void startLoadingMedia();

// The plug-in's table: waits for the load, starting it if nobody did. Throws Failure naming
// the file and the reason when the plug-in cannot be found or loaded or is of another build.
const MediaApi& mediaApi();

// Where the plug-in is looked for: $FRACALEIDO_MEDIA_PLUGIN alone when it is set; otherwise
// <the executable's folder>/../lib/fracaleido/fracaleido-media.so (the layout of both the
// installed and the build tree), then the build tree's own file (for the test executables).
std::vector<std::filesystem::path> mediaPluginCandidates();

}  // namespace fracaleido::output
