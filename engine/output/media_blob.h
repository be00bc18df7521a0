#pragma once
// The media plug-in's file, embedded in the engine at build time (media_blob.cpp).
#include <span>
#include <string_view>

namespace fracaleido::output {

// The bytes of fracaleido-media.so as the build made it.
std::span<const unsigned char> embeddedMediaPlugin();

// The shared libraries it needs, one soname per line, each after the ones it needs itself
// (tools/cmake/MediaLoadOrder.cmake): the order media_opening.h's openLibrariesInOrder takes.
std::string_view embeddedMediaLoadOrder();

}  // namespace fracaleido::output
