#include "preview/preview_server.h"

#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <glm/geometric.hpp>

#include "core/errors.h"
#include "core/json_text.h"
#include "core/number_text.h"
#include "fractal/distance_estimator.h"
#include "preview/file_watch.h"
#include "preview/page_html.h"
#include "preview/preview_document.h"
#include "preview/preview_renderer.h"
#include "preview/request_guard.h"

namespace fracaleido::preview {
namespace {

constexpr int kQuarter = 4;  // level 0 is a quarter of the preview size each way
// Playback renders this many frames ahead of the one just played, while no request waits.
constexpr int kFramesAhead = 3;

std::optional<double> timeParam(const httplib::Request& request) {
  if (!request.has_param("t")) return 0.0;
  try {
    size_t used = 0;
    const std::string text = request.get_param_value("t");
    const double t = std::stod(text, &used);
    if (used == text.size() && std::isfinite(t) && t >= 0) return t;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

void refuse(httplib::Response& response, int status, const std::string& message) {
  response.status = status;
  response.set_content("{\"error\": " + jsonString(message) + "}\n", "application/json");
}

std::string verdictText(Verdict verdict) {
  switch (verdict) {
    case Verdict::NoToken:
      return "no valid token: open the URL fracaleido preview printed";
    case Verdict::ForeignHost:
      return "the Host header does not name this server";
    case Verdict::ForeignOrigin:
      return "a request from another origin";
    case Verdict::TooLarge:
      return "the request is too large";
    case Verdict::Allow:
      break;
  }
  return "";
}

}  // namespace

struct PreviewServer::State {
  PreviewOptions options;
  GuardSettings guard;
  std::mutex mutex;  // the document and the device: one request at a time touches them
  PreviewDocument document;
  PreviewRenderer renderer;
  httplib::Server server;
  int port = 0;
  std::optional<FileWatch> watch;
  std::atomic<uint64_t> frameRequests{0};

  // Frames rendered ahead during playback (the page asks with play=1), at one size and
  // generation; a thread renders them while no request is waiting for the mutex, so a request
  // waits at most for one frame in progress.
  struct Ahead {
    uint64_t generation = 0;
    glm::ivec2 size{0};
    std::map<int, PreviewImage> frames;
    int next = -1;  // the next frame to render ahead, -1: none
    int last = -1;  // the last one
  };
  Ahead ahead;
  std::atomic<int> waiting{0};  // requests waiting for the mutex
  std::condition_variable aheadWake;
  bool stopping = false;
  std::thread aheadThread;

  explicit State(PreviewOptions o) : options(std::move(o)), document(options.timeline), renderer(options.device) {
    aheadThread = std::thread([this] { renderAhead(); });
  }
  ~State() {
    watch.reset();  // its thread locks and wakes through the members below
    {
      const std::lock_guard lock(mutex);
      stopping = true;
    }
    aheadWake.notify_all();
    aheadThread.join();
  }
  State(const State&) = delete;
  State& operator=(const State&) = delete;

  // The mutex for a request: counted while it waits, so the ahead thread yields to it, and
  // the ahead thread woken when it is done.
  class RequestLock {
   public:
    explicit RequestLock(State& state) : state_(state) {
      ++state_.waiting;
      lock_ = std::unique_lock(state_.mutex);
      --state_.waiting;
    }
    ~RequestLock() {
      lock_.unlock();
      state_.aheadWake.notify_all();
    }
    RequestLock(const RequestLock&) = delete;
    RequestLock& operator=(const RequestLock&) = delete;

   private:
    State& state_;
    std::unique_lock<std::mutex> lock_;
  };

  void renderAhead() {
    std::unique_lock lock(mutex);
    for (;;) {
      aheadWake.wait(lock, [&] { return stopping || (ahead.next >= 0 && waiting == 0); });
      if (stopping) return;
      const timeline::Timeline* timeline = document.timeline();
      if (!timeline || ahead.generation != document.generation()) {
        ahead.next = -1;
        continue;
      }
      const int frame = ahead.next;
      ahead.next = frame == ahead.last ? -1 : (frame + 1) % timeline::frameCount(*timeline);
      if (ahead.frames.count(frame)) continue;
      try {
        ahead.frames[frame] = renderer.render(*timeline, timeline::frameTime(*timeline, frame), ahead.size, 1);
      } catch (const std::exception&) {
        ahead.next = -1;  // the played request reports it when it gets there
      }
    }
  }

  // A played frame: from what was rendered ahead if it is there. Then the frames after it are
  // queued (the oldest dropped), wrapping round at the end as playback does.
  std::optional<PreviewImage> playedFrame(const timeline::Timeline& timeline, int frame, glm::ivec2 size) {
    if (ahead.generation != document.generation() || ahead.size != size) {
      ahead = Ahead{};
      ahead.generation = document.generation();
      ahead.size = size;
    }
    std::optional<PreviewImage> image;
    if (auto node = ahead.frames.extract(frame); node && !node.mapped().rgb.empty()) image = std::move(node.mapped());
    // Only the frames after this one stay (fewer than kFramesAhead in a short timeline: the
    // played frame never comes round again in its own queue).
    const int count = timeline::frameCount(timeline);
    const int queued = std::min(kFramesAhead, count - 1);
    std::map<int, PreviewImage> kept;
    for (int k = 1; k <= queued; ++k) {
      const int f = (frame + k) % count;
      if (auto node = ahead.frames.extract(f)) kept.insert(std::move(node));
    }
    ahead.frames = std::move(kept);
    ahead.next = queued > 0 ? (frame + 1) % count : -1;
    ahead.last = (frame + queued) % count;
    return image;
  }

  std::string stateJson(double t) {
    std::string json = "{\n";
    json += "  \"generation\": " + std::to_string(document.generation()) + ",\n";
    json += "  \"file\": " + jsonString(document.file().string()) + ",\n";
    json += "  \"error\": " + jsonString(document.error()) + ",\n";
    json += "  \"preview\": [" + std::to_string(options.resolution.x) + ", " + std::to_string(options.resolution.y) +
            "],\n";
    json += "  \"overrides\": [";
    for (size_t i = 0; i < document.overrides().size(); ++i) {
      const timeline::Override& o = document.overrides()[i];
      json +=
          std::string(i ? ", " : "") + "{\"path\": " + jsonString(o.path) + ", \"value\": " + jsonString(o.value) + "}";
    }
    json += "],\n";
    const timeline::Timeline* timeline = document.timeline();
    if (!timeline) return json + "  \"fps\": 0,\n  \"frames\": 0,\n  \"values\": null\n}\n";
    // A save can shorten the timeline under the page's feet: the last frame then.
    if (timeline::isPastTheLastFrame(*timeline, t))
      t = timeline::frameTime(*timeline, timeline::frameCount(*timeline) - 1);
    json += "  \"fps\": " + shortestNumber(timeline->output.fps.value) + ",\n";
    json += "  \"frames\": " + std::to_string(timeline::frameCount(*timeline)) + ",\n";
    json += "  \"samples\": " + std::to_string(timeline->render.samples.value) + ",\n";
    json += "  \"keys\": [";
    for (size_t i = 0; i < timeline->keys.size(); ++i)
      json += std::string(i ? ", " : "") + "{\"track\": " + jsonString(timeline->keys[i].track) +
              ", \"time\": " + shortestNumber(timeline->keys[i].timeSeconds) + "}";
    json += "],\n";
    try {
      json += "  \"values\": " + timeline::evaluatedJson(*timeline, t) + "}\n";
    } catch (const InputError& e) {
      json += "  \"values\": null,\n  \"timeError\": " + jsonString(e.what()) + "\n}\n";
    }
    return json;
  }

  // The camera path for the page's views from above and from the side: the position and look_at
  // at every frame (every n-th past 2000), the axis the camera's up points along at time 0, and
  // the path-safety stretches. Made once per generation (the safety check costs a DE per sample).
  std::optional<std::pair<uint64_t, std::string>> pathCache;

  std::string pathJson() {
    const timeline::Timeline* timeline = document.timeline();
    if (!timeline) return "";
    if (pathCache && pathCache->first == document.generation()) return pathCache->second;
    const int frames = timeline::frameCount(*timeline);
    const int step = std::max(1, (frames + 1999) / 2000);
    const auto vec = [](const glm::vec3& v) {
      return "[" + shortestNumber(v.x) + ", " + shortestNumber(v.y) + ", " + shortestNumber(v.z) + "]";
    };
    std::string positions, lookAts;
    int up = 1;
    for (int f = 0; f < frames; f += step) {
      const scene::FrameState state = timeline::evaluate(*timeline, timeline::frameTime(*timeline, f));
      if (f == 0) {
        const glm::vec3 a = glm::abs(state.camera.up);
        up = a.z >= a.x && a.z >= a.y ? 2 : a.y >= a.x ? 1 : 0;
      }
      positions += (f ? ", " : "") + vec(state.camera.position);
      lookAts += (f ? ", " : "") + vec(state.camera.lookAt);
    }
    std::string warnings;
    for (const timeline::PathStretch& p : timeline::cameraPathStretches(*timeline))
      warnings += std::string(warnings.empty() ? "" : ", ") + "{\"first\": " + std::to_string(p.firstFrame) +
                  ", \"last\": " + std::to_string(p.lastFrame) + ", \"closest\": " + shortestNumber(p.closestTime) +
                  ", \"inside\": " + (p.inside ? "true" : "false") + ", \"text\": " + jsonString(p.warning.text()) +
                  "}";
    std::string json = "{\"generation\": " + std::to_string(document.generation()) +
                       ", \"frames\": " + std::to_string(frames) + ", \"step\": " + std::to_string(step) +
                       ", \"up\": " + std::to_string(up) + ",\n \"positions\": [" + positions + "],\n \"lookAts\": [" +
                       lookAts + "],\n \"warnings\": [" + warnings + "]}\n";
    pathCache = {document.generation(), json};
    return json;
  }

  // Runs an edit of the file; its refusals become the page's messages.
  void editFile(httplib::Response& response, const std::function<void()>& edit) {
    try {
      edit();
    } catch (const Conflict& e) {
      return refuse(response, 409, e.what());
    } catch (const InputError& e) {
      return refuse(response, 400, e.what());
    } catch (const UsageError& e) {
      return refuse(response, 400, e.what());
    } catch (const Failure& e) {
      return refuse(response, 500, e.what());
    }
    response.set_content("{\"generation\": " + std::to_string(document.generation()) + "}\n", "application/json");
  }

  void routes() {
    server.set_payload_max_length(kMaxBodyBytes);
    server.set_pre_routing_handler([this](const httplib::Request& request, httplib::Response& response) {
      const std::string host = request.get_header_value("Host");
      const std::string origin = request.get_header_value("Origin");
      const std::string cookies = request.get_header_value("Cookie");
      const std::string token = request.get_param_value("token");
      // The guard runs before the body is read: its size is the one the client announces.
      size_t length = 0;
      try {
        length = request.has_header("Content-Length") ? std::stoull(request.get_header_value("Content-Length")) : 0;
      } catch (const std::exception&) {
        length = kMaxBodyBytes + 1;  // a length that is no number is refused as too large
      }
      const Verdict verdict = checkRequest({request.method, host, origin, token, cookies, length}, guard);
      if (verdict == Verdict::Allow) return httplib::Server::HandlerResponse::Unhandled;
      refuse(response, verdict == Verdict::TooLarge ? 413 : 403, verdictText(verdict));
      return httplib::Server::HandlerResponse::Handled;
    });
    server.Get("/", [this](const httplib::Request&, httplib::Response& response) {
      response.set_header("Set-Cookie", guard.cookie + "=" + guard.token + "; Path=/; HttpOnly; SameSite=Strict");
      response.set_header("Cache-Control", "no-store");
      response.set_header("Content-Security-Policy",
                          "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
                          "connect-src 'self'; img-src 'self' data:; frame-ancestors 'none'");
      response.set_content(std::string(pageHtml()), "text/html; charset=utf-8");
    });
    server.Get("/api/version", [this](const httplib::Request&, httplib::Response& response) {
      const RequestLock lock(*this);
      const size_t ready = ahead.generation == document.generation() ? ahead.frames.size() : 0;
      response.set_content(
          "{\"generation\": " + std::to_string(document.generation()) + ", \"ahead\": " + std::to_string(ready) + "}\n",
          "application/json");
    });
    server.Get("/api/state", [this](const httplib::Request& request, httplib::Response& response) {
      const std::optional<double> t = timeParam(request);
      if (!t) return refuse(response, 400, "t: expected seconds, a number >= 0");
      const RequestLock lock(*this);
      response.set_content(stateJson(*t), "application/json");
    });
    server.Get("/api/frame", [this](const httplib::Request& request, httplib::Response& response) {
      const std::optional<double> t = timeParam(request);
      if (!t) return refuse(response, 400, "t: expected seconds, a number >= 0");
      const std::string level = request.get_param_value("level");
      if (level != "0" && level != "1" && level != "2") return refuse(response, 400, "level: expected 0, 1 or 2");
      const bool played = request.get_param_value("play") == "1" && level == "1";
      const uint64_t ticket = ++frameRequests;
      const RequestLock lock(*this);
      // Scrubbing asks faster than pictures come: only the newest request is worth its render.
      if (ticket != frameRequests) return refuse(response, 409, "superseded by a newer request");
      if (request.has_param("generation") &&
          request.get_param_value("generation") != std::to_string(document.generation()))
        return refuse(response, 409, "the timeline changed since");
      const timeline::Timeline* timeline = document.timeline();
      if (!timeline) return refuse(response, 409, document.error());
      if (timeline::isPastTheLastFrame(*timeline, *t)) return refuse(response, 400, "t: past the last frame");
      const glm::ivec2 size =
          level == "0" ? glm::max(options.resolution / kQuarter, glm::ivec2(1)) : options.resolution;
      const int samples = level == "2" ? std::clamp(timeline->render.samples.value, 1, 64) : 1;
      try {
        std::optional<PreviewImage> ready;
        // The frame showing t, as everywhere (floor); only a time on the frame grid is one of them.
        const int frame = static_cast<int>(std::floor(*t * timeline->output.fps.value + 1e-9));
        if (played && std::abs(timeline::frameTime(*timeline, frame) - *t) < 1e-9)
          ready = playedFrame(*timeline, frame, size);
        response.set_header("X-Ahead", ready ? "1" : "0");
        PreviewImage image = ready ? std::move(*ready) : renderer.render(*timeline, *t, size, samples);
        response.set_header("X-Width", std::to_string(image.width));
        response.set_header("X-Height", std::to_string(image.height));
        response.set_header("X-Render-Ms", shortestNumber(std::round(image.renderSeconds * 1e4) / 10));
        response.set_header("X-Compiled", image.compiled ? "1" : "0");
        response.set_header("X-Generation", std::to_string(document.generation()));
        response.set_content(std::string(image.rgb.begin(), image.rgb.end()), "application/octet-stream");
      } catch (const InputError& e) {
        refuse(response, 422, e.what());
      } catch (const Failure& e) {
        refuse(response, 500, e.what());
      }
    });
    server.Post("/api/override", [this](const httplib::Request& request, httplib::Response& response) {
      // path=P&value=V, any number of times (path alone: remove that override).
      const size_t paths = request.get_param_value_count("path");
      if (paths == 0) return refuse(response, 400, "path: missing");
      const size_t values = request.get_param_value_count("value");
      if (values != paths && !(paths == 1 && values == 0))
        return refuse(response, 400, "expected a value for each path");
      std::vector<std::pair<std::string, std::optional<std::string>>> changes;
      for (size_t i = 0; i < paths; ++i)
        changes.emplace_back(request.get_param_value("path", i),
                             values ? std::optional(request.get_param_value("value", i)) : std::nullopt);
      const RequestLock lock(*this);
      try {
        document.setOverrides(changes);
      } catch (const InputError& e) {
        return refuse(response, 400, e.what());
      } catch (const UsageError& e) {
        return refuse(response, 400, e.what());
      }
      response.set_content("{\"generation\": " + std::to_string(document.generation()) + "}\n", "application/json");
    });
    // For the page's dolly: how far the camera is from the fractal (the CPU DE) and its target.
    server.Get("/api/distance", [this](const httplib::Request& request, httplib::Response& response) {
      const std::optional<double> t = timeParam(request);
      if (!t) return refuse(response, 400, "t: expected seconds, a number >= 0");
      const RequestLock lock(*this);
      const timeline::Timeline* timeline = document.timeline();
      if (!timeline) return refuse(response, 409, document.error());
      try {
        const scene::FrameState state = timeline::evaluate(
            *timeline, std::min(*t, timeline::frameTime(*timeline, timeline::frameCount(*timeline) - 1)));
        const float distance = fractal::DistanceEstimator(state.fractal)(state.camera.position);
        response.set_content("{\"distance\": " + shortestNumber(distance) + ", \"target\": " +
                                 shortestNumber(glm::distance(state.camera.position, state.camera.lookAt)) + "}\n",
                             "application/json");
      } catch (const InputError& e) {
        refuse(response, 422, e.what());
      }
    });
    server.Get("/api/path", [this](const httplib::Request&, httplib::Response& response) {
      const RequestLock lock(*this);
      if (!document.timeline()) return refuse(response, 409, document.error());
      try {
        response.set_content(pathJson(), "application/json");
      } catch (const InputError& e) {
        refuse(response, 422, e.what());
      }
    });
    server.Post("/api/write", [this](const httplib::Request&, httplib::Response& response) {
      const RequestLock lock(*this);
      editFile(response, [&] { document.writeOverridesToFile(); });
    });
    server.Post("/api/key", [this](const httplib::Request& request, httplib::Response& response) {
      const std::optional<double> t = timeParam(request);
      if (!t || !request.has_param("path") || !request.has_param("value"))
        return refuse(response, 400, "expected path, value and t");
      const RequestLock lock(*this);
      editFile(response, [&] {
        document.addKeyToFile(request.get_param_value("path"), *t, request.get_param_value("value"),
                              request.get_param_value("make_track") == "1");
      });
    });
    server.Post("/api/reset", [this](const httplib::Request&, httplib::Response& response) {
      const RequestLock lock(*this);
      document.clearOverrides();
      response.set_content("{\"generation\": " + std::to_string(document.generation()) + "}\n", "application/json");
    });
  }
};

PreviewServer::PreviewServer(PreviewOptions options) : state_(std::make_unique<State>(std::move(options))) {
  State& s = *state_;
  s.guard.token = s.options.token.empty() ? newToken() : s.options.token;
  s.routes();
  // SO_REUSEADDR alone: httplib's default adds SO_REUSEPORT, with which a second preview on the
  // same port binds too and the kernel shares the connections between them.
  s.server.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  if (s.options.port == 0) {
    s.port = s.server.bind_to_any_port(s.options.bind);
  } else {
    s.port = s.server.bind_to_port(s.options.bind, s.options.port) ? s.options.port : -1;
  }
  if (s.port < 0)
    throw UsageError(s.options.port == 0 ? "--bind" : "--port", "cannot listen on " + s.options.bind + ":" +
                                                                    std::to_string(s.options.port) +
                                                                    " (taken, or not an address of this machine)");
  const std::string port = std::to_string(s.port);
  const std::string& bind = s.options.bind;
  const bool anyAddress = bind == "0.0.0.0" || bind == "::";
  s.guard.hosts = {(bind.find(':') != std::string::npos ? "[" + bind + "]" : bind) + ":" + port};
  if (bind == "127.0.0.1" || bind == "::1" || anyAddress) s.guard.hosts.push_back("localhost:" + port);
  if (anyAddress) s.guard.anyAddressPort = s.port;
  s.guard.cookie = "fracaleido_token_" + port;
  s.watch.emplace(s.options.timeline, [&s] {
    const State::RequestLock lock(s);
    s.document.reload();
  });
}

PreviewServer::~PreviewServer() = default;

int PreviewServer::port() const { return state_->port; }

std::string PreviewServer::url() const {
  // Any address: the page is opened on this machine; an IPv6 address goes in brackets.
  const std::string& bind = state_->options.bind;
  const std::string host = bind == "0.0.0.0" || bind == "::"     ? "127.0.0.1"
                           : bind.find(':') != std::string::npos ? "[" + bind + "]"
                                                                 : bind;
  return "http://" + host + ":" + std::to_string(state_->port) + "/?token=" + state_->guard.token;
}

void PreviewServer::run() { state_->server.listen_after_bind(); }

void PreviewServer::stop() { state_->server.stop(); }

}  // namespace fracaleido::preview
