// The recognition core on real clouds from ../shared/data (skipped when absent) and on hand-made input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "fleet_mapping/io/pcd_file.h"
#include "fleet_mapping/recognition/belief_filter.h"
#include "fleet_mapping/recognition/recogniser.h"
#include "fleet_mapping/recognition/segmentation.h"
#include "fleet_mapping/recognition/signature_library.h"

namespace fr = fleet_mapping::recognition;
namespace fsys = std::filesystem;

namespace {

std::string data(const std::string& rel) { return std::string(FM_SOURCE_DIR) + "/../shared/data/pcd/" + rel; }

#define REQUIRE_DATA(path) \
  if (!std::ifstream(path)) GTEST_SKIP() << "../shared/data not present (" << path << ")"

fr::Cloud load(const std::string& path) {
  fleet_mapping::io::XyzCloud c;
  std::string why;
  EXPECT_TRUE(fleet_mapping::io::loadPcdXyz(path, c, why)) << why;
  return {c.width, c.height, c.points};
}

// The cluster nearest the mug's place in table_scene (measured: centroid (0.064, 0.063, 0.755) m).
const std::vector<Eigen::Vector3f>* mugOf(const fr::Segmentation& r, int& near_mug) {
  const std::vector<Eigen::Vector3f>* mug = nullptr;
  near_mug = 0;
  for (const auto& c : r.clusters) {
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (const auto& p : c) mean += p;
    mean /= static_cast<float>(c.size());
    if ((mean - Eigen::Vector3f(0.064f, 0.063f, 0.755f)).norm() < 0.15f) ++near_mug, mug = &c;
  }
  return mug;
}

fr::Signature peak(int bin) {
  fr::Signature s{};
  s[bin] = 1.0f;
  return s;
}

struct TempDir {
  fsys::path path = fsys::temp_directory_path() / ("fm_lib_" + std::to_string(::getpid()) + "_" + std::to_string(rand()));
  ~TempDir() { fsys::remove_all(path); }
};

}  // namespace

class TableScene : public testing::TestWithParam<std::string> {};

TEST_P(TableScene, TheMugIsOneClusterAndTheTableAPlane) {
  REQUIRE_DATA(data("pcl_test/table_scene_mug_stereo_textured.pcd"));
  fr::SegmentationSettings s;
  s.downsample = GetParam();
  const fr::Segmentation r = fr::segment(load(data("pcl_test/table_scene_mug_stereo_textured.pcd")), s);
  ASSERT_EQ(r.status, "ok");
  int near_mug = 0;
  const auto* mug = mugOf(r, near_mug);
  ASSERT_EQ(near_mug, 1) << "the mug split or is missing";
  const Eigen::Vector3f extent = fr::extentOf(*mug);
  EXPECT_GT(extent.minCoeff(), 0.07f);  // the whole mug: about 13 x 11 x 9 cm
  EXPECT_LT(extent.maxCoeff(), 0.16f);
  // The table: a plane whose normal points up in the camera frame (y down), holding the most points.
  bool table = false;
  for (const auto& p : r.planes) table |= p.coefficients[1] < -0.7f && p.points > 2000;
  EXPECT_TRUE(table);
}

INSTANTIATE_TEST_SUITE_P(OrganisedAndClassic, TableScene, testing::Values("stride", "voxel"));

TEST(Segmentation, BadCloudsGiveAStatusNotACrash) {
  EXPECT_EQ(fr::segment({}, {}).status, "empty cloud");
  fr::Cloud nan{640, 480, std::vector<Eigen::Vector3f>(640 * 480, Eigen::Vector3f::Constant(NAN))};
  EXPECT_EQ(fr::segment(nan, {}).status, "no finite points between z_min and z_max");
  fr::Cloud far{3, 1, {Eigen::Vector3f(0, 0, 9), Eigen::Vector3f(0, 0, 0.1f), Eigen::Vector3f(INFINITY, 0, 1)}};
  EXPECT_EQ(fr::segment(far, {}).status, "no finite points between z_min and z_max");
  fr::Cloud few{2, 1, {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0.01f, 0, 1)}};
  EXPECT_EQ(fr::segment(few, {}).status, "no object-sized clusters");
  EXPECT_FALSE(fr::describe({Eigen::Vector3f(0, 0, 1)}, {}).ok);
}

