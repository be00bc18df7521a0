// The media plug-in's bytes inside the engine (media_api.h): design.md wants the one
// executable to run anywhere with nothing beside it, so the plug-in travels inside it and is
// opened from memory (media_library.cpp). Beside it, the order its libraries are best opened
// in (tools/cmake/MediaLoadOrder.cmake). The build links fracaleido-media.so and writes that order
// first; this file is rebuilt whenever either changes (OBJECT_DEPENDS in CMakeLists.txt).
#include "output/media_blob.h"

// .incbin copies the file into .rodata as it is; the symbols stay inside the executable.
asm(".section .rodata\n"
    ".balign 64\n"
    ".hidden fracaleido_media_blob_begin\n"
    ".globl fracaleido_media_blob_begin\n"
    "fracaleido_media_blob_begin:\n"
    ".incbin \"" FRACALEIDO_MEDIA_FILE "\"\n"
    ".hidden fracaleido_media_blob_end\n"
    ".globl fracaleido_media_blob_end\n"
    "fracaleido_media_blob_end:\n"
    ".hidden fracaleido_media_order_begin\n"
    ".globl fracaleido_media_order_begin\n"
    "fracaleido_media_order_begin:\n"
    ".incbin \"" FRACALEIDO_MEDIA_ORDER "\"\n"
    ".hidden fracaleido_media_order_end\n"
    ".globl fracaleido_media_order_end\n"
    "fracaleido_media_order_end:\n"
    ".previous\n");

extern "C" const unsigned char fracaleido_media_blob_begin[];
extern "C" const unsigned char fracaleido_media_blob_end[];
extern "C" const char fracaleido_media_order_begin[];
extern "C" const char fracaleido_media_order_end[];

namespace fracaleido::output {

std::span<const unsigned char> embeddedMediaPlugin() {
  return {fracaleido_media_blob_begin, static_cast<size_t>(fracaleido_media_blob_end - fracaleido_media_blob_begin)};
}

std::string_view embeddedMediaLoadOrder() {
  return {fracaleido_media_order_begin, static_cast<size_t>(fracaleido_media_order_end - fracaleido_media_order_begin)};
}

}  // namespace fracaleido::output
