// The camera as USD ASCII, written directly (Debian 12 has no USD library).
#include <cmath>
#include <cstdio>
#include <functional>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include "core/number_text.h"
#include "core/utf8.h"
#include "export/camera_files.h"
#include "output/atomic_file.h"

namespace fracaleido::exporting {
namespace {

// USD's lens and filmback are in tenths of a scene unit (the schema's definition, whatever
// metersPerUnit says): a filmback 24 tenths high (the number 35 mm film's height has in
// millimetres, which is what most tools show), the focal length that gives the field of view.
constexpr float kVerticalAperture = 24;

// A USD string literal: UTF-8, with quotes, backslashes and control characters escaped.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : validUtf8(s)) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + '"';
}

float focalLength(const CameraSample& sample) {
  return kVerticalAperture / (2.0f * std::tan(0.5f * glm::radians(sample.fovYDegrees)));
}

// The lens's diameter is focal length over f-number, both in scene units; 0 turns depth of field off.
float fStop(const CameraSample& sample) {
  return sample.aperture > 0 ? focalLength(sample) / 10.0f / (2.0f * sample.aperture) : 0.0f;
}

std::string matrixText(const glm::mat4& m) {
  std::string text = "(";
  for (int column = 0; column < 4; ++column) {  // glm's columns are USD's rows (camera_matrices.h)
    text += column ? ", (" : "(";
    for (int row = 0; row < 4; ++row) text += (row ? ", " : "") + shortestNumber(m[column][row]);
    text += ")";
  }
  return text + ")";
}

// `    TYPE NAME.timeSamples = { frame: value, ... }`
std::string timeSamples(const std::string& declaration, const CameraTrack& track,
                        const std::function<std::string(const CameraSample&)>& value) {
  std::string text = "    " + declaration + ".timeSamples = {\n";
  for (const CameraSample& sample : track.samples)
    text += "        " + std::to_string(sample.frame) + ": " + value(sample) + ",\n";
  return text + "    }\n";
}

}  // namespace

void writeUsdCamera(const std::filesystem::path& path, const CameraTrack& track) {
  const float aspect = static_cast<float>(track.resolution.x) / static_cast<float>(track.resolution.y);
  const std::string fps = shortestNumber(track.fps);
  std::string text = "#usda 1.0\n(\n";
  text += "    customLayerData = {\n";
  text += "        string generator = " + quoted(track.toolVersion) + "\n";
  text += "        string timeline = " + quoted(track.timelinePath) + "\n";
  text += "        string timelineHash = " + quoted(track.timelineHash) + "\n";
  text += "        int2 resolution = (" + std::to_string(track.resolution.x) + ", " +
          std::to_string(track.resolution.y) + ")\n";
  text += "    }\n";
  text += "    defaultPrim = \"camera\"\n";
  text += "    doc = \"The camera of a Fracaleido timeline, one time sample per frame (time code = frame)\"\n";
  text += "    endTimeCode = " + std::to_string(track.samples.back().frame) + "\n";
  text += "    framesPerSecond = " + fps + "\n";
  text += "    metersPerUnit = 1\n";
  text += "    startTimeCode = " + std::to_string(track.samples.front().frame) + "\n";
  text += "    timeCodesPerSecond = " + fps + "\n";
  text += std::string("    upAxis = \"") + (track.up == UpAxis::Z ? "Z" : "Y") + "\"\n";
  text += ")\n\n";
  text += "def Camera \"camera\"\n{\n";
  text += "    float2 clippingRange = (0.001, " + shortestNumber(track.farClip) + ")\n";
  text += timeSamples("float focalLength", track, [](const CameraSample& s) { return shortestNumber(focalLength(s)); });
  text +=
      timeSamples("float focusDistance", track, [](const CameraSample& s) { return shortestNumber(s.focusDistance); });
  text += timeSamples("float fStop", track, [](const CameraSample& s) { return shortestNumber(fStop(s)); });
  text += "    float horizontalAperture = " + shortestNumber(kVerticalAperture * aspect) + "\n";
  text += "    token projection = \"perspective\"\n";
  text += "    float verticalAperture = " + shortestNumber(kVerticalAperture) + "\n";
  text += timeSamples("matrix4d xformOp:transform", track,
                      [](const CameraSample& s) { return matrixText(s.cameraToWorld); });
  text += "    uniform token[] xformOpOrder = [\"xformOp:transform\"]\n";
  text += "}\n";
  output::writeTextFileAtomically(path, text);
}

}  // namespace fracaleido::exporting