TEST(SignatureLibrary, RealViewsAreRecognisedFromTheOtherViews) {
  REQUIRE_DATA(data("vfh_views/001.324.25/1258139081333_cluster_0_nxyz.pcd"));
  TempDir dir;
  fr::SignatureLibrary lib(dir.path.string());
  std::vector<std::pair<std::string, fr::Signature>> held_out;
  for (const auto& o : fsys::directory_iterator(data("vfh_views"))) {
    bool first = true;
    for (const auto& f : fsys::directory_iterator(o.path())) {
      const fr::Description d = fr::describe(load(f.path().string()).points, {});
      ASSERT_TRUE(d.ok) << d.why;
      std::string why;
      if (first) held_out.emplace_back(o.path().filename().string(), d.vfh), first = false;
      else ASSERT_TRUE(lib.add(o.path().filename().string(), d.vfh, 0.0, why)) << why;
    }
  }
  ASSERT_EQ(lib.objects().size(), 3u);
  for (const auto& [object, vfh] : held_out) EXPECT_EQ(lib.match(vfh).object, object);
  EXPECT_EQ(fr::SignatureLibrary(dir.path.string()).views().size(), lib.views().size());  // it is on disk
}

TEST(SignatureLibrary, CorruptFilesAreSkippedAndLeftAloneAndNothingIsHalfWritten) {
  TempDir dir;
  std::string why;
  {
    fr::SignatureLibrary lib(dir.path.string());
    EXPECT_FALSE(lib.match(peak(3)).known);  // nothing recorded: unknown
    ASSERT_TRUE(lib.add("mug", peak(3), 0.0, why)) << why;
    ASSERT_TRUE(lib.add("mug", peak(4), 0.0, why)) << why;
    EXPECT_FALSE(lib.add("../escape", peak(5), 0.0, why));
    EXPECT_FALSE(lib.add("", peak(5), 0.0, why));
  }
  const fsys::path bad = dir.path / "mug" / "view_broken.vfh";
  std::ofstream(bad) << "# fleet_mapping VFH signature, 308 bins\n0.5\nnan\n";
  const auto size = fsys::file_size(bad);
  fr::SignatureLibrary lib(dir.path.string());
  EXPECT_EQ(lib.views().size(), 2u);
  ASSERT_EQ(lib.problems().size(), 1u);
  EXPECT_NE(lib.problems()[0].find("view_broken.vfh"), std::string::npos);
  EXPECT_EQ(fsys::file_size(bad), size);  // untouched
  for (const auto& f : fsys::recursive_directory_iterator(dir.path)) EXPECT_NE(f.path().extension(), ".tmp");
  EXPECT_TRUE(lib.match(peak(3)).known);
  EXPECT_EQ(lib.match(peak(3)).object, "mug");
  ASSERT_TRUE(lib.remove("mug", why)) << why;
  EXPECT_FALSE(fsys::exists(dir.path / "mug"));
  EXPECT_TRUE(lib.views().empty());
  EXPECT_FALSE(lib.remove("mug", why));
}

// VFH is blind to scale: a view is only compared with clusters of a similar size; its size is kept on disk,
// and a view written without one (older files) still matches any size.
TEST(SignatureLibrary, OnlyViewsOfASimilarSizeMatchAndTheSizeIsKept) {
  TempDir dir;
  std::string why;
  {
    fr::SignatureLibrary lib(dir.path.string());
    ASSERT_TRUE(lib.add("bin", peak(7), 0.6, why)) << why;
    EXPECT_FALSE(lib.add("bin", peak(7), -1.0, why));
    EXPECT_TRUE(lib.match(peak(7), 0.5).known);
    EXPECT_FALSE(lib.match(peak(7), 0.3).known);  // a table leg's size: not the bin, however alike the shape
    EXPECT_TRUE(lib.match(peak(7), 0.0).known);   // size unknown: shape alone
  }
  fr::SignatureLibrary reloaded(dir.path.string());
  ASSERT_EQ(reloaded.views().size(), 1u);
  EXPECT_NEAR(reloaded.views()[0].size, 0.6, 1e-6);
  EXPECT_FALSE(reloaded.match(peak(7), 0.3).known);
  std::ofstream old_file(dir.path / "bin" / "view_old.vfh");  // the format before sizes
  old_file << "# fleet_mapping VFH signature, 308 bins\n";
  for (int k = 0; k < fr::kVfhBins; ++k) old_file << (k == 7 ? 1.0 : 0.0) << "\n";
  old_file.close();
  fr::SignatureLibrary mixed(dir.path.string());
  EXPECT_TRUE(mixed.problems().empty());
  EXPECT_TRUE(mixed.match(peak(7), 0.3).known);  // the old view has no size to object
}

