// Per-frame costs of the end of the pipeline at the size of a frame given on the command line
// (the note asks for 720p): the colour transform (composite + OCIO display/view), the
// image writers and each video codec. Not a test: built on demand (EXCLUDE_FROM_ALL) and run by
// hand, because timings on a shared machine are for reading, not for asserting.
//
//   ninja -C build output_bench
//   build/app/fracaleido still timelines/devils-hedron.yaml --time 0 -o /tmp/hedron720.exr
//   build/tests/color/output_bench /tmp/hedron720.exr
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <vector>

#include "color/display_processor.h"
#include "output/image_reader.h"
#include "output/image_writer.h"
#include "output/video_writer.h"

namespace {

using namespace fracaleido;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double millisecondsOf(const std::function<void()>& work) {
  const Clock::time_point start = Clock::now();
  work();
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Median of `runs` timings.
double median(int runs, const std::function<void()>& work) {
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) times.push_back(millisecondsOf(work));
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

output::DisplayTransform transformFor(const std::string& display, const std::string& view) {
  const color::ColorConfig config = color::ColorConfig::builtin();
  color::DisplayRequest request;
  request.display = color::NamedSetting{display, color::SettingOrigin::fromFlag("--display")};
  request.view = color::NamedSetting{view, color::SettingOrigin::fromFlag("--view")};
  const color::DisplayProcessor processor(config, color::resolveDisplayView(config, request, color::OutputKind::Image));
  output::DisplayTransform transform;
  transform.encode = [processor](std::span<float> rgb) { processor.apply(rgb, 0.0f); };
  transform.colorSpace = processor.displayView().colorSpace;
  return transform;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: output_bench FRAME.exr\n");
    return 2;
  }
  FrameBuffers frame = output::readSceneLinearImage(argv[1]);
  frame.aovs[aov::kDepth].assign(frame.pixelCount(), 1.0f);
  frame.aovs[aov::kNormal].assign(frame.pixelCount() * 3, 0.0f);
  frame.aovs[aov::kSteps].assign(frame.pixelCount(), 10.0f);
  std::printf("frame %dx%d (%s)\n", frame.width, frame.height, argv[1]);

  std::printf("colour transform (composite + OCIO), median of 7:\n");
  for (const auto& [display, view] :
       {std::pair{"sRGB", "Standard"}, std::pair{"Rec.1886", "Standard"}, std::pair{"sRGB", "ACES 1.0 - SDR Video"}}) {
    const output::DisplayTransform transform = transformFor(display, view);
    std::printf("  %-9s %-22s %7.1f ms\n", display, view,
                median(7, [&] { output::toDisplayFrame(frame, glm::vec3(0.02f), transform); }));
  }

  const fs::path dir = fs::temp_directory_path() / "fracaleido-output-bench";
  fs::create_directories(dir);
  output::ImageWriteSettings settings;
  settings.display = transformFor("sRGB", "Standard");
  std::printf("image write (transform included for display formats), median of 5:\n");
  for (const auto& [name, bits] : {std::pair{"f.exr", 0}, std::pair{"f.png", 8}, std::pair{"f16.png", 16},
                                   std::pair{"f.tif", 0}, std::pair{"f.jpg", 0}}) {
    settings.displayBits = bits;
    const double ms = median(5, [&] { output::writeImage(dir / name, frame, settings); });
    std::printf("  %-8s %7.1f ms  %8.0f KB\n", name, ms, static_cast<double>(fs::file_size(dir / name)) / 1024.0);
  }

  // The same frame panning 6 px per frame, so that inter-frame codecs have motion to code.
  const output::DisplayFrame still =
      output::toDisplayFrame(frame, glm::vec3(0.02f), transformFor("Rec.1886", "Standard"));
  constexpr int kFrames = 48;
  std::printf("video, %d frames (pushFrame + finish, the encoder thread overlapping the caller):\n", kFrames);
  struct Codec {
    const char* file;
    output::VideoCodec codec;
  };
  for (const Codec& c :
       {Codec{"f.mp4", output::VideoCodec::H264}, Codec{"f.mov", output::VideoCodec::ProRes422Hq},
        Codec{"f4444.mov", output::VideoCodec::ProRes4444}, Codec{"f.mkv", output::VideoCodec::Ffv1}}) {
    output::VideoOptions options;
    options.width = frame.width;
    options.height = frame.height;
    options.fps = 24;
    options.codec = c.codec;
    const double ms = millisecondsOf([&] {
      output::VideoWriter writer(dir / c.file, options);
      for (int i = 0; i < kFrames; ++i) {
        output::DisplayFrame moved = still;
        std::rotate(moved.rgb.begin(), moved.rgb.begin() + 3 * 6 * i % static_cast<long>(moved.rgb.size()),
                    moved.rgb.end());
        writer.pushFrame(std::move(moved));
      }
      writer.finish();
    });
    const double megabits = static_cast<double>(fs::file_size(dir / c.file)) * 8 / 1e6 / (kFrames / 24.0);
    std::printf("  %-12s %7.1f ms/frame  %6.1f Mbit/s\n", output::videoCodecName(c.codec), ms / kFrames, megabits);
  }
  fs::remove_all(dir);
  return 0;
}
