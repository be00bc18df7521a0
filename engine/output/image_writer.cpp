#include "output/image_writer.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <vector>

#include "core/aovs.h"
#include "core/errors.h"
#include "core/number_text.h"
#include "core/version.h"
#include "output/atomic_file.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

// ---- Checks ------------------------------------------------------------------------------

// A caller bug, not a user error: the renderer hands over planes of the wrong size.
void checkBufferSizes(const FrameBuffers& frame, ImageFormat format) {
  const size_t pixels = frame.pixelCount();
  bool ok = frame.width > 0 && frame.height > 0 && frame.rgba.size() == 4 * pixels;
  // Every AOV plane but Z (the EXR's z channel) is optional: an empty one writes no channels.
  if (writesAovs(format)) {
    ok = ok && frame.aovs[aov::kDepth].size() == pixels;
    for (size_t row = 0; row < kAovs.size(); ++row)
      ok = ok && (frame.aovs[row].empty() || frame.aovs[row].size() == size_t(kAovs[row].components()) * pixels);
  }
  if (!ok)
    throw InternalError("internal error: writeImage: buffer sizes do not match " + std::to_string(frame.width) + "x" +
                        std::to_string(frame.height));
}

// ---- Metadata --------------------------------------------------------------------------

std::string toolVersion(const ImageMetadata& metadata) {
  return metadata.toolVersion.empty() ? std::string(kVersion) : metadata.toolVersion;
}

std::string shortestText(double value) { return shortestNumber(value); }

// One human-readable line for formats that only keep standard tags (TIFF, JPEG).
std::string description(const ImageMetadata& metadata) {
  return "Fracaleido " + toolVersion(metadata) + "; timeline " + metadata.timelinePath + " (hash " +
         metadata.timelineHash + "); frame " + std::to_string(metadata.frame) + "; time " +
         shortestText(metadata.timeSeconds) + " s";
}

// Frames must be bit-identical however often and wherever they are rendered (a farm retries
// and compares), so no clock reaches a file: OIIO stamps EXR and TIFF with the current time
// unless DateTime is set, and an empty one writes none. SOURCE_DATE_EPOCH
// (reproducible-builds.org) asks for a fixed date instead: it is written in UTC.
std::string dateTime() {
  const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
  if (epoch == nullptr || *epoch == '\0') return "";
  long long seconds = 0;
  const char* end = epoch + std::strlen(epoch);
  const auto [stop, ec] = std::from_chars(epoch, end, seconds);
  std::tm utc{};
  const auto time = static_cast<std::time_t>(seconds);
  if (ec != std::errc() || stop != end || seconds < 0 || ::gmtime_r(&time, &utc) == nullptr)
    throw UsageError("SOURCE_DATE_EPOCH",
                     "expected whole seconds since 1970-01-01 UTC, got '" + std::string(epoch) + "'");
  std::array<char, 32> text{};
  std::strftime(text.data(), text.size(), "%Y:%m:%d %H:%M:%S", &utc);  // the TIFF/EXIF form OIIO uses
  return text.data();
}

// EXR keeps typed attributes of any name.
void addTypedMetadata(ImageSpec& spec, const ImageMetadata& metadata) {
  spec.attribute("DateTime", dateTime());
  spec.attribute("Software", "Fracaleido " + toolVersion(metadata));
  spec.attribute("fracaleido:version", toolVersion(metadata));
  spec.attribute("fracaleido:timelineHash", metadata.timelineHash);
  spec.attribute("fracaleido:timeline", metadata.timelinePath);
  spec.attribute("fracaleido:frame", metadata.frame);
  spec.attribute("fracaleido:timeSeconds", TypeDesc::DOUBLE, &metadata.timeSeconds);
  if (metadata.fps > 0) spec.attribute("fracaleido:fps", TypeDesc::DOUBLE, &metadata.fps);
}

