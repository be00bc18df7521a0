// libFuzzer target: the preview server's request handlers, through its real socket. Each input
// is raw HTTP sent to a running `fracaleido preview` server (on lavapipe, a 16x9 picture), with
// TOKEN in the input replaced by the session's token and HOST by its address, so the fuzzer gets
// past the door and into every route: state, frames, overrides, path, write, key, reset. Beyond
// crashes and sanitizer reports it checks that the answer is HTTP and that a request that never
// names the token is never answered 200.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <thread>

#include "preview/preview_server.h"

namespace {

using fracaleido::preview::PreviewOptions;
using fracaleido::preview::PreviewServer;

const std::string kToken = "00112233445566778899aabbccddeeff";
const std::string kTimeline = R"(version: 1
output: {resolution: [16, 9], fps: 4, frames: 4}
render: {max_steps: 24, samples: 2}
fractal:
  iterations: 4
  scale: {keys: [{time: 0, value: 2}, {time: 1, value: 1.9}]}
  operators: [{box_fold: {limit: 1}}, {sphere_fold: {}}]
camera: {position: [0, 0, 4]}
)";

struct Server {
  std::filesystem::path folder;
  std::unique_ptr<PreviewServer> server;
  std::thread thread;
  std::string host;

  Server() {
    folder = std::filesystem::temp_directory_path() / ("fracaleido-preview-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "t.yaml") << kTimeline;
    PreviewOptions options;
    options.timeline = folder / "t.yaml";
    options.port = 0;
    options.resolution = {16, 9};
    options.token = kToken;
    server = std::make_unique<PreviewServer>(options);
    host = "127.0.0.1:" + std::to_string(server->port());
    thread = std::thread([this] { server->run(); });
  }
};

Server* theServer = nullptr;

// Sends the request, closes the sending side, and reads the answer until the server closes
// (or 3 s pass).
std::string exchange(const std::string& request) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) std::abort();
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(theServer->server->port()));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval timeout{3, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  // Closed with a reset, so thousands of inputs a second leave no TIME_WAIT ports behind.
  const linger reset{1, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_LINGER, &reset, sizeof reset);
  int tries = 0;
  while (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    if (++tries == 100) {
      std::perror("preview_request_fuzz: the server no longer accepts connections");
      std::abort();
    }
    ::usleep(10000);
  }
  for (size_t sent = 0; sent < request.size();) {
    const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may close early on a request it refuses
    sent += static_cast<size_t>(n);
  }
  ::shutdown(fd, SHUT_WR);
  std::string answer;
  char buffer[4096];
  for (ssize_t n; (n = ::recv(fd, buffer, sizeof buffer, 0)) > 0;) answer.append(buffer, static_cast<size_t>(n));
  ::close(fd);
  return answer;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace

// Mesa's llvmpipe keeps process-lifetime allocations (the ASan phase turns leak checks off for
// the same reason); this target's findings are crashes, sanitizer reports and broken answers.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  theServer = new Server();  // lives for the process: the fuzzer exits without unwinding it
  std::atexit([] { std::filesystem::remove_all(theServer->folder); });
  // The first picture compiles the shaders: outside any input's time limit.
  exchange("GET /api/frame?t=0&level=1&token=" + kToken + " HTTP/1.1\r\nHost: " + theServer->host + "\r\n\r\n");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16384) return -1;  // the server's own limits are tested at 64 KiB elsewhere
  std::string request(reinterpret_cast<const char*>(data), size);
  request = replaceAll(replaceAll(request, "TOKEN", kToken), "HOST", theServer->host);
  const std::string answer = exchange(request);
  if (!answer.empty() && answer.rfind("HTTP/1.1 ", 0) != 0) std::abort();  // not HTTP
  if (request.find(kToken) == std::string::npos && answer.rfind("HTTP/1.1 200", 0) == 0) std::abort();
  // Each input meets the same file and no overrides (a finding then reproduces from its input
  // alone, and a costly value one input set does not slow every later one). Only a POST changes them.
  if (request.find("POST") != std::string::npos) {
    const std::filesystem::path file = theServer->folder / "t.yaml";
    std::ifstream in(file);
    const std::string now((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (now != kTimeline) std::ofstream(file) << kTimeline;
    exchange("POST /api/reset?token=" + kToken + " HTTP/1.1\r\nHost: " + theServer->host + "\r\nOrigin: http://" +
             theServer->host + "\r\nContent-Length: 0\r\n\r\n");  // re-reads the file, drops the overrides
  }
  return 0;
}
