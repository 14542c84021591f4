#include <gtest/gtest.h>

#include <regex>

#include "fleet_mapping/robot/robot_model.h"
#include "helpers/sim_helpers.h"

namespace fr = fleet_mapping::robot;

namespace {
std::string urdf() { return fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf")); }
}  // namespace

TEST(RobotModel, CameraSitsWhereTheThesisPutIt) {
  const fr::RobotModel m = fr::parseRobotModel(urdf());
  EXPECT_NEAR((m.base_T_camera.translation() - Eigen::Vector3d(0.4, 0.0, 0.2)).norm(), 0.0, 1e-12);
  // REP 103 optical frame: z forward (base x), x right (base -y), y down (base -z)
  EXPECT_NEAR((m.base_T_camera.linear().col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((m.base_T_camera.linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((m.base_T_camera.linear().col(1) - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-9);
}

TEST(RobotModel, FootprintHeightAndTrackWidth) {
  const fr::RobotModel m = fr::parseRobotModel(urdf());
  ASSERT_EQ(m.footprint.size(), 4u);
  EXPECT_NEAR(m.footprint[0].x(), -0.31, 1e-9);  // rear of the tracks
  EXPECT_NEAR(m.footprint[2].x(), 0.425, 1e-9);  // front of the camera
  EXPECT_NEAR(m.footprint[2].y(), 0.25, 1e-9);   // outer edge of a track
  EXPECT_NEAR(m.height, 0.34, 1e-9);             // top of the laptop deck
  EXPECT_NEAR(m.track_width, 0.40, 1e-9);
}

TEST(RobotModel, PrefixedLinksAsScriptsPrefixUrdfWritesThem) {
  const std::string prefixed =
      std::regex_replace(urdf(), std::regex("(<link name=\"|<parent link=\"|<child link=\")"), "$1robot2/");
  fr::RobotModelOptions o;
  o.prefix = "robot2/";
  EXPECT_NEAR(fr::parseRobotModel(prefixed, o).height, 0.34, 1e-9);
  EXPECT_THROW(fr::parseRobotModel(prefixed), fr::RobotModelError);  // no unprefixed base_link
}

TEST(RobotModel, BadDescriptionsGiveClearErrors) {
  EXPECT_THROW(fr::parseRobotModel("<robot>not urdf"), fr::RobotModelError);
  fr::RobotModelOptions o;
  o.camera_frame = "kinect_link";
  try {
    fr::parseRobotModel(urdf(), o);
    FAIL() << "expected an error";
  } catch (const fr::RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("kinect_link"), std::string::npos);
  }
}

// Found by fuzz_urdf: a description ending in a truncated multi-byte character made TinyXML read past the string
// (ASan: heap-buffer-overflow in TiXmlBase::ReadName); it is refused before it reaches urdfdom.
TEST(RobotModel, ADescriptionThatIsNotUtf8IsRefused) {
  try {
    fr::parseRobotModel(urdf() + "<a \xe4\xe4");
    FAIL() << "expected an error";
  } catch (const fr::RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("UTF-8"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(fr::parseRobotModel("<!-- caf\xc3\xa9 -->" + urdf()));  // well-formed UTF-8 is fine
}

// Found by fuzz_urdf: urdfdom logs a bad box size through printf with the value as the format, so "%n" crashed it
// (ASan: SEGV in vfprintf under console_bridge::log); a '%' outside comments is refused before urdfdom sees it.
TEST(RobotModel, APercentSignOutsideCommentsIsRefused) {
  try {
    fr::parseRobotModel(R"(<robot name="r"><link name="l"><visual><geometry><box size="%n"/></geometry></visual></link></robot>)");
    FAIL() << "expected an error";
  } catch (const fr::RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'%'"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(fr::parseRobotModel("<!-- 100% tracks -->" + urdf()));  // comments may hold one
}

// Found by fuzz_urdf: a joint whose parent is its own child made the walk to base_link run for ever.
TEST(RobotModel, JointsInALoopAreAnErrorNotAHang) {
  const std::string loop = R"(<robot name="r">
    <link name="base_link"><collision><geometry><box size="0.4 0.3 0.2"/></geometry></collision></link>
    <link name="a"/>
    <joint name="j0" type="fixed"><parent link="base_link"/><child link="a"/></joint>
    <joint name="j1" type="fixed"><parent link="a"/><child link="a"/></joint>
  </robot>)";
  try {
    fr::parseRobotModel(loop);
    FAIL() << "a loop was accepted";
  } catch (const fr::RobotModelError& e) {
    SUCCEED() << e.what();
  }
}

// Found by fuzz_urdf: joints in a loop with no root (a link its own parent, or two links each other's) made urdfdom
// return no model and leak the links it had joined by shared_ptr (LeakSanitizer); they are refused before urdfdom.
TEST(RobotModel, ALoopWithNoRootIsRefusedBeforeUrdfdom) {
  const std::string two = R"(<robot name="r"><link name="base_link"/><link name="b"/>
    <joint name="j" type="fixed"><parent link="base_link"/><child link="b"/></joint>
    <joint name="k" type="fixed"><parent link="b"/><child link="base_link"/></joint></robot>)";
  const std::string self = R"(<robot name="r"><link name="base_link"/>
    <joint name="s" type="fixed"><parent link="base_link"/><child link="base_link"/></joint></robot>)";
  for (const std::string& xml : {two, self}) {
    try {
      fr::parseRobotModel(xml);
      FAIL() << "a loop was accepted";
    } catch (const fr::RobotModelError& e) {
      EXPECT_NE(std::string(e.what()).find("loop"), std::string::npos) << e.what();
    }
  }
}
