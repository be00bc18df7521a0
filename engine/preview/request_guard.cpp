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

std::string_view cookieToken(std::string_view cookies, std::string_view name) {
  while (!cookies.empty()) {
    const size_t end = std::min(cookies.find(';'), cookies.size());
    const std::string_view pair = trim(cookies.substr(0, end));
    const size_t equals = pair.find('=');
    if (equals != std::string_view::npos && pair.substr(0, equals) == name) return pair.substr(equals + 1);
    cookies.remove_prefix(std::min(end + 1, cookies.size()));
  }
  return {};
}

bool isAddressWithPort(std::string_view host, int port) {
  const std::string suffix = ":" + std::to_string(port);
  if (host.size() <= suffix.size() || host.substr(host.size() - suffix.size()) != suffix) return false;
  const std::string_view address = host.substr(0, host.size() - suffix.size());
  if (address.size() > 2 && address.front() == '[' && address.back() == ']')
    return address.substr(1, address.size() - 2).find_first_not_of("0123456789abcdefABCDEF:.") ==
           std::string_view::npos;
  int dots = 0, digits = 0;
  for (const char c : address) {
    if (c == '.') {
      if (digits == 0) return false;
      ++dots;
      digits = 0;
    } else if (c >= '0' && c <= '9' && ++digits <= 3) {
    } else {
      return false;
    }
  }
  return dots == 3 && digits > 0;
}

namespace {

bool knownHost(std::string_view host, const GuardSettings& settings) {
  if (std::find(settings.hosts.begin(), settings.hosts.end(), host) != settings.hosts.end()) return true;
  return settings.anyAddressPort > 0 && isAddressWithPort(host, settings.anyAddressPort);
}

}  // namespace

Verdict checkRequest(const RequestFacts& request, const GuardSettings& settings) {
  if (request.bodyBytes > kMaxBodyBytes) return Verdict::TooLarge;
  if (!knownHost(request.host, settings)) return Verdict::ForeignHost;
  if (!sameSecret(request.queryToken, settings.token) &&
      !sameSecret(cookieToken(request.cookies, settings.cookie), settings.token))
    return Verdict::NoToken;
  // A POST from the page itself: its origin is the host it was loaded from, this request's.
  if (request.method != "GET" && request.method != "HEAD") {
    const std::string_view prefix = "http://";
    if (request.origin.substr(0, prefix.size()) != prefix || request.origin.substr(prefix.size()) != request.host)
      return Verdict::ForeignOrigin;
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
