// The PCD header check that stands before PCL's reader (PCL 1.13 crashes on an empty file, found by fuzz_pcd).
#include <gtest/gtest.h>

#include <fstream>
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
