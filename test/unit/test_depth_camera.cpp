#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "fleet_mapping/sim/depth_camera.h"
#include "helpers/sim_helpers.h"

namespace fs = fleet_mapping::sim;
using fm_test::levelCamera;
using fm_test::worldFromYaml;

namespace {

fs::DepthCameraSettings exact() {
  fs::DepthCameraSettings s;
  s.noise = false;
  s.quantise = false;
  return s;
}

// A wall whose front face is the plane x = 2.95, ending at y = 1.05 (thickness 0.1 extends each end).
const char* kWall = "walls: [{from: [3, -5], to: [3, 1]}]\n";

}  // namespace

TEST(DepthCamera, IntrinsicsFollowTheFieldOfView) {
  const fleet_mapping::PinholeIntrinsics k = fs::intrinsicsFor(fs::DepthCameraSettings{});
  EXPECT_NEAR(k.fx, 320.0 / std::tan(28.5 * M_PI / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
}

TEST(DepthCamera, KnownWallPointLandsAtItsPixelWithItsDepth) {
  const fs::World world = worldFromYaml(kWall);
  const fs::RayCaster caster(world);
  const fs::DepthCamera cam(exact());
  const Eigen::Isometry3d T = levelCamera(0.4, 0.0, 0.2, 0.0);
  const fleet_mapping::DepthImage img = cam.render(caster, T, 1);
  // The wall point (2.95, -0.5, 1.0) in the optical frame, then its pixel.
  const Eigen::Vector3d p_opt = T.inverse() * Eigen::Vector3d(2.95, -0.5, 1.0);
  Eigen::Vector2d uv;
  double depth;
  ASSERT_TRUE(cam.intrinsics().project(p_opt, uv, depth));
  EXPECT_NEAR(depth, 2.55, 1e-9);
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  EXPECT_GT(u, 319);  // right of centre: world -y is image right
  EXPECT_LT(v, 240);  // above centre: 1.0 m is above the 0.2 m camera
  EXPECT_NEAR(img.at(u, v), 2.55, 1e-5);
  // Back-projecting that pixel lands on the wall within one pixel's footprint.
  const Eigen::Vector3d back = T * cam.intrinsics().backProject(u, v, img.at(u, v));
  EXPECT_NEAR(back.x(), 2.95, 1e-5);
  EXPECT_NEAR((back - Eigen::Vector3d(2.95, -0.5, 1.0)).norm(), 0.0, 2.55 / cam.intrinsics().fx);
}

TEST(DepthCamera, WallEdgeFallsAtTheProjectedColumn) {
  const fs::World world = worldFromYaml(kWall);
  const fs::RayCaster caster(world);
  const fs::DepthCamera cam(exact());
  const fleet_mapping::DepthImage img = cam.render(caster, levelCamera(0.4, 0.0, 0.2, 0.0), 1);
  const auto& k = cam.intrinsics();
  const double u_edge = k.cx + k.fx * (-1.05 / 2.55);  // the wall's end at y = 1.05
  const int row = 200;                                 // above the horizon: no floor behind
  for (int u = 0; u < k.width; ++u) {
    if (u < u_edge - 1) {
      EXPECT_TRUE(std::isnan(img.at(u, row))) << "u=" << u;
    } else if (u > u_edge + 1) {
      EXPECT_NEAR(img.at(u, row), 2.55, 1e-5) << "u=" << u;
    }
  }
}

TEST(DepthCamera, FloorIsSeenBelowTheHorizon) {
  const fs::World world = worldFromYaml("name: empty\n");
  const fs::RayCaster caster(world);
  const fs::DepthCamera cam(exact());
  const fleet_mapping::DepthImage img = cam.render(caster, levelCamera(0, 0, 0.2, 0.0), 1);
  const auto& k = cam.intrinsics();
  const int v = 400;  // centre-ish column 320: depth = height / ((v - cy) / fy) for a level camera
  EXPECT_NEAR(img.at(320, v), 0.2 / ((v - k.cy) / k.fy), 1e-4);
  EXPECT_TRUE(std::isnan(img.at(320, 100)));  // sky
}

TEST(DepthCamera, LevelFastPathMatchesPerRayCasting) {
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  const fs::RayCaster caster(world);
  const fs::DepthCamera cam(exact());
  for (double yaw : {0.0, 1.0, 2.5, -2.0}) {
    const Eigen::Isometry3d T = levelCamera(1.9, 3.0, 0.2, yaw);
    const fleet_mapping::DepthImage a = cam.render(caster, T, 1), b = cam.renderPerRay(caster, T, 1);
    size_t differ = 0, valid = 0;
    for (size_t i = 0; i < a.depth.size(); ++i) {
      const bool na = std::isnan(a.depth[i]), nb = std::isnan(b.depth[i]);
      valid += !na;
      differ += (na != nb) || (!na && std::abs(a.depth[i] - b.depth[i]) > 1e-4);
    }
    EXPECT_GT(valid, a.depth.size() / 3);
    EXPECT_LT(differ, a.depth.size() / 1000) << "yaw " << yaw;  // only grazing edge pixels may differ
  }
}

TEST(DepthCamera, RangeLimitsDropTooNearAndTooFar) {
  const fs::DepthCamera cam(exact());
  for (double x : {0.3, 10.6}) {
    const fs::World world = worldFromYaml("walls: [{from: [" + std::to_string(x + 0.05) + ", -9], to: [" +
                                          std::to_string(x + 0.05) + ", 9], height: 9}]\n");
    const fs::RayCaster caster(world);
    const fleet_mapping::DepthImage img = cam.render(caster, levelCamera(0, 0, 1.0, 0.0), 1);
    EXPECT_TRUE(std::isnan(img.at(320, 240))) << "wall at " << x;
  }
}

namespace {
// Standard deviation of the centre patch depth for a wall at distance d.
double patchStd(const fs::DepthCamera& cam, double d, uint64_t seed) {
  const fs::World world = worldFromYaml("walls: [{from: [" + std::to_string(d + 0.05) + ", -9], to: [" +
                                        std::to_string(d + 0.05) + ", 9], height: 9}]\n");
  const fs::RayCaster caster(world);
  const fleet_mapping::DepthImage img = cam.render(caster, levelCamera(0, 0, 1.0, 0.0), seed);
  double sum = 0, sq = 0;
  int n = 0;
  for (int v = 200; v < 280; ++v)
    for (int u = 280; u < 360; ++u) {
      const double z = img.at(u, v);
      sum += z, sq += z * z, ++n;
    }
  return std::sqrt(sq / n - (sum / n) * (sum / n));
}
}  // namespace

TEST(DepthCamera, NoiseGrowsWithTheSquareOfDistance) {
  fs::DepthCameraSettings s;
  s.quantise = false;
  const fs::DepthCamera cam(s);
  const double near = patchStd(cam, 1.0, 3), far = patchStd(cam, 3.5, 3);
  EXPECT_NEAR(near, 0.0012 + 0.0019 * 0.36, 0.0004);
  EXPECT_NEAR(far, 0.0012 + 0.0019 * 9.61, 0.002);
}

TEST(DepthCamera, QuantisedDepthsSitOnTheDisparityLattice) {
  fs::DepthCameraSettings s;
  s.noise = false;
  const fs::DepthCamera cam(s);
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  const fs::RayCaster caster(world);
  const fleet_mapping::DepthImage img = cam.render(caster, levelCamera(1.9, 3.0, 0.2, 0.3), 1);
  const double fb = cam.intrinsics().fx * s.baseline;
  for (float z : img.depth) {
    if (std::isnan(z)) continue;
    const double steps = fb / z * s.disparity_subpixel;
    EXPECT_NEAR(steps, std::round(steps), 2e-3 * steps);
  }
}

TEST(DepthCamera, SameSeedSameNoiseOtherSeedOtherNoise) {
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  const fs::RayCaster caster(world);
  const fs::DepthCamera cam{fs::DepthCameraSettings{}};
  const Eigen::Isometry3d T = levelCamera(1.9, 3.0, 0.2, 0.0);
  const auto a = cam.render(caster, T, 7), b = cam.render(caster, T, 7), c = cam.render(caster, T, 8);
  EXPECT_EQ(0, std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)));
  EXPECT_NE(0, std::memcmp(a.depth.data(), c.depth.data(), a.depth.size() * sizeof(float)));
}

TEST(DepthCamera, TiltedCameraUsesTheGeneralPath) {
  const fs::World world = worldFromYaml("name: floor_only\n");
  const fs::RayCaster caster(world);
  const fs::DepthCamera cam(exact());
  // A camera 2 m up, pitched 90 deg down: the whole image is floor at depth 2.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 2.0);
  T.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;  // optical z = world -z
  const fleet_mapping::DepthImage img = cam.render(caster, T, 1);
  EXPECT_NEAR(img.at(10, 10), 2.0, 1e-5);
  EXPECT_NEAR(img.at(320, 240), 2.0, 1e-5);
}
