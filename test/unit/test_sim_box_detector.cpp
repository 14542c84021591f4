// The simulator's infrastructure cameras: what each camera sees (in view, not hidden by a wall, another object or a
// robot; its own far corners are no occlusion), the pixel noise, and moving an object at run time.
#include <gtest/gtest.h>

#include "fleet_mapping/infrastructure/box_triangulation.h"
#include "fleet_mapping/sim/box_detector.h"
#include "fleet_mapping/sim/simulation.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fs = fleet_mapping::sim;
namespace fi = fleet_mapping::infrastructure;

namespace {

// A 6 m x 6 m room, two corner cameras looking at its middle; a crate in the open; a wall segment at x 4.
const char* kWorld = R"(
name: room
walls:
  - {from: [0, 0], to: [6, 0]}
  - {from: [6, 0], to: [6, 6]}
  - {from: [6, 6], to: [0, 6]}
  - {from: [0, 6], to: [0, 0]}
objects:
  - {name: crate, shape: box, label: box, center: [3, 3], size: [0.6, 0.4, 0.5], yaw: 0.3}
cameras:
  - {name: cam_a, position: [0.2, 0.2, 2.5], target: [3, 3, 0]}
  - {name: cam_b, position: [5.8, 0.2, 2.5], target: [3, 3, 0]}
)";

fs::World room() { return fs::parseWorld(kWorld, "room", "."); }

}  // namespace

TEST(SimBoxDetector, SeesTheObjectInEveryCameraAtItsTrueKeypoints) {
  const fs::World w = room();
  fs::RayCaster caster(w);
  fs::BoxDetectorSettings s;
  s.pixel_noise_px = 0.0;
  fs::BoxDetector detector(s);
  fi::UprightBox truth;
  ASSERT_TRUE(fs::objectBox(w, "crate", truth));
  EXPECT_NEAR(truth.centre.z(), 0.25, 1e-9);
  EXPECT_NEAR(truth.yaw, 0.3, 1e-9);
  std::vector<fi::CameraModel> models;
  std::vector<fi::BoxView> views;
  for (const auto& cam : w.cameras) models.push_back(fs::cameraModelOf(cam));
  for (size_t i = 0; i < w.cameras.size(); ++i) {
    const auto d = detector.detect(w, caster, w.cameras[i]);
    ASSERT_EQ(d.size(), 1u) << w.cameras[i].name;
    EXPECT_EQ(d[0].label, "box");
    EXPECT_EQ(d[0].object, "crate");
    views.push_back({&models[i], d[0].pixels});
  }
  const fi::BoxEstimate e = fi::triangulateBox(views);
  ASSERT_TRUE(e.ok) << e.why;
  EXPECT_LT((e.box.centre - truth.centre).norm(), 1e-3);
}

TEST(SimBoxDetector, AWallOrARobotInTheWayHidesIt) {
  fs::World w = room();
  w.prisms.push_back(fs::Prism::box({1.5, 1.5}, {0.1, 2.0}, -M_PI / 4, 0.0, 2.5, "wall"));  // across cam_a's view
  fs::RayCaster caster(w);
  fs::BoxDetector detector;
  EXPECT_TRUE(detector.detect(w, caster, w.cameras[0]).empty()) << "behind a wall";
  EXPECT_EQ(detector.detect(w, caster, w.cameras[1]).size(), 1u);
  const fs::Prism robot = fs::Prism::box({4.2, 2.0}, {0.8, 0.8}, 0.0, 0.0, 2.0, "robot/r");  // a tall one
  EXPECT_TRUE(detector.detect(w, caster, w.cameras[1], {robot}).empty()) << "behind a robot";
}