// glm's column-major memory is the row-vector matrix that Imath's m44f stores (camera_matrices.h).
void addCameraMetadata(ImageSpec& spec, const CameraMetadata& camera) {
  spec.attribute("worldToCamera", TypeDesc::TypeMatrix44, glm::value_ptr(camera.worldToCamera));
  spec.attribute("worldToNDC", TypeDesc::TypeMatrix44, glm::value_ptr(camera.worldToNdc));
  spec.attribute("fracaleido:camera.position", TypeDesc::TypeVector, glm::value_ptr(camera.position));
  spec.attribute("fracaleido:camera.look_at", TypeDesc::TypeVector, glm::value_ptr(camera.lookAt));
  spec.attribute("fracaleido:camera.up", TypeDesc::TypeVector, glm::value_ptr(camera.up));
  spec.attribute("fracaleido:camera.fov", camera.fovDegrees);
  spec.attribute("fracaleido:camera.roll", camera.rollDegrees);
  spec.attribute("fracaleido:camera.aperture", camera.aperture);
  spec.attribute("fracaleido:camera.focus_distance", camera.focusDistance);
}

// PNG writes string attributes as text chunks; TIFF and JPEG drop unknown names, hence
// ImageDescription as well.
void addTextMetadata(ImageSpec& spec, const ImageMetadata& metadata, const char* colorSpace) {
  spec.attribute("DateTime", dateTime());
  spec.attribute("Software", "Fracaleido " + toolVersion(metadata));
  spec.attribute("ImageDescription", description(metadata));
  spec.attribute("fracaleido:colorSpace", colorSpace);
  spec.attribute("fracaleido:version", toolVersion(metadata));
  spec.attribute("fracaleido:timelineHash", metadata.timelineHash);
  spec.attribute("fracaleido:timeline", metadata.timelinePath);
  spec.attribute("fracaleido:frame", std::to_string(metadata.frame));
  spec.attribute("fracaleido:timeSeconds", shortestText(metadata.timeSeconds));
  if (metadata.fps > 0) spec.attribute("fracaleido:fps", shortestText(metadata.fps));
}

// ---- EXR: scene-linear, with AOVs --------------------------------------------------------

// One EXR channel: its name, its storage format, and where its values come from (element
// `offset` of every `stride` floats of `plane`).
struct ExrChannel {
  std::string_view name;
  TypeDesc format;
  const std::vector<float>* plane;
  size_t stride, offset;
};

// R G B A, then the channels of each AOV plane the frame has, as core/aovs.h's table lists
// them: in the order OIIO reads an EXR back (R G B A Z, the unlayered channels, the layers;
// OpenEXR stores them sorted by name whatever order they are written in), which keeps the
// written and the read-back ImageSpec identical.
std::vector<ExrChannel> exrChannels(const FrameBuffers& frame) {
  static_assert(kAovs[0].name == "Z", "exrSpec's z_channel is the first after R G B A");
  const TypeDesc h = TypeDesc::HALF, f = TypeDesc::FLOAT;
  std::vector<ExrChannel> channels = {{"R", h, &frame.rgba, 4, 0},
                                      {"G", h, &frame.rgba, 4, 1},
                                      {"B", h, &frame.rgba, 4, 2},
                                      {"A", h, &frame.rgba, 4, 3}};
  for (size_t row = 0; row < kAovs.size(); ++row) {
    if (frame.aovs[row].empty()) continue;
    const auto components = static_cast<size_t>(kAovs[row].components());
    for (size_t c = 0; c < components; ++c)
      channels.push_back({kAovs[row].channels[c], kAovs[row].precision == AovPrecision::Half ? h : f, &frame.aovs[row],
                          components, c});
  }
  return channels;
}

ImageSpec exrSpec(const FrameBuffers& frame, const std::vector<ExrChannel>& channels, const SceneColorSpace& colorSpace,
                  const ImageMetadata& metadata) {
  ImageSpec spec(frame.width, frame.height, static_cast<int>(channels.size()), TypeDesc::HALF);
  spec.channelnames.clear();
  spec.channelformats.clear();
  for (const ExrChannel& channel : channels) {
    spec.channelnames.emplace_back(channel.name);
    spec.channelformats.push_back(channel.format);
  }
  spec.alpha_channel = 3;
  spec.z_channel = 4;
  spec.attribute("compression", "zip");
  // The working space the renderer shades in (OIIO 2.4 drops oiio:ColorSpace from EXR, hence
  // our own attribute); no chromaticities when the config does not tell its primaries.
  if (colorSpace.chromaticities)
    spec.attribute("chromaticities", TypeDesc(TypeDesc::FLOAT, 8), colorSpace.chromaticities->data());
  spec.attribute("fracaleido:colorSpace", colorSpace.name);
  addTypedMetadata(spec, metadata);
  if (metadata.camera) addCameraMetadata(spec, *metadata.camera);
  return spec;
}

