#pragma once
// Opens the media plug-in (media_api.h) once per process, on a thread of its own, so that a
// job's first frame renders while the dynamic loader works through OpenImageIO's libraries.
#include "output/media_api.h"

namespace fracaleido::output {

// Starts opening the plug-in on a background thread and returns at once; later calls do
// nothing. A job calls it once its renderer is built: Vulkan's drivers are loaded by then, and
// glibc's loader takes one lock for every dlopen, so starting earlier would hold them up.
void startLoadingMedia();

// The plug-in's table: waits for the load, starting it if nobody did. The plug-in is the copy
// built into the executable (media_blob.h), or the file $FRACALEIDO_MEDIA_PLUGIN names (for
// trying a plug-in build). Throws Failure naming the file and the reason when it cannot be
// loaded or is of another build.
const MediaApi& mediaApi();

// Waits for a load startLoadingMedia began (none: returns at once), its errors kept for
// mediaApi. For a process that exits through exit(): its handlers destroy the static objects
// of libraries the thread has opened (log4cplus's context, of OpenImageIO's dependencies)
// while the thread goes on opening more that use them ("log4cplus:ERROR Re-initializing
// default context after it has already been destroyed"), so the thread must be done first;
// the loader's own destructor runs too late for that.
void finishLoadingMedia();

}  // namespace fracaleido::output
