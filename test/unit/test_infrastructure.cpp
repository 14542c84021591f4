// Infrastructure cameras' core: Objectron's keypoint order, the camera model, rays meeting, box triangulation
// (exact, noisy, an outlier camera, bad keypoints, one camera on the floor).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/infrastructure/box_triangulation.h"

namespace fi = fleet_mapping::infrastructure;

namespace {

fi::CameraModel camera(const Eigen::Vector3d& at, const Eigen::Vector3d& target = {5.0, 4.0, 0.0}) {
  fi::CameraModel c;
  c.k = fi::CameraModel::intrinsics(640, 480, M_PI / 2);
  c.world_T_optical = fi::CameraModel::lookAt(at, target);
  return c;
}

fi::BoxView view(const fi::CameraModel& c, const fi::UprightBox& b, double noise = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise > 0 ? noise : 1.0);
  fi::BoxView v;
  v.camera = &c;
  const fi::BoxPoints p = fi::boxKeypoints(b);
  for (int k = 0; k < fi::kKeypoints; ++k) {
    EXPECT_TRUE(c.project(p[k], v.pixels[k]));
    if (noise > 0) v.pixels[k] += Eigen::Vector2d(n(rng), n(rng));
  }
  return v;
}

fi::UprightBox aBox() {
  fi::UprightBox b;
  b.centre = {4.0, 3.5, 0.3}, b.size = {0.8, 0.5, 0.6}, b.yaw = 0.4;
  return b;
}

}  // namespace

TEST(BoxKeypoints, ObjectronsOrderCentreThenCorners) {
  fi::UprightBox b;
  b.size = {2.0, 1.0, 0.5};  // at the origin, yaw 0
  const fi::BoxPoints p = fi::boxKeypoints(b);
  EXPECT_TRUE(p[0].isZero());
  EXPECT_TRUE(p[1].isApprox(Eigen::Vector3d(-1.0, 0.5, -0.25)));  // Objectron's (-x, -y, -z): bottom, box's +y
  EXPECT_TRUE(p[8].isApprox(Eigen::Vector3d(1.0, -0.5, 0.25)));   // (+, +, +)
  for (int k : {3, 4, 7, 8}) EXPECT_GT(p[k].z(), 0.0) << "corner " << k << " is on top";
  for (int k : {1, 2, 5, 6}) EXPECT_LT(p[k].z(), 0.0) << "corner " << k << " is at the bottom";
  for (int k : {5, 6, 7, 8}) EXPECT_GT(p[k].x(), 0.0) << "corner " << k << " is in front (along yaw)";
  const fi::UprightBox back = fi::boxFromKeypoints(fi::boxKeypoints(aBox()));
  EXPECT_TRUE(back.centre.isApprox(aBox().centre, 1e-9));
  EXPECT_TRUE(back.size.isApprox(aBox().size, 1e-9));
  EXPECT_NEAR(back.yaw, 0.4, 1e-9);
}

TEST(CameraModel, LooksAtItsTargetAndRaysGoBackThroughThePixel) {
  const fi::CameraModel c = camera({0.3, 0.3, 2.8});
  Eigen::Vector2d uv;
  ASSERT_TRUE(c.project({5.0, 4.0, 0.0}, uv));
  EXPECT_NEAR(uv.x(), 320.0, 1e-9);
  EXPECT_NEAR(uv.y(), 240.0, 1e-9);
  ASSERT_TRUE(c.project({5.0, 4.0, 1.0}, uv));
  EXPECT_LT(uv.y(), 240.0) << "higher in the world is higher in the image";
  const fi::Ray r = c.ray(uv);
  EXPECT_LT((r.origin + r.direction * (Eigen::Vector3d(5.0, 4.0, 1.0) - r.origin).norm() - Eigen::Vector3d(5.0, 4.0, 1.0)).norm(), 1e-9);
  EXPECT_FALSE(c.project({-5.0, -4.0, 0.0}, uv)) << "behind";
  fi::CameraModel body = c;
  body.world_T_optical = fi::CameraModel::fromBodyRpy({0.0, 0.0, 1.5}, {0.0, 0.0, 0.0});
  ASSERT_TRUE(body.project({5.0, 0.0, 1.5}, uv));
  EXPECT_NEAR(uv.x(), 320.0, 1e-9) << "a body with no rotation looks along x";
  ASSERT_TRUE(body.project({5.0, 1.0, 1.5}, uv));
  EXPECT_LT(uv.x(), 320.0) << "left in the world is left in the image";
}

