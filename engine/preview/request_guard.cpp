#include "preview/request_guard.h"

#include <algorithm>
#include <random>

namespace fracaleido::preview {
namespace {

// Compares every byte whatever the first difference, so the time taken tells nothing.
bool sameSecret(std::string_view a, std::string_view b) {
  if (a.size() != b.size() || a.empty()) return false;
  unsigned char difference = 0;
  for (size_t i = 0; i < a.size(); ++i)
    difference |= static_cast<unsigned char>(static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(b[i]));
  return difference == 0;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view cookieToken(std::string_view cookies) {
  while (!cookies.empty()) {
    const size_t end = std::min(cookies.find(';'), cookies.size());
    const std::string_view pair = trim(cookies.substr(0, end));
    const size_t equals = pair.find('=');
    if (equals != std::string_view::npos && pair.substr(0, equals) == kTokenCookie) return pair.substr(equals + 1);
    cookies.remove_prefix(std::min(end + 1, cookies.size()));
  }
  return {};
}

Verdict checkRequest(const RequestFacts& request, const GuardSettings& settings) {
  if (request.bodyBytes > kMaxBodyBytes) return Verdict::TooLarge;
  if (std::find(settings.hosts.begin(), settings.hosts.end(), request.host) == settings.hosts.end())
    return Verdict::ForeignHost;
  if (!sameSecret(request.queryToken, settings.token) && !sameSecret(cookieToken(request.cookies), settings.token))
    return Verdict::NoToken;
  if (request.method != "GET" && request.method != "HEAD") {
    const bool own = std::any_of(settings.hosts.begin(), settings.hosts.end(),
                                 [&](const std::string& host) { return request.origin == "http://" + host; });
    if (!own) return Verdict::ForeignOrigin;
  }
  return Verdict::Allow;
}

std::string newToken() {
  std::random_device source;
  std::string token;
  const char* digits = "0123456789abcdef";
  for (int i = 0; i < 8; ++i) {
    const unsigned value = source();
    for (int k = 0; k < 4; ++k) token += digits[(value >> (4 * k)) & 0xF];
  }
  return token;
}

}  // namespace fracaleido::preview