// Rows per EXR write: a multiple of the 16 scanlines a zip block holds, so the file has the
// blocks a single write would give, while the interleaved copy stays a band (a whole 4K frame's
// 16 channels were 530 MB, and OIIO's conversion to half as much again).
constexpr int kExrBandRows = 64;

// Rows first..first+rows-1 of every channel, interleaved per pixel, into `out`. OIIO converts
// each float to the channel's own format (half or float) while writing.
void interleaveExrRows(const FrameBuffers& frame, const std::vector<ExrChannel>& channels, int first, int rows,
                       std::vector<float>& out) {
  const size_t begin = static_cast<size_t>(first) * static_cast<size_t>(frame.width);
  const size_t pixels = static_cast<size_t>(rows) * static_cast<size_t>(frame.width), count = channels.size();
  out.resize(pixels * count);
  for (size_t i = 0; i < pixels; ++i)
    for (size_t c = 0; c < count; ++c)
      out[i * count + c] = (*channels[c].plane)[(begin + i) * channels[c].stride + channels[c].offset];
}

bool writeExrBands(OIIO::ImageOutput& out, const FrameBuffers& frame, const std::vector<ExrChannel>& channels) {
  std::vector<float> band;
  for (int first = 0; first < frame.height; first += kExrBandRows) {
    const int rows = std::min(kExrBandRows, frame.height - first);
    interleaveExrRows(frame, channels, first, rows, band);
    if (!out.write_scanlines(first, first + rows, 0, TypeDesc::FLOAT, band.data())) return false;
  }
  return true;
}

// ---- PNG / TIFF / JPEG: display-referred ---------------------------------------------------

// OIIO's names for the display encodings; PNG turns them into sRGB/cHRM or gAMA chunks.
const char* oiioColorSpace(DisplayEncoding encoding) {
  switch (encoding) {
    case DisplayEncoding::Srgb:
      return "sRGB";
    case DisplayEncoding::Bt1886:
      return "Gamma2.4";
    case DisplayEncoding::Other:
      return "";
  }
  return "";
}

// The pixels come display-encoded from toDisplayFrame (display_frame.h): the caller's OCIO
// display/view transform, applied once, then quantised (quantiseDisplayFrame).
ImageSpec displaySpec(const DisplayCodes& codes, ImageFormat format, const DisplayTransform& display,
                      const ImageMetadata& metadata) {
  ImageSpec spec(codes.width, codes.height, 3, codes.bits == 16 ? TypeDesc::UINT16 : TypeDesc::UINT8);
  if (*oiioColorSpace(display.encoding) != '\0') spec.attribute("oiio:ColorSpace", oiioColorSpace(display.encoding));
  // PNG rows through the Sub filter alone, not libpng's per-row choice among all five: much
  // faster for files about as large (docs/performance.md). 0x10 is libpng's PNG_FILTER_SUB.
  if (format == ImageFormat::Png) spec.attribute("png:filter", 0x10);
  if (format == ImageFormat::Jpeg) spec.attribute("compression", "jpeg:95");
  if (format == ImageFormat::Tiff) spec.attribute("compression", "zip");
  addTextMetadata(spec, metadata, display.colorSpace.c_str());
  return spec;
}

// ---- Writing -------------------------------------------------------------------------------

// Our own checked write of the encoded bytes: OIIO's writers do not all report a full disk
// (a PNG onto a full tmpfs came back "written" as an empty file), so they encode into memory
// and every byte reaches the disk through a write(2) whose result is checked.
void writeAllBytes(const fs::path& path, const std::vector<unsigned char>& bytes, const std::string& where) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw Failure(where + std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      throw Failure(where + std::strerror(error));
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) throw Failure(where + std::strerror(errno));
}

