// The PCD reader: its header check (refusing what crashed PCL's reader under fuzz_pcd) and its bodies, against PCL
// as the reference reader.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "fleet_mapping/io/pcd_file.h"
#include "fleet_mapping/io/pcd_header.h"

namespace fi = fleet_mapping::io;

namespace {

const char* kHeader =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ";

bool check(const std::string& text, std::string& why, fi::PcdHeader* out = nullptr) {
  std::istringstream in(text);
  fi::PcdHeader h;
  const bool ok = fi::readPcdHeader(in, text.size(), h, why);
  if (out) *out = h;
  return ok;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  return s.replace(s.find(from), from.size(), to);
}

}  // namespace

TEST(PcdHeader, AGoodHeaderGivesItsFieldsAndWhereTheDataStarts) {
  std::string why;
  fi::PcdHeader h;
  const std::string text = std::string(kHeader) + "binary\n" + std::string(24, '\0');
  ASSERT_TRUE(check(text, why, &h)) << why;
  EXPECT_EQ(h.fields.size(), 3u);
  EXPECT_EQ(h.pointBytes(), 12u);
  EXPECT_EQ(h.points(), 2u);
  EXPECT_EQ(h.data_offset, text.size() - 24);
  EXPECT_TRUE(check(std::string(kHeader) + "ascii\n1 2 3\n4 5 6\n", why)) << why;
}

TEST(PcdHeader, BadHeadersAreRefusedWithTheReason) {
  const std::string binary = std::string(kHeader) + "binary\n" + std::string(24, '\0');
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "empty"},
      {"FIELDS x\n", "no DATA"},
      {binary.substr(0, binary.size() - 1), "binary data"},
      {replaced(binary, "SIZE 4 4 4", "SIZE 4 4 3"), "SIZE"},
      {replaced(binary, "TYPE F F F", "TYPE F F"), "one entry per field"},
      {replaced(binary, "WIDTH 2", "WIDTH -2"), "WIDTH"},
      {replaced(binary, "POINTS 2", "POINTS 3"), "POINTS"},
      {replaced(binary, "DATA binary", "DATA zip"), "DATA"},
      {replaced(binary, "WIDTH 2", "WIDTH 999999999999"), "WIDTH"},
      {std::string(kHeader) + "binary_compressed\n" + std::string(4, '\0'), "no sizes"},
      {replaced(binary, "FIELDS x", std::string("FIELDS CO\0Sx", 12)), "control characters"},
      {replaced(binary, "FIELDS x", "FIELDS x\x94\x94"), "non-ASCII"},  // PCL read freed memory (fuzz_pcd)
      {replaced(binary, "VERSION 0.7\n", "VERSION 0.7\n\r\r\n"), "blank header line"},
  };
  for (const auto& [text, expect] : cases) {
    std::string why;
    EXPECT_FALSE(check(text, why)) << expect;
    EXPECT_NE(why.find(expect), std::string::npos) << "'" << why << "' should say " << expect;
  }
}

// What PCL reads is checked before it is converted (found by fuzz_pcd: a z of COUNT 2 and a short ASCII body
// overflowed PCL's fromPCLPointCloud2).
TEST(PcdFile, FieldsAndPointsPclCannotConvertAreRefused) {
  const std::string dir = ::testing::TempDir();
  auto load = [&](const std::string& name, const std::string& text, std::string& why) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    fi::XyzCloud c;
    return fi::loadPcdXyz(path, c, why);
  };
  std::string why;
  const std::string good = std::string(kHeader) + "ascii\n1 2 3\n4 5 6\n";
  EXPECT_TRUE(load("good.pcd", good, why)) << why;
  EXPECT_FALSE(load("count2.pcd", replaced(replaced(good, "COUNT 1 1 1", "COUNT 1 1 2"), "1 2 3\n4 5 6", "1 2 3 3\n4 5 6 6"), why));
  EXPECT_NE(why.find("not one float32"), std::string::npos) << why;
  EXPECT_FALSE(load("double.pcd", replaced(replaced(good, "SIZE 4 4 4", "SIZE 8 8 8"), "TYPE F F F", "TYPE F F F"), why));
}

