#pragma once
// The media plug-in's file, embedded in the engine at build time (media_blob.cpp).
#include <span>

namespace fracaleido::output {

// The bytes of fracaleido-media.so as the build made it.
std::span<const unsigned char> embeddedMediaPlugin();

}  // namespace fracaleido::output