// TIFF through a memory proxy comes out broken in OIIO 2.4 ("missing required ImageLength"), so
// TIFF is written to the file and then proven complete by reading its header and last scanline.
void verifyWrittenFile(const fs::path& path, const ImageSpec& spec, const std::string& where) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw Failure(where + "the written file does not read back (disk full?): " + OIIO::geterror());
  const ImageSpec& got = in->spec();
  std::vector<float> row(static_cast<size_t>(got.width) * static_cast<size_t>(std::max(got.nchannels, 1)));
  const bool complete = got.width == spec.width && got.height == spec.height && got.nchannels == spec.nchannels &&
                        in->read_scanline(got.height - 1, 0, TypeDesc::FLOAT, row.data());
  if (!complete) throw Failure(where + "the written file is incomplete (disk full?)");
}

// `writePixels` hands the opened output its pixels (write_image, or scanlines band by band).
void writeWithOiio(const AtomicFile& file, ImageFormat format, const ImageSpec& spec,
                   const std::function<bool(OIIO::ImageOutput&)>& writePixels) {
  const std::string where = "cannot write '" + file.finalPath().string() + "': ";
  auto out = OIIO::ImageOutput::create(std::string(imageFormatInfo(format).oiioName));
  if (!out) throw Failure(where + OIIO::geterror());
  const bool viaMemory = format != ImageFormat::Tiff && out->supports("ioproxy");
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  // With a proxy set, the file name is only a label: the bytes go to memory.
  if ((viaMemory && !out->set_ioproxy(&memory)) || !out->open(file.tempPath().string(), spec))
    throw Failure(where + out->geterror());
  if (!writePixels(*out)) {
    const std::string error = out->geterror();
    out->close();
    throw Failure(where + error);
  }
  if (!out->close()) throw Failure(where + out->geterror());
  if (!viaMemory) {
    verifyWrittenFile(file.tempPath(), spec, where);
    return;
  }
  if (bytes.empty()) throw Failure(where + "the encoder produced no data");
  writeAllBytes(file.tempPath(), bytes, where);
}

// The codes of quantiseDisplayFrame as the file's pixels, `codes.bits` deep.
void writeDisplayCodes(const fs::path& path, ImageFormat format, const DisplayCodes& codes,
                       const DisplayTransform& display, const ImageMetadata& metadata) {
  AtomicFile file(path);  // removes its temporary file again if anything below throws
  const ImageSpec spec = displaySpec(codes, format, display, metadata);
  writeWithOiio(file, format, spec, [&](OIIO::ImageOutput& out) {
    return codes.bits == 16 ? out.write_image(TypeDesc::UINT16, codes.words.data())
                            : out.write_image(TypeDesc::UINT8, codes.bytes.data());
  });
  file.commit();
}

}  // namespace

void writeImage(const fs::path& path, const FrameBuffers& frame, const ImageWriteSettings& settings) {
  const ImageFormat format = imageFormatOrUsageError(path);
  checkDisplayBits(format, settings.displayBits);
  checkBufferSizes(frame, format);

  if (imageFormatInfo(format).sceneLinear) {
    AtomicFile file(path);  // removes its temporary file again if anything below throws
    const std::vector<ExrChannel> channels = exrChannels(frame);
    writeWithOiio(file, format, exrSpec(frame, channels, settings.sceneColorSpace, settings.metadata),
                  [&](OIIO::ImageOutput& out) { return writeExrBands(out, frame, channels); });
    file.commit();
  } else {
    writeDisplayImage(path, toDisplayFrame(frame, settings.backgroundLinear, settings.display), settings.display,
                      settings.displayBits, settings.metadata);
  }
}

void writeDisplayImage(const fs::path& path, const DisplayFrame& frame, const DisplayTransform& display,
                       int displayBits, const ImageMetadata& metadata) {
  const ImageFormat format = imageFormatOrUsageError(path);
  if (imageFormatInfo(format).sceneLinear)
    throw InternalError("writeDisplayImage: '" + path.string() + "' is scene-linear");
  checkDisplayBits(format, displayBits);
  if (frame.rgb.size() != frame.pixelCount() * 3)
    throw InternalError("writeDisplayImage: " + std::to_string(frame.rgb.size()) + " values for " +
                        std::to_string(frame.width) + "x" + std::to_string(frame.height) + " RGB");
  writeDisplayCodes(path, format, quantiseDisplayFrame(frame, displayBitsOf(format, displayBits)), display, metadata);
}

}  // namespace fracaleido::output
