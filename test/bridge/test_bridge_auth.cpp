// The bridge's authentication core (auth.hpp): constant-time comparison, where a token is
// taken from, and the per-address rate limiting of failed attempts.
#include <gtest/gtest.h>

#include "orchard_nav/bridge/auth.hpp"

namespace orchard_nav::bridge {
namespace {

using namespace std::chrono_literals;
const std::string kToken = "0123456789abcdef-token";

TEST(BridgeAuth, ConstantTimeEqualIsPlainEquality) {
  EXPECT_TRUE(constantTimeEqual(kToken, kToken));
  EXPECT_FALSE(constantTimeEqual(kToken, kToken + "x"));
  EXPECT_FALSE(constantTimeEqual(kToken, "1" + kToken.substr(1)));
  EXPECT_FALSE(constantTimeEqual(kToken, ""));
  EXPECT_FALSE(constantTimeEqual("", kToken));
  EXPECT_TRUE(constantTimeEqual("", ""));
  // A prefix differs in length only: still unequal.
  EXPECT_FALSE(constantTimeEqual(kToken.substr(0, 5), kToken));
}

TEST(BridgeAuth, TokenFromHeaderThenQueryThenCookie) {
  EXPECT_EQ(presentedToken("Bearer abc", "/?token=q", "orchard_nav_token=c"), "abc");
  EXPECT_EQ(presentedToken("", "/?a=1&token=q%2Dx", "orchard_nav_token=c"), "q-x");
  EXPECT_EQ(presentedToken("", "/", "theme=dark; orchard_nav_token=c1"), "c1");
  EXPECT_EQ(presentedToken("Basic xyz", "/", ""), std::nullopt);
  EXPECT_EQ(presentedToken("", "/?tokens=1", "other=2"), std::nullopt);
  EXPECT_EQ(formToken("token=a%20b"), "a b");
  EXPECT_EQ(formToken("x=1"), std::nullopt);
}

TEST(BridgeAuth, DisabledAcceptsEverything) {
  Authenticator off("");
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(off.check("1.2.3.4", std::nullopt), Authenticator::Verdict::kAccepted);
}

TEST(BridgeAuth, WrongTokensLockTheAddressOutThenItRecovers) {
  AuthPolicy policy;
  policy.max_failures = 3;
  policy.window = 60s;
  policy.lockout = 30s;
  Authenticator auth(kToken, policy);
  const auto t0 = Authenticator::Clock::now();
  EXPECT_EQ(auth.check("10.0.0.9", kToken, t0), Authenticator::Verdict::kAccepted);
  // A missing credential is refused but not counted.
  EXPECT_EQ(auth.check("10.0.0.9", std::nullopt, t0), Authenticator::Verdict::kRejected);
  EXPECT_EQ(auth.failures("10.0.0.9"), 0);
  EXPECT_EQ(auth.check("10.0.0.9", "guess1", t0), Authenticator::Verdict::kRejected);
  EXPECT_EQ(auth.check("10.0.0.9", "guess2", t0 + 1s), Authenticator::Verdict::kRejected);
  EXPECT_EQ(auth.failures("10.0.0.9"), 2);
  EXPECT_EQ(auth.check("10.0.0.9", "guess3", t0 + 2s), Authenticator::Verdict::kRejected);
  // Locked out: even the right token is not checked.
  EXPECT_EQ(auth.check("10.0.0.9", kToken, t0 + 3s), Authenticator::Verdict::kLockedOut);
  // Another address is not affected.
  EXPECT_EQ(auth.check("10.0.0.10", kToken, t0 + 3s), Authenticator::Verdict::kAccepted);
  EXPECT_EQ(auth.check("10.0.0.9", kToken, t0 + 33s), Authenticator::Verdict::kAccepted);
  EXPECT_EQ(auth.failures("10.0.0.9"), 0);
}

TEST(BridgeAuth, FailuresOutsideTheWindowDoNotAccumulate) {
  AuthPolicy policy;
  policy.max_failures = 2;
  policy.window = 10s;
  Authenticator auth(kToken, policy);
  const auto t0 = Authenticator::Clock::now();
  EXPECT_EQ(auth.check("h", "a", t0), Authenticator::Verdict::kRejected);
  EXPECT_EQ(auth.check("h", "b", t0 + 11s), Authenticator::Verdict::kRejected);
  EXPECT_EQ(auth.check("h", kToken, t0 + 12s), Authenticator::Verdict::kAccepted);
}

TEST(BridgeAuth, PeerAddressDropsThePort) {
  EXPECT_EQ(peerAddress("192.168.1.5:50432"), "192.168.1.5");
  EXPECT_EQ(peerAddress("[::1]:50432"), "::1");
  EXPECT_EQ(peerAddress("[::ffff:127.0.0.1]:1"), "::ffff:127.0.0.1");
}

}  // namespace
}  // namespace orchard_nav::bridge
