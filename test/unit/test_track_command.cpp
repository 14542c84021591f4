// Track speeds from a twist, and the cmd_vel relay's repeat-then-stop rule.
#include <gtest/gtest.h>

#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/robot/track_command.h"

namespace fr = fleet_mapping::robot;

TEST(TrackSpeeds, ATurnToTheLeftSpeedsUpTheRightTrack) {
  const fr::TrackSpeeds t = fr::trackSpeeds(0.2, 1.0, 0.4);
  EXPECT_DOUBLE_EQ(t.left, 0.0);
  EXPECT_DOUBLE_EQ(t.right, 0.4);
}

TEST(TrackSpeeds, TooFastScalesBothTracksAndKeepsTheCurvature) {
  const fr::TrackSpeeds t = fr::trackSpeeds(0.6, 1.0, 0.4, 0.5);
  EXPECT_DOUBLE_EQ(std::max(std::abs(t.left), std::abs(t.right)), 0.5);
  EXPECT_NEAR(t.angular / t.linear, 1.0 / 0.6, 1e-12);
  EXPECT_NEAR(t.right - t.left, 0.4 * t.angular, 1e-12);
}

TEST(CmdVelRelay, RepeatsAFreshTwistThenStopsOnceWhenItIsStale) {
  fr::CmdVelRelaySettings s;
  s.track_width = 0.4, s.timeout = 0.5;
  fr::CmdVelRelay relay(s);
  EXPECT_FALSE(relay.tick(0.0)) << "nothing sent before the first twist";
  ASSERT_TRUE(relay.onTwist(0.3, 0.0, 1.0));
  for (double t : {1.0, 1.2, 1.5}) {
    const auto c = relay.tick(t);
    ASSERT_TRUE(c) << t;
    EXPECT_DOUBLE_EQ(c->left, 0.3) << t;
  }
  const auto stop = relay.tick(1.55);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->left, 0.0);
  EXPECT_EQ(stop->right, 0.0);
  EXPECT_FALSE(relay.tick(1.6)) << "after the stop the tracks are left to others";
  ASSERT_TRUE(relay.onTwist(0.0, 1.0, 2.0));
  EXPECT_DOUBLE_EQ(relay.tick(2.05)->right, 0.2);
}

TEST(CmdVelRelay, ANonFiniteTwistIsRefusedAndTheLastGoodOneStands) {
  fr::CmdVelRelay relay(fr::CmdVelRelaySettings{});
  ASSERT_TRUE(relay.onTwist(0.1, 0.0, 0.0));
  EXPECT_FALSE(relay.onTwist(std::nan(""), 0.0, 0.1));
  EXPECT_FALSE(relay.onTwist(0.0, INFINITY, 0.1));
  EXPECT_DOUBLE_EQ(relay.tick(0.2)->left, 0.1);
}

TEST(CmdVelRelay, BadSettingsAreRefusedByName) {
  fr::CmdVelRelaySettings s;
  s.timeout = 0.0;
  try {
    fr::CmdVelRelay relay(s);
    FAIL() << "accepted timeout 0";
  } catch (const fleet_mapping::SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("timeout"), std::string::npos) << e.what();
  }
}
