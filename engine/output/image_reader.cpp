#include "output/image_reader.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <vector>

#include "core/errors.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

int channelIndex(const ImageSpec& spec, const char* name) {
  const auto found = std::find(spec.channelnames.begin(), spec.channelnames.end(), name);
  return found == spec.channelnames.end() ? -1 : static_cast<int>(found - spec.channelnames.begin());
}

// R G B (A) of a file, as indices into its channels; A is -1 when absent.
std::array<int, 4> colorChannels(const ImageSpec& spec) {
  return {channelIndex(spec, "R"), channelIndex(spec, "G"), channelIndex(spec, "B"), channelIndex(spec, "A")};
}

std::unique_ptr<OIIO::ImageInput> openOrInputError(const fs::path& path) {
  if (!imageFormatForPath(path))
    throw InputError(FileLoc{path.string()}, "",
                     "cannot read image: unsupported extension '" + path.extension().string() + "' (expected " +
                         supportedImageExtensions() + ")");
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(FileLoc{path.string()}, "", "cannot read image: " + OIIO::geterror());
  return in;
}

// Every channel of the first subimage as float, interleaved. Failure on a read error (the
// header was fine when the sequence was checked, so this is a failure while working).
std::vector<float> readAllChannels(const fs::path& path, ImageSpec& spec) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw Failure("cannot read '" + path.string() + "': " + OIIO::geterror());
  spec = in->spec();
  std::vector<float> pixels(spec.image_pixels() * static_cast<size_t>(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, pixels.data()))
    throw Failure("cannot read '" + path.string() + "': " + in->geterror());
  return pixels;
}

}  // namespace

ImageInfo readImageInfo(const fs::path& path) {
  const auto in = openOrInputError(path);
  const ImageSpec& spec = in->spec();
  const std::array<int, 4> channels = colorChannels(spec);
  if (channels[0] < 0 || channels[1] < 0 || channels[2] < 0)
    throw InputError(FileLoc{path.string()}, "", "cannot read image: it has no R, G and B channels");
  // EXR holds it as a double, PNG's text chunks as text.
  const OIIO::ParamValue* fps = spec.find_attribute("fracaleido:fps");
  double rate = 0;
  if (fps && fps->type() == TypeDesc::DOUBLE) rate = fps->get<double>();
  if (fps && fps->type() == TypeDesc::STRING) rate = std::atof(fps->get_string().c_str());
  return {spec.width, spec.height, *imageFormatForPath(path), spec.get_string_attribute("fracaleido:colorSpace"),
          std::isfinite(rate) && rate > 0 ? rate : 0.0};
}

FrameBuffers readSceneLinearImage(const fs::path& path) {
  ImageSpec spec;
  const std::vector<float> pixels = readAllChannels(path, spec);
  const std::array<int, 4> channels = colorChannels(spec);
  FrameBuffers frame;
  frame.width = spec.width;
  frame.height = spec.height;
  frame.rgba.resize(frame.pixelCount() * 4);
  const auto stride = static_cast<size_t>(spec.nchannels);
  for (size_t i = 0; i < frame.pixelCount(); ++i)
    for (size_t c = 0; c < 4; ++c)
      frame.rgba[4 * i + c] = channels[c] < 0 ? 1.0f : pixels[i * stride + size_t(channels[c])];
  return frame;
}

DisplayFrame readDisplayImage(const fs::path& path) {
  ImageSpec spec;
  const std::vector<float> pixels = readAllChannels(path, spec);
  const std::array<int, 4> channels = colorChannels(spec);
  DisplayFrame frame{spec.width, spec.height, {}};
  frame.rgb.resize(frame.pixelCount() * 3);
  const auto stride = static_cast<size_t>(spec.nchannels);
  for (size_t i = 0; i < frame.pixelCount(); ++i)
    for (size_t c = 0; c < 3; ++c) frame.rgb[3 * i + c] = pixels[i * stride + size_t(channels[c])];
  return frame;
}

}  // namespace fracaleido::output
