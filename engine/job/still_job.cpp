#include "job/still_job.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "core/errors.h"
#include "core/version.h"
#include "gpu/device_selection.h"
#include "job/camera_metadata.h"
#include "job/frame_spec.h"
#include "job/frame_states.h"
#include "job/render_session.h"
#include "job/time_flag.h"
#include "output/atomic_file.h"
#include "output/image_writer.h"
#include "timeline/timeline.h"

namespace fracaleido::job {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Everything about `-o` that can be refused before any work: the format, its bit depth and the folder.
void checkOutputPath(const std::filesystem::path& output, int displayBits) {
  output::checkDisplayBits(output::imageFormatOrUsageError(output), displayBits);
  output::checkOutputFolder(output.parent_path(), "-o");
}

// The frame on a device of its own, released on return: its images (0.8 GB at 4K, 1.3 GB
// with AOVs) are gone before the file's own buffers are allocated, not under them.
FrameBuffers renderOnDevice(const StillRequest& request, const timeline::Timeline& timeline, const FrameStates& states,
                            double& renderSeconds) {
  RenderSession session(request.device, {.aovs = output::writesAovs(*output::imageFormatForPath(request.output))});
  render::FrameRenderer& renderer = session.rendererFor(timeline, request.resolution.has_value(), states.frame);
  const Clock::time_point renderStart = Clock::now();
  FrameBuffers frame = renderer.render(states.frame, states.atSamples);
  renderSeconds = secondsSince(renderStart);
  return frame;
}

}  // namespace

std::optional<double> parseTimeFlag(const std::string& text) { return timeline::parseTimeSeconds(text); }

StillResult renderStill(const StillRequest& request) {
  const Clock::time_point start = Clock::now();
  // Bad input first, all of it, before a device is touched or a file is written.
  timeline::Timeline timeline = timeline::loadTimelineFile(request.timeline, request.overrides);
  if (request.resolution) timeline.output.resolution.value = *request.resolution;
  checkOutputPath(request.output, request.displayBits);
  const ColorSetup colors(request.color, &timeline, OutputKind::Image);

  StillResult result;
  for (const timeline::Warning& warning : timeline.warnings) result.warnings.push_back(warning.text());
  if (request.frame) {
    const int last = timeline::frameCount(timeline) - 1;
    if (*request.frame > last)
      throw UsageError("--frame", "frame " + std::to_string(*request.frame) +
                                      " is past the last frame of the timeline (" + std::to_string(last) + ")");
    result.timeSeconds = timeline::frameTime(timeline, *request.frame);
  } else {
    result.timeSeconds = *request.timeSeconds;
    checkTimeFlag(timeline, result.timeSeconds);
  }
  const FrameStates states = evaluateFrame(timeline, result.timeSeconds);
  const scene::FrameState& state = states.frame;
  result.frame = request.frame.value_or(state.frame);
  result.resolution = state.resolution;

  FrameBuffers frame = renderOnDevice(request, timeline, states, result.renderSeconds);
  colors.toWorkingSpace(frame);

  const output::ImageWriteSettings settings =
      imageWriteSettings(colors, state.background, state.exposure, request.displayBits,
                         {kVersion, timeline.contentHash, timeline.displayPath, result.frame, result.timeSeconds,
                          timeline.output.fps.value, cameraMetadata(state)});
  output::writeImage(request.output, frame, settings);
  result.totalSeconds = secondsSince(start);
  return result;
}

ValidationSummary validateTimelineFile(const std::filesystem::path& path,
                                       std::span<const timeline::Override> overrides) {
  const timeline::Timeline timeline = timeline::loadTimelineFile(path, overrides);
  timeline::validateTimeline(timeline);
  // The colour keys name things in an OCIO config: check them against the one a render would use.
  const ColorSetup colors({}, &timeline, OutputKind::Image);
  ValidationSummary summary;
  for (const timeline::Warning& warning : timeline.warnings) summary.warnings.push_back(warning.text());
  for (const timeline::Warning& warning : timeline::cameraPathWarnings(timeline))
    summary.warnings.push_back(warning.text());
  summary.frames = timeline::frameCount(timeline);
  summary.operators = static_cast<int>(timeline.fractal.operators.size());
  summary.durationSeconds = summary.frames / timeline.output.fps.value;
  return summary;
}

std::vector<std::string> describeDevices() {
  const std::vector<gpu::DeviceInfo> devices = gpu::listDevices();
  // Which one an automatic choice takes: the same selection the renderer uses.
  const int chosen = devices.empty() ? -1 : devices[gpu::selectDevice(devices, "")].index;
  std::vector<std::string> lines;
  for (const gpu::DeviceInfo& d : devices)
    lines.push_back(std::to_string(d.index) + ": " + d.name + " [" + d.type + ", Vulkan " + d.apiVersion + ", " +
                    d.driver + "]" + (d.index == chosen ? " (default)" : ""));
  return lines;
}

}  // namespace fracaleido::job