TEST(SimBoxDetector, NoiseDropoutsAndFalseDetectionsAsSet) {
  const fs::World w = room();
  fs::RayCaster caster(w);
  fs::BoxDetectorSettings quiet, noisy;
  quiet.pixel_noise_px = 0.0, noisy.pixel_noise_px = 1.0;
  fs::BoxDetector a(quiet), b(noisy);
  double sum2 = 0.0;
  int n = 0;
  for (int f = 0; f < 50; ++f) {
    const auto da = a.detect(w, caster, w.cameras[0]), db = b.detect(w, caster, w.cameras[0]);
    for (int k = 0; k < fi::kKeypoints; ++k, ++n) sum2 += (da[0].pixels[k] - db[0].pixels[k]).squaredNorm() / 2.0;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 1.0, 0.15) << "1 px standard deviation per axis";
  fs::BoxDetectorSettings drop;
  drop.dropout_probability = 1.0;
  EXPECT_TRUE(fs::BoxDetector(drop).detect(w, caster, w.cameras[0]).empty());
  fs::BoxDetectorSettings ghosts;
  ghosts.false_detection_rate = 3.0;
  fs::BoxDetector g(ghosts);
  size_t total = 0;
  for (int f = 0; f < 100; ++f) total += g.detect(w, caster, w.cameras[0]).size() - 1;
  EXPECT_NEAR(total / 100.0, 3.0, 0.6);
  fs::BoxDetectorSettings bad;
  bad.dropout_probability = 1.5;
  EXPECT_ANY_THROW(fs::BoxDetector{bad});
}

TEST(SimBoxDetector, MovingAnObjectMovesWhatTheCamerasSee) {
  fs::SimSettings settings;
  fs::Simulation sim(room(), settings);
  fs::BoxDetector detector;
  const auto before = detector.detect(sim.world(), sim.caster(), sim.world().cameras[0]);
  ASSERT_TRUE(sim.moveObject("crate", 4.0, 2.0, 1.0));
  EXPECT_FALSE(sim.moveObject("nothing", 1.0, 1.0, 0.0));
  EXPECT_FALSE(sim.moveObject("crate", NAN, 1.0, 0.0));
  fi::UprightBox moved;
  ASSERT_TRUE(fs::objectBox(sim.world(), "crate", moved));
  EXPECT_NEAR(moved.centre.x(), 4.0, 1e-9);
  EXPECT_NEAR(moved.yaw, 1.0, 1e-9);
  const auto after = detector.detect(sim.world(), sim.caster(), sim.world().cameras[0]);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_GT((after[0].pixels[0] - before[0].pixels[0]).norm(), 20.0);
}

TEST(SimWorld, CamerasByTargetAndWorldsThatExtendOthers) {
  EXPECT_THROW(fs::parseWorld("cameras: [{name: c, position: [0, 0, 1], target: [0, 0, 1]}]", "w", "."), fs::WorldError);
  EXPECT_THROW(fs::parseWorld("cameras: [{name: c, position: [0, 0, 1], target: [1, 0, 0], rpy: [0, 0, 0]}]", "w", "."),
               fs::WorldError);
  const fs::World w = room();
  const fi::CameraModel m = fs::cameraModelOf(w.cameras[0]);
  Eigen::Vector2d px;
  ASSERT_TRUE(m.project({3, 3, 0}, px));
  EXPECT_NEAR(px.x(), 320.0, 1e-6);
  EXPECT_NEAR(px.y(), 240.0, 1e-6);
  const std::string dir = ::testing::TempDir();
  {
    FILE* f = std::fopen((dir + "/base.yaml").c_str(), "w");
    std::fputs(kWorld, f);
    std::fclose(f);
    f = std::fopen((dir + "/self.yaml").c_str(), "w");
    std::fputs("extends: self.yaml\n", f);
    std::fclose(f);
  }
  const fs::World ext = fs::parseWorld("extends: base.yaml\nobjects: [{name: bin, shape: cylinder, center: [1, 1], "
                                       "radius: 0.2, height: 0.5}]\n", "ext", dir);
  EXPECT_EQ(ext.objects.size(), 2u);
  EXPECT_EQ(ext.cameras.size(), 2u);
  EXPECT_EQ(ext.objects[1].label, "cylinder");
  EXPECT_THROW(fs::parseWorld("extends: base.yaml\nobjects: [{name: crate, shape: box, center: [1, 1], size: [1, 1, 1]}]",
                              "dup", dir), fs::WorldError) << "an object name the base has";
  EXPECT_THROW(fs::loadWorldFile(dir + "/self.yaml"), fs::WorldError) << "a file that extends itself";
}