namespace {

// PCL's reading of the same file, as the reference: its x/y/z and organisation.
fi::XyzCloud pclReads(const std::string& path) {
  pcl::PointCloud<pcl::PointXYZ> c;
  fi::XyzCloud out;
  if (pcl::io::loadPCDFile(path, c) < 0) return out;
  out.width = static_cast<int>(c.width), out.height = static_cast<int>(c.height);
  for (const auto& p : c) out.points.push_back(p.getVector3fMap());
  return out;
}

// Equal point for point, NaN where the other has NaN.
void expectSame(const fi::XyzCloud& a, const fi::XyzCloud& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  ASSERT_EQ(a.points.size(), b.points.size()) << what;
  size_t differ = 0;
  for (size_t i = 0; i < a.points.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float u = a.points[i][c], v = b.points[i][c];
      differ += !(u == v || (std::isnan(u) && std::isnan(v)));
    }
  EXPECT_EQ(differ, 0u) << what;
}

}  // namespace

// Our reader against PCL's on every real PCD file in ../shared/data (ascii and binary_compressed, 4 point types).
TEST(PcdFile, RealFilesReadAsPclReadsThem) {
  const std::string root = std::string(FM_SOURCE_DIR) + "/../shared/data/pcd";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "SKIPPED: no ../shared/data/pcd next to the source tree";
  size_t files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".pcd") continue;
    fi::XyzCloud ours;
    std::string why;
    ASSERT_TRUE(fi::loadPcdXyz(e.path().string(), ours, why)) << why;
    expectSame(ours, pclReads(e.path().string()), e.path().string());
    ++files;
  }
  EXPECT_GE(files, 20u);
}

// Binary and binary_compressed as PCL writes them, with a NaN and fields around x/y/z.
TEST(PcdFile, BinaryAndCompressedReadAsWritten) {
  pcl::PointCloud<pcl::PointXYZRGBNormal> c(7, 3);
  for (size_t i = 0; i < c.size(); ++i) {
    c[i].x = 0.1f * i, c[i].y = -0.2f * i, c[i].z = 1.0f + i, c[i].normal_x = 0.5f, c[i].rgba = 0x00ff8000u + i;
  }
  c[4].x = c[4].y = c[4].z = std::numeric_limits<float>::quiet_NaN();
  fi::XyzCloud expected;
  expected.width = 7, expected.height = 3;
  for (const auto& p : c) expected.points.push_back(p.getVector3fMap());
  const std::string dir = ::testing::TempDir();
  pcl::io::savePCDFileBinary(dir + "/b.pcd", c);
  pcl::io::savePCDFileBinaryCompressed(dir + "/bc.pcd", c);
  for (const char* name : {"/b.pcd", "/bc.pcd"}) {
    fi::XyzCloud ours;
    std::string why;
    ASSERT_TRUE(fi::loadPcdXyz(dir + name, ours, why)) << why;
    expectSame(ours, expected, name);
  }
}

TEST(PcdFile, BodiesThatDoNotHoldThePointsAreRefused) {
  const std::string dir = ::testing::TempDir();
  auto refused = [&](const std::string& text, const std::string& expect) {
    std::ofstream(dir + "/bad.pcd", std::ios::binary) << text;
    fi::XyzCloud c;
    std::string why;
    EXPECT_FALSE(fi::loadPcdXyz(dir + "/bad.pcd", c, why)) << expect;
    EXPECT_NE(why.find(expect), std::string::npos) << "'" << why << "' should say " << expect;
  };
  const std::string ascii = std::string(kHeader) + "ascii\n";
  refused(ascii + "1 2 3\n4 5    \n", "values");
  refused(ascii + "1 2 3\n4 five 6\n", "not a number");
  refused(ascii + "1 2 3\n", "bytes cannot hold");
  std::string packed = std::string(kHeader) + "binary_compressed\n";
  const uint32_t sizes[2] = {4, 24};
  packed.append(reinterpret_cast<const char*>(sizes), 8).append("\x05\x01\x02\x03\x04\x05", 4);  // a literal run past its end
  refused(packed, "does not unpack");
}