TEST(NearestPoint, RaysMeetWhereTheyCrossAndParallelOnesDoNot) {
  Eigen::Vector3d p;
  ASSERT_TRUE(fi::nearestPoint({{{0, 0, 0}, {1, 0, 0}}, {{2, -1, 0}, {0, 1, 0}}}, p));
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(2, 0, 0), 1e-9));
  EXPECT_FALSE(fi::nearestPoint({{{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {1, 0, 0}}}, p));
  EXPECT_FALSE(fi::nearestPoint({{{0, 0, 0}, {1, 0, 0}}}, p));
}

TEST(TriangulateBox, TwoCamerasExactlyAndWithNoise) {
  const fi::CameraModel a = camera({0.3, 0.3, 2.8}), b = camera({9.7, 0.3, 2.8});
  const fi::BoxEstimate exact = fi::triangulateBox({view(a, aBox()), view(b, aBox())});
  ASSERT_TRUE(exact.ok) << exact.why;
  EXPECT_LT((exact.box.centre - aBox().centre).norm(), 1e-6);
  EXPECT_LT((exact.box.size - aBox().size).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(exact.box.yaw, aBox().yaw, 1e-6);
  EXPECT_EQ(exact.cameras, 2);
  EXPECT_FALSE(exact.from_floor);
  const fi::BoxEstimate noisy = fi::triangulateBox({view(a, aBox(), 1.0, 3), view(b, aBox(), 1.0, 4)});
  ASSERT_TRUE(noisy.ok);
  EXPECT_LT((noisy.box.centre - aBox().centre).norm(), 0.02);
  EXPECT_LT(noisy.rms_px, 2.0);
}

TEST(TriangulateBox, AnOutlierCameraIsDropped) {
  const fi::CameraModel a = camera({0.3, 0.3, 2.8}), b = camera({9.7, 0.3, 2.8}), c = camera({9.7, 7.7, 2.8});
  fi::BoxView wrong = view(c, aBox());
  for (auto& p : wrong.pixels) p.x() += 60.0;  // this camera's detection is of something else
  const fi::BoxEstimate e = fi::triangulateBox({view(a, aBox()), view(b, aBox()), wrong});
  ASSERT_TRUE(e.ok) << e.why;
  EXPECT_EQ(e.cameras, 2);
  EXPECT_LT((e.box.centre - aBox().centre).norm(), 1e-4);
}

TEST(TriangulateBox, BadKeypointsAndOneCamera) {
  const fi::CameraModel a = camera({0.3, 0.3, 2.8}), b = camera({9.7, 0.3, 2.8});
  fi::BoxView nan = view(b, aBox());
  nan.pixels[4].x() = std::nan("");
  // The view with a NaN is skipped; the other alone stands on the floor, flagged.
  const fi::BoxEstimate e = fi::triangulateBox({view(a, aBox()), nan});
  ASSERT_TRUE(e.ok) << e.why;
  EXPECT_TRUE(e.from_floor);
  EXPECT_EQ(e.cameras, 1);
  EXPECT_LT((e.box.centre - aBox().centre).norm(), 1e-3) << "exact pixels: the floor gives the box back";
  fi::TriangulationSettings s;
  s.floor_fallback = false;
  EXPECT_FALSE(fi::triangulateBox({view(a, aBox()), nan}, s).ok);
  EXPECT_FALSE(fi::triangulateBox({}).ok);
  s.outlier_px = 0.0;
  EXPECT_THROW(s.validate(), fleet_mapping::SettingsError);
}

TEST(TriangulateBox, ABoxOnTheFloorIsFittedStandingThereOneOnAStepIsNot) {
  const fi::CameraModel a = camera({0.3, 0.3, 2.8}), b = camera({9.7, 7.7, 2.8});
  const fi::BoxEstimate floor = fi::triangulateBox({view(a, aBox(), 1.0, 5), view(b, aBox(), 1.0, 6)});
  ASSERT_TRUE(floor.ok);
  EXPECT_TRUE(floor.on_floor);
  EXPECT_NEAR(floor.box.centre.z() - floor.box.size.z() / 2, 0.0, 1e-9) << "its bottom on the floor";
  fi::UprightBox raised = aBox();
  raised.centre.z() += 0.05;  // on a 5 cm step: the exact pixels say so
  const fi::BoxEstimate step = fi::triangulateBox({view(a, raised), view(b, raised)});
  ASSERT_TRUE(step.ok);
  EXPECT_FALSE(step.on_floor);
  EXPECT_LT((step.box.centre - raised.centre).norm(), 1e-6);
}
