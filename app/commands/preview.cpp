#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <thread>

#include "commands/command.h"
#include "job/stop_signals.h"
#include "preview/preview_server.h"

namespace fracaleido::cli {
namespace {

struct PreviewCommandOptions {
  preview::PreviewOptions server;
  std::string resolution = "480x270";
  DeviceOptions device;
};

int runPreview(PreviewCommandOptions& options) {
  options.server.resolution = parseResolution(options.resolution);
  options.server.device = {options.device.device, options.device.validation};
  preview::PreviewServer server(options.server);
  std::printf("fracaleido preview: open %s\n(Ctrl-C stops it)\n", server.url().c_str());
  std::fflush(stdout);
  // Ctrl-C or SIGTERM: the server stops and the process ends as killed by the signal.
  // stop() does nothing until the server runs, so the watcher asks until run() has returned.
  const job::StopSignals signals;
  std::atomic<bool> finished = false;
  std::thread watcher([&] {
    while (!finished) {
      if (job::StopSignals::received() != 0) server.stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  server.run();
  finished = true;
  watcher.join();
  if (job::StopSignals::received() != 0) job::dieBy(job::StopSignals::received());
  return 0;
}

}  // namespace

Command addPreviewCommand(CLI::App& app) {
  auto options = std::make_shared<PreviewCommandOptions>();
  CLI::App* command =
      app.add_subcommand("preview", "A local page that renders the timeline as you edit it (docs/preview.md)");
  command->add_option("timeline", options->server.timeline, "Timeline YAML file")->required();
  command->add_option("--port", options->server.port, "TCP port (default 8023; 0: any free one)");
  command->add_option("--bind", options->server.bind, "Address to listen on (default 127.0.0.1: this machine only)");
  command->add_option("--resolution", options->resolution, "Preview size, WIDTHxHEIGHT (default 480x270)");
  addDeviceOptions(*command, options->device);
  return {command, [options] { return runPreview(*options); }};
}

}  // namespace fracaleido::cli
