// The preview server's door (preview/request_guard.h): each refusal, and the cookie's parsing.
#include "preview/request_guard.h"

#include <gtest/gtest.h>

#include <set>

namespace fracaleido::preview {
namespace {

const GuardSettings kSettings{"0123456789abcdef0123456789abcdef", {"127.0.0.1:8023", "localhost:8023"}};

RequestFacts good() {
  RequestFacts r;
  r.method = "GET";
  r.host = "127.0.0.1:8023";
  r.queryToken = "0123456789abcdef0123456789abcdef";
  return r;
}

}  // namespace

TEST(RequestGuard, TheTokenInTheUrlOrTheCookieLetsIn) {
  EXPECT_EQ(checkRequest(good(), kSettings), Verdict::Allow);
  RequestFacts cookie = good();
  cookie.queryToken = "";
  cookie.cookies = "theme=dark; fracaleido_token=0123456789abcdef0123456789abcdef; other=1";
  EXPECT_EQ(checkRequest(cookie, kSettings), Verdict::Allow);
  RequestFacts none = good();
  none.queryToken = "";
  EXPECT_EQ(checkRequest(none, kSettings), Verdict::NoToken);
  RequestFacts wrong = good();
  wrong.queryToken = "0123456789abcdef0123456789abcdee";
  EXPECT_EQ(checkRequest(wrong, kSettings), Verdict::NoToken);
  RequestFacts shorter = good();
  shorter.queryToken = "0123456789abcdef";
  EXPECT_EQ(checkRequest(shorter, kSettings), Verdict::NoToken);
  const GuardSettings emptyToken{"", kSettings.hosts};
  RequestFacts empty = good();
  empty.queryToken = "";
  EXPECT_EQ(checkRequest(empty, emptyToken), Verdict::NoToken) << "an empty token never matches";
}

TEST(RequestGuard, AForeignHostIsRefusedEvenWithTheToken) {
  // DNS rebinding: evil.example resolves to 127.0.0.1, the browser sends its own Host.
  for (const char* host : {"evil.example:8023", "127.0.0.1:8024", "127.0.0.1", "", "LOCALHOST:8023"}) {
    RequestFacts r = good();
    r.host = host;
    EXPECT_EQ(checkRequest(r, kSettings), Verdict::ForeignHost) << host;
  }
  RequestFacts local = good();
  local.host = "localhost:8023";
  EXPECT_EQ(checkRequest(local, kSettings), Verdict::Allow);
}

TEST(RequestGuard, APostNeedsThePagesOwnOrigin) {
  RequestFacts post = good();
  post.method = "POST";
  EXPECT_EQ(checkRequest(post, kSettings), Verdict::ForeignOrigin) << "no Origin at all";
  for (const char* origin : {"http://evil.example", "http://127.0.0.1:8024", "https://127.0.0.1:8023", "null"}) {
    post.origin = origin;
    EXPECT_EQ(checkRequest(post, kSettings), Verdict::ForeignOrigin) << origin;
  }
  post.origin = "http://127.0.0.1:8023";
  EXPECT_EQ(checkRequest(post, kSettings), Verdict::Allow);
  post.origin = "http://localhost:8023";
  EXPECT_EQ(checkRequest(post, kSettings), Verdict::ForeignOrigin) << "the page's origin is the host it came from";
  post.host = "localhost:8023";
  EXPECT_EQ(checkRequest(post, kSettings), Verdict::Allow);
}

TEST(RequestGuard, BoundToEveryAddressAnyIpWithThePortIsAHostButNoName) {
  GuardSettings any = kSettings;
  any.anyAddressPort = 8023;
  for (const char* host : {"192.168.1.20:8023", "10.0.0.1:8023", "[fe80::1]:8023", "[::1]:8023"}) {
    RequestFacts r = good();
    r.host = host;
    EXPECT_EQ(checkRequest(r, any), Verdict::Allow) << host;
    r.method = "POST";
    const std::string origin = std::string("http://") + host;  // RequestFacts only views it
    r.origin = origin;
    EXPECT_EQ(checkRequest(r, any), Verdict::Allow) << host;
  }
  for (const char* host : {"evil.example:8023", "192.168.1.20:8024", "192.168.1.256x:8023", "1.2.3:8023",
                           "1.2.3.4.5:8023", "[evil]:8023", "192.168.1.20"}) {
    RequestFacts r = good();
    r.host = host;
    EXPECT_EQ(checkRequest(r, any), Verdict::ForeignHost) << host;
  }
}

TEST(RequestGuard, EachSessionHasItsOwnCookie) {
  GuardSettings session = kSettings;
  session.cookie = "fracaleido_token_8023";
  RequestFacts r = good();
  r.queryToken = "";
  r.cookies = "fracaleido_token_8024=0123456789abcdef0123456789abcdef";
  EXPECT_EQ(checkRequest(r, session), Verdict::NoToken) << "another port's session";
  r.cookies = "fracaleido_token_8024=ffff; fracaleido_token_8023=0123456789abcdef0123456789abcdef";
  EXPECT_EQ(checkRequest(r, session), Verdict::Allow);
}

TEST(RequestGuard, ALargeBodyIsRefusedFirst) {
  RequestFacts big = good();
  big.bodyBytes = kMaxBodyBytes + 1;
  big.host = "evil.example";
  EXPECT_EQ(checkRequest(big, kSettings), Verdict::TooLarge);
}

TEST(RequestGuard, CookieTokenFindsOnlyItsOwnName) {
  EXPECT_EQ(cookieToken("fracaleido_token=abc"), "abc");
  EXPECT_EQ(cookieToken("a=1;fracaleido_token=abc;b=2"), "abc");
  EXPECT_EQ(cookieToken("xfracaleido_token=abc"), "");
  EXPECT_EQ(cookieToken("fracaleido_token"), "");
  EXPECT_EQ(cookieToken(""), "");
  EXPECT_EQ(cookieToken(";;; ;"), "");
}

TEST(RequestGuard, TokensAreFresh128BitHex) {
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) {
    const std::string token = newToken();
    EXPECT_EQ(token.size(), 32u);
    EXPECT_EQ(token.find_first_not_of("0123456789abcdef"), std::string::npos);
    seen.insert(token);
  }
  EXPECT_EQ(seen.size(), 100u);
}

}  // namespace fracaleido::preview