TEST(SignatureLibrary, TheThresholdFollowsTheSpacingOfRecordedViews) {
  std::vector<fr::View> views;
  fr::Signature a{}, b{};
  a[0] = 0.6f, a[1] = 0.4f, b[0] = 0.4f, b[1] = 0.6f;  // chi2(a, b) = 0.08
  views.push_back({"box", "1", a});
  views.push_back({"box", "2", b});
  EXPECT_NEAR(fr::spacingThreshold(views), 1.5 * 0.08, 1e-6);
  views.push_back({"can", "3", peak(100)});  // one view: no spacing of its own, the box's stands
  EXPECT_NEAR(fr::spacingThreshold(views), 1.5 * 0.08, 1e-6);
  views[1].vfh = a;  // identical views: the floor
  EXPECT_NEAR(fr::spacingThreshold(views), fr::SignatureLibrary::kMinThreshold, 1e-9);
  EXPECT_NEAR(fr::spacingThreshold({}), fr::SignatureLibrary::kDefaultThreshold, 1e-9);
}

TEST(BeliefFilter, ASteadyObjectDoesNotFlipOnOneOddFrameAndPlacesAreKept) {
  fr::BeliefFilter f{fr::BeliefSettings{}};
  const Eigen::Vector3d mug_at(2.0, 1.0, 0.4);
  for (int k = 0; k < 6; ++k) f.update({{"mug", mug_at + Eigen::Vector3d(0.01 * k, 0, 0), 0.8}});
  ASSERT_EQ(f.places().size(), 1u);
  EXPECT_EQ(f.places()[0].best(), "mug");
  const double steady = f.places()[0].weight();
  EXPECT_GT(steady, 0.8);
  f.update({{"bin", mug_at, 0.9}});  // one frame says "bin" at the same place
  EXPECT_EQ(f.places()[0].best(), "mug");
  EXPECT_EQ(f.places().size(), 1u);  // the same place, not a second object
  f.update({{"bin", Eigen::Vector3d(5.0, 1.0, 0.4), 0.9}});  // elsewhere: a new place
  EXPECT_EQ(f.places().size(), 2u);
  EXPECT_LT(f.places()[0].weight(), steady);  // not seen: decays
  for (int k = 0; k < 60; ++k) f.update({});
  EXPECT_TRUE(f.places().empty());  // long unseen: forgotten
}

TEST(BeliefFilter, RepeatedEvidenceForAnotherObjectWinsInTheEnd) {
  fr::BeliefFilter f{fr::BeliefSettings{}};
  for (int k = 0; k < 5; ++k) f.update({{"mug", Eigen::Vector3d(1, 1, 0), 1.0}});
  int frames = 0;
  while (f.places()[0].best() == "mug" && frames < 50) f.update({{"bin", Eigen::Vector3d(1, 1, 0), 1.0}}), ++frames;
  EXPECT_GT(frames, 1);   // not at once
  EXPECT_LT(frames, 10);  // but it follows the evidence
}

TEST(Recogniser, RecordTheMugThenFindItAgainAndSayWhenNothingIsRecorded) {
  REQUIRE_DATA(data("pcl_test/table_scene_mug_stereo_textured.pcd"));
  const fr::Cloud cloud = load(data("pcl_test/table_scene_mug_stereo_textured.pcd"));
  TempDir dir;
  fr::SignatureLibrary lib(dir.path.string());
  fr::FrameResult first = fr::recogniseFrame(cloud, {}, {}, lib);
  EXPECT_EQ(first.status, "no signatures recorded");
  ASSERT_FALSE(first.detections.empty());
  const fr::Detection* mug = nullptr;
  for (const auto& d : first.detections)
    if ((d.centroid - Eigen::Vector3f(0.064f, 0.063f, 0.755f)).norm() < 0.05f) mug = &d;
  ASSERT_NE(mug, nullptr);
  std::string why;
  ASSERT_TRUE(lib.add("mug", mug->vfh, mug->extent.norm(), why)) << why;
  const fr::FrameResult again = fr::recogniseFrame(cloud, {}, {}, lib);
  int mugs = 0;
  for (const auto& d : again.detections) mugs += d.match.known && d.match.object == "mug";
  EXPECT_EQ(mugs, 1);  // the mug, and none of the other clusters
  EXPECT_GT(again.total_ms, 0.0);
}
