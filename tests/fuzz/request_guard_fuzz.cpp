// libFuzzer target: the preview server's door (preview/request_guard.h) on any request facts.
// Input: lines method, Host, Origin, ?token=, Cookie; the rest's length is the body's. It must
// never let in a request without the token, with another Host, or (not a GET) another Origin.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "preview/request_guard.h"

using namespace fracaleido::preview;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> fields;
  size_t start = 0;
  while (fields.size() < 5) {
    const size_t end = text.find('\n', start);
    fields.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  fields.resize(5);
  const size_t body = start < text.size() && fields.size() == 5 ? (text.size() - start) * 1000 : 0;
  static const GuardSettings settings{"00112233445566778899aabbccddeeff", {"127.0.0.1:8023", "localhost:8023"}};
  const RequestFacts request{fields[0], fields[1], fields[2], fields[3], fields[4], body};
  const Verdict verdict = checkRequest(request, settings);
  if (verdict == Verdict::Allow) {
    const bool hostKnown = request.host == settings.hosts[0] || request.host == settings.hosts[1];
    const bool tokenGiven = request.queryToken == settings.token || cookieToken(request.cookies) == settings.token;
    const bool safe = request.method == "GET" || request.method == "HEAD";
    const bool ownOrigin = request.origin == "http://" + std::string(request.host);
    if (!hostKnown || !tokenGiven || (!safe && !ownOrigin) || body > kMaxBodyBytes) std::abort();
  }
  return 0;
}
