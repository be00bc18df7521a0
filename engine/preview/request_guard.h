#pragma once
// Who may talk to the preview server (docs/preview.md, "Security"). A page on any other site
// can make the browser send requests to 127.0.0.1, and DNS rebinding can make a foreign name
// resolve there: so every request carries the session's token (in the URL once, then a cookie),
// its Host header names the address the server is bound to, and a POST's Origin is the page's
// own. Pure, so the rules are tested (and fuzzed) without a socket.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace fracaleido::preview {

inline constexpr size_t kMaxBodyBytes = 64 * 1024;  // an override or a write is a few hundred bytes

struct GuardSettings {
  std::string token;               // 32 hex digits
  std::vector<std::string> hosts;  // accepted Host headers: "127.0.0.1:8023", "localhost:8023"
  // Bound to every address (0.0.0.0, ::): also any Host that is an IP address (not a name, which
  // DNS could rebind) with this port, as a browser elsewhere on the network sends it.
  int anyAddressPort = 0;                   // 0: not bound so
  std::string cookie = "fracaleido_token";  // the cookie's name; cookies ignore ports, so a
                                            // session's name carries its port
};

struct RequestFacts {
  std::string_view method;      // "GET", "POST", ...
  std::string_view host;        // the Host header
  std::string_view origin;      // the Origin header ("" when absent)
  std::string_view queryToken;  // ?token=
  std::string_view cookies;     // the Cookie header
  size_t bodyBytes = 0;         // the Content-Length header (checked before the body is read)
};

enum class Verdict { Allow, NoToken, ForeignHost, ForeignOrigin, TooLarge };

Verdict checkRequest(const RequestFacts& request, const GuardSettings& settings);

// The value of the cookie `name` in a Cookie header ("a=1; fracaleido_token=ab12"), "" when none.
std::string_view cookieToken(std::string_view cookies, std::string_view name = "fracaleido_token");

// Whether `host` is an IPv4 address or a bracketed IPv6 one, followed by ":port".
bool isAddressWithPort(std::string_view host, int port);

// A fresh token: 128 bits from the system's random source, as 32 hex digits.
std::string newToken();

}  // namespace fracaleido::preview
