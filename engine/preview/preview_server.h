#pragma once
// `fracaleido preview`: an HTTP server in the process (cpp-httplib) serving one page, embedded
// in the binary, that shows the timeline's frame at the scrubbed time, refining it, plays it,
// lists its values and takes overrides; the file is watched and re-read on every save
// (docs/preview.md). The API the page uses:
//   GET  /?token=T           the page (and the session cookie)
//   GET  /api/version        {"generation": N, "ahead": K}: N changes on every save, reload or
//                            override; K frames are rendered ahead for playback
//   GET  /api/state?t=S      the file, its error, frames, fps, keys, overrides and eval's values at S
//   GET  /api/frame?t=S&level=L&generation=N   8-bit RGB, X-Width and X-Height headers;
//                            level 0 quarter size and 1 sample, 1 full size and 1 sample, 2 the
//                            timeline's samples; 409 when N is not the current generation;
//                            &play=1 (level 1): playback, served from the frames rendered ahead
//                            (X-Ahead: 1), and the next ones queued
//   POST /api/override       form path=P&value=V, repeatable (one path, no value: remove it); 400
//                            with the message
//   GET  /api/distance?t=S   {"distance": the DE at the camera, "target": |look_at - position|}
//   GET  /api/path           the camera's position and look_at per frame, the up axis, and the
//                            path-safety stretches {first, last, closest, inside, text}
//   POST /api/reset          every override removed
//   POST /api/write          the overrides written into the file (only their values' text), then
//                            removed; 409 when the file changed on disk since it was read
//   POST /api/key            form path=P&value=V&t=S[&make_track=1]: a key at S in the file's track
#include <filesystem>
#include <memory>
#include <string>

#include <glm/vec2.hpp>

#include "job/still_job.h"

namespace fracaleido::preview {

struct PreviewOptions {
  std::filesystem::path timeline;
  std::string bind = "127.0.0.1";
  int port = 8023;                  // 0: any free port
  glm::ivec2 resolution{480, 270};  // the full preview size
  job::DeviceChoice device;
  std::string token;  // "": a new random one
};

class PreviewServer {
 public:
  // Reads the timeline, opens the device, binds the port. UsageError("--port", ...) when the
  // port is taken, ("--bind", ...) for an address that cannot be bound; Failure for the device.
  explicit PreviewServer(PreviewOptions options);
  ~PreviewServer();

  int port() const;
  std::string url() const;  // http://ADDRESS:PORT/?token=T
  // Serves until stop() (from another thread or a signal handler's thread).
  void run();
  void stop();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fracaleido::preview
