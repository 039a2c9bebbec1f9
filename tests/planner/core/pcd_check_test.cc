#include "planner/core/pcd_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "planner/objects/object_database.h"
#include "planner/perception/pcd_io.h"
#include "tests/test_support.h"

namespace vantage {
namespace {

using ::testing::HasSubstr;

std::filesystem::path TempDir() {
  const std::filesystem::path dir =
      std::filesystem::path(VANTAGE_BINARY_DIR) / "test_output" / "pcd_check";
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path Write(const std::string& name, const std::string& bytes) {
  const std::filesystem::path path = TempDir() / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

const std::vector<PcdFieldSpec> kXyz = {{"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}};

std::string Header(const std::string& points, const std::string& data = "ascii",
                   const std::string& width = "") {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
         (width.empty() ? points : width) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         points + "\nDATA " + data + "\n";
}

// The message CheckPcdStream throws for `bytes`, or "" when it accepts them.
std::string Refusal(const std::string& bytes, const std::vector<PcdFieldSpec>& required = kXyz) {
  std::istringstream in(bytes);
  try {
    CheckPcdStream(in, bytes.size(), "c.pcd", required);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(PcdCheck, AcceptsWellFormedAsciiBinaryAndEmptyClouds) {
  EXPECT_EQ(Refusal(Header("2") + "0 0 0\n1 2 nan\n"), "");
  EXPECT_EQ(Refusal(Header("0")), "");
  EXPECT_EQ(Refusal(Header("1", "binary") + std::string(12, '\0')), "");
  std::istringstream in(Header("2") + "0 0 0\n\n1 2 3\r\n");
  const PcdHeader h = CheckPcdStream(in, in.str().size(), "c.pcd", kXyz);
  EXPECT_EQ(h.points, 2U);
  EXPECT_EQ(h.point_bytes, 12U);
  EXPECT_EQ(h.fields.size(), 3U);
}

TEST(PcdCheck, RefusesTextThatIsNotPcd) {
  EXPECT_THAT(Refusal("# vantage\n\nA C++ evaluation harness.\n"),
              HasSubstr("c.pcd:3: not a valid PCD file: unexpected header line"));
  EXPECT_THAT(Refusal(""), HasSubstr("the header ends before its DATA line"));
  EXPECT_THAT(Refusal(std::string("\x89PNG\r\n\x1a\n\0\0", 10)),
              HasSubstr("unexpected header line"));
}

TEST(PcdCheck, RefusesPointCountsThatAreNegativeHugeOrInconsistent) {
  EXPECT_THAT(Refusal(Header("-5", "ascii", "5")),
              HasSubstr("POINTS: one integer in [0, 20000000]"));
  EXPECT_THAT(Refusal(Header("4000000000", "ascii", "1")),
              HasSubstr("POINTS: one integer in [0, 20000000]"));
  EXPECT_THAT(Refusal(Header("3", "ascii", "2")), HasSubstr("POINTS 3 is not WIDTH x HEIGHT"));
  EXPECT_THAT(Refusal(Header("1e3", "ascii", "1")), HasSubstr("POINTS: one integer"));
}

TEST(PcdCheck, RefusesDataShorterThanTheHeaderClaims) {
  EXPECT_THAT(Refusal(Header("1000", "binary") + std::string(12, '\0')),
              HasSubstr("needs 12000 bytes, the file holds 12 after the header"));
  EXPECT_THAT(Refusal(Header("3") + "0 0 0\n1 1 1\n"),
              HasSubstr("ascii data: 2 point lines, the header says 3"));
  EXPECT_THAT(Refusal(Header("1") + "0 zero 0\n"), HasSubstr("point 0 is not 3 numbers"));
  EXPECT_THAT(Refusal(Header("1") + "0 0\n"), HasSubstr("point 0 is not 3 numbers"));
  EXPECT_THAT(Refusal(Header("1", "binary_compressed") + std::string(8, '\0')),
              HasSubstr("0 uncompressed bytes, the header's points need 12"));
}

TEST(PcdCheck, RefusesBadFieldDescriptions) {
  const std::string base = "VERSION 0.7\nFIELDS x y z\n";
  const std::string tail = "WIDTH 0\nPOINTS 0\nDATA ascii\n";
  EXPECT_THAT(Refusal(base + "SIZE 4 4\nTYPE F F F\n" + tail), HasSubstr("SIZE: 2 values for 3"));
  EXPECT_THAT(Refusal(base + "SIZE 4 4 3\nTYPE F F F\n" + tail), HasSubstr("1, 2, 4 or 8"));
  EXPECT_THAT(Refusal(base + "SIZE 4 4 4\nTYPE F F X\n" + tail), HasSubstr("F, I or U"));
  EXPECT_THAT(Refusal(base + "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 0\n" + tail),
              HasSubstr("COUNT of field 'z'"));
  EXPECT_THAT(Refusal(base + "SIZE 4 4 8\nTYPE F F F\n" + tail),
              HasSubstr("field 'z' must be TYPE F, SIZE 4, COUNT 1"));
  EXPECT_THAT(Refusal("VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\n" + tail),
              HasSubstr("field 'z' missing"));
  EXPECT_THAT(Refusal(Header("0") + "", {{"label", 'U', 4}}), HasSubstr("field 'label' missing"));
  EXPECT_THAT(Refusal("FIELDS x y z\nFIELDS x\n"), HasSubstr("FIELDS given twice"));
  EXPECT_THAT(Refusal(base + "SIZE 4 4 4\nTYPE F F F\nVIEWPOINT 0 0 nan 1 0 0 0\n" + tail),
              HasSubstr("VIEWPOINT: seven finite numbers"));
}

// The readers PCL serves: before these checks a README given as a PCD crashed inside PCL
// (segmentation fault), and POINTS -5 / 4e9 threw allocator messages naming no file.
TEST(PcdReaders, RefuseNonPcdFilesWithTheFileNamed) {
  const std::filesystem::path readme = testing::SourceDir() / "README.md";
  EXPECT_THAT([&] { planner::LoadPcdPoints(readme); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("README.md:")));
  EXPECT_THAT([&] { planner::ReadTemplateCloud(readme); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("README.md:")));
  const std::filesystem::path negative =
      Write("negative.pcd", Header("-5", "ascii", "5") + "0 0 0\n");
  EXPECT_THAT([&] { planner::LoadPcdPoints(negative); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("negative.pcd:10: ")));
  const std::filesystem::path huge = Write("huge.pcd", Header("4000000000", "binary", "1"));
  EXPECT_THAT([&] { planner::LoadPcdPoints(huge); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("huge.pcd:10: ")));
  const std::filesystem::path ok = Write("ok.pcd", Header("2") + "0 0 0\n1 2 3\n");
  EXPECT_EQ(planner::LoadPcdPoints(ok).size(), 2U);
}

TEST(PcdReaders, RefuseDirectoriesAndFifos) {
  EXPECT_THAT([&] { planner::LoadPcdPoints(TempDir()); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("is a directory")));
  const std::filesystem::path fifo = TempDir() / "fifo.pcd";
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // With no writer, opening the FIFO would block for ever: it must be refused before that.
  EXPECT_THAT([&] { planner::LoadPcdPoints(fifo); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("is a FIFO")));
  std::filesystem::remove(fifo);
}

}  // namespace
}  // namespace vantage
