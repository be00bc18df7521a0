#include "output/writer_messages.h"

#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "core/errors.h"

namespace fracaleido::output {
namespace {

constexpr uint32_t kRequestTag = 0x52575246;  // "FRWR": a display image request
constexpr uint32_t kReplyTag = 0x50525246;    // "FRRP": its answer

class Writer {
 public:
  template <typename T>
  void number(T value) {
    static_assert(std::is_arithmetic_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void text(std::string_view value) {
    number<uint64_t>(value.size());
    bytes_.append(value);
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(std::string_view bytes, const char* what) : bytes_(bytes), what_(what) {}

  template <typename T>
  T number() {
    static_assert(std::is_arithmetic_v<T>);
    T value;
    std::memcpy(&value, take(sizeof value).data(), sizeof value);
    return value;
  }
  std::string text() {
    const auto size = number<uint64_t>();
    return std::string(take(size));
  }
  void tag(uint32_t expected) {
    if (number<uint32_t>() != expected)
      throw InternalError("internal error: " + std::string(what_) + ": not one (wrong tag)");
  }
  void end() const {
    if (!bytes_.empty())
      throw InternalError("internal error: " + std::string(what_) + ": " + std::to_string(bytes_.size()) +
                          " bytes left over");
  }

 private:
  std::string_view take(uint64_t size) {
    if (size > bytes_.size())
      throw InternalError("internal error: " + std::string(what_) + ": cut short (" + std::to_string(bytes_.size()) +
                          " bytes left, " + std::to_string(size) + " wanted)");
    const std::string_view part = bytes_.substr(0, static_cast<size_t>(size));
    bytes_.remove_prefix(static_cast<size_t>(size));
    return part;
  }

  std::string_view bytes_;
  const char* what_;
};

}  // namespace

std::string encodeRequest(const DisplayImageRequest& request) {
  Writer out;
  out.number(kRequestTag);
  out.text(request.path.string());
  out.number<int32_t>(request.width);
  out.number<int32_t>(request.height);
  out.text(request.colorSpace);
  out.number(static_cast<int32_t>(request.encoding));
  out.number<int32_t>(request.displayBits);
  out.text(request.metadata.toolVersion);
  out.text(request.metadata.timelineHash);
  out.text(request.metadata.timelinePath);
  out.number<int32_t>(request.metadata.frame);
  out.number(request.metadata.timeSeconds);
  return out.take();
}

DisplayImageRequest decodeRequest(std::string_view bytes) {
  Reader in(bytes, "image writer request");
  in.tag(kRequestTag);
  DisplayImageRequest request;
  request.path = in.text();
  request.width = in.number<int32_t>();
  request.height = in.number<int32_t>();
  request.colorSpace = in.text();
  const auto encoding = in.number<int32_t>();
  if (encoding < 0 || encoding > static_cast<int32_t>(DisplayEncoding::Other))
    throw InternalError("internal error: image writer request: display encoding " + std::to_string(encoding));
  request.encoding = static_cast<DisplayEncoding>(encoding);
  request.displayBits = in.number<int32_t>();
  request.metadata.toolVersion = in.text();
  request.metadata.timelineHash = in.text();
  request.metadata.timelinePath = in.text();
  request.metadata.frame = in.number<int32_t>();
  request.metadata.timeSeconds = in.number<double>();
  in.end();
  if (request.displayBits != 8 && request.displayBits != 16)
    throw InternalError("internal error: image writer request: " + std::to_string(request.displayBits) + " bits");
  if (request.width < 1 || request.height < 1)
    throw InternalError("internal error: image writer request: " + std::to_string(request.width) + "x" +
                        std::to_string(request.height) + " pixels");
  return request;
}

WriterReply replyForException(const std::exception_ptr& error) {
  // The most derived kinds first; each keeps what its constructor needs to be rebuilt.
  WriterReply reply;
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    reply.kind = WriterReply::Kind::InputError;
    reply.flag = e.loc().flag;
    reply.file = e.loc().file;
    reply.line = e.loc().line;
    reply.column = e.loc().column;
    reply.key = e.key();
    reply.message = e.message();
  } catch (const UsageError& e) {
    reply.kind = WriterReply::Kind::UsageError;
    reply.flag = e.flag();
    reply.message = e.message();
  } catch (const InternalError& e) {
    reply.kind = WriterReply::Kind::InternalError;
    reply.message = e.what();
  } catch (const Failure& e) {
    reply.kind = WriterReply::Kind::Failure;
    reply.message = e.what();
  } catch (const std::exception& e) {
    reply.kind = WriterReply::Kind::OtherError;
    reply.message = e.what();
  } catch (...) {
    reply.kind = WriterReply::Kind::OtherError;
    reply.message = "an exception that is not a std::exception";
  }
  return reply;
}

void rethrowReply(const WriterReply& reply) {
  switch (reply.kind) {
    case WriterReply::Kind::Written: return;
    case WriterReply::Kind::InputError:
      throw InputError(FileLoc{reply.file, reply.line, reply.column, reply.flag}, reply.key, reply.message);
    case WriterReply::Kind::UsageError: throw UsageError(reply.flag, reply.message);
    case WriterReply::Kind::Failure: throw Failure(reply.message);
    case WriterReply::Kind::InternalError: throw InternalError(reply.message);
    case WriterReply::Kind::OtherError: throw std::runtime_error(reply.message);
  }
  throw InternalError("internal error: image writer reply: kind " + std::to_string(static_cast<uint32_t>(reply.kind)));
}

std::string encodeReply(const WriterReply& reply) {
  Writer out;
  out.number(kReplyTag);
  out.number(static_cast<uint32_t>(reply.kind));
  out.text(reply.flag);
  out.text(reply.message);
  out.text(reply.key);
  out.text(reply.file);
  out.number<int32_t>(reply.line);
  out.number<int32_t>(reply.column);
  out.number(reply.peakRssKiB);
  return out.take();
}

WriterReply decodeReply(std::string_view bytes) {
  Reader in(bytes, "image writer reply");
  in.tag(kReplyTag);
  WriterReply reply;
  const auto kind = in.number<uint32_t>();
  if (kind > static_cast<uint32_t>(WriterReply::Kind::OtherError))
    throw InternalError("internal error: image writer reply: kind " + std::to_string(kind));
  reply.kind = static_cast<WriterReply::Kind>(kind);
  reply.flag = in.text();
  reply.message = in.text();
  reply.key = in.text();
  reply.file = in.text();
  reply.line = in.number<int32_t>();
  reply.column = in.number<int32_t>();
  reply.peakRssKiB = in.number<int64_t>();
  in.end();
  return reply;
}

}  // namespace fracaleido::output
