#pragma once
// What a still's writer process (image_writer_process.h) is asked and what it answers, as
// bytes on its socket. Both ends are the same executable, so numbers travel in the machine's
// own layout; a message is a 64-bit length and that many bytes. A request is followed on the
// socket by the frame's codes (width x height x 3, of displayBits each: quantiseDisplayFrame's
// output), sent from and read into their own buffer rather than copied into the message.
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "output/display_frame.h"
#include "output/image_writer.h"

namespace fracaleido::output {

// writeDisplayCodes's arguments, less the codes.
struct DisplayImageRequest {
  std::filesystem::path path;
  int width = 0;
  int height = 0;
  std::string colorSpace;  // DisplayTransform's name and encoding: all writeDisplayImage reads of it
  DisplayEncoding encoding = DisplayEncoding::Other;
  int displayBits = 8;  // the codes' depth, 8 or 16
  ImageMetadata metadata;

  size_t pixelValues() const { return static_cast<size_t>(width) * static_cast<size_t>(height) * 3; }
  size_t payloadBytes() const { return pixelValues() * static_cast<size_t>(displayBits / 8); }
};

std::string encodeRequest(const DisplayImageRequest& request);
// InternalError when the bytes are not a whole request (or one of another depth than 8 or 16).
DisplayImageRequest decodeRequest(std::string_view bytes);

// How the write ended: written, or the exception it threw, by kind, so that the caller can
// throw the same one again (the kind decides the exit code, core/errors.h).
struct WriterReply {
  enum class Kind : uint32_t { Written, InputError, UsageError, Failure, InternalError, OtherError };
  Kind kind = Kind::Written;
  std::string flag;     // UsageError's flag; InputError's FileLoc::flag
  std::string message;  // the message of InputError and UsageError (without place or flag); what() of the others
  std::string key;      // InputError's key
  std::string file;     // InputError's place
  int line = 0;
  int column = 0;
  int64_t peakRssKiB = 0;  // the writer process's peak resident memory when it answered
};

// The reply for an exception caught while writing.
WriterReply replyForException(const std::exception_ptr& error);
// Throws what `reply` describes; returns for Kind::Written.
void rethrowReply(const WriterReply& reply);

std::string encodeReply(const WriterReply& reply);
// InternalError when the bytes are not a whole reply.
WriterReply decodeReply(std::string_view bytes);

}  // namespace fracaleido::output
