#include "core/png_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/file_io.hpp"

namespace candela {
namespace {

namespace fs = std::filesystem;

class PngIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        fs::temp_directory_path() /
        ("candela_png_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string path(const std::string& name) const { return (directory_ / name).string(); }
  size_t file_count() const {
    return static_cast<size_t>(std::distance(fs::directory_iterator(directory_), {}));
  }

  fs::path directory_;
};

ImageRgba8 gradient(int width, int height) {
  ImageRgba8 image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.at(x, y) = {static_cast<uint8_t>(x * 7), static_cast<uint8_t>(y * 13),
                        static_cast<uint8_t>(x ^ y), static_cast<uint8_t>(255 - x)};
  return image;
}

TEST_F(PngIoTest, RoundTripIsExact) {
  ImageRgba8 image = gradient(37, 21);
  ASSERT_TRUE(write_png(path("a.png"), image).ok());
  Result<ImageRgba8> read = read_png(path("a.png"));
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read.value(), image);
  EXPECT_EQ(file_count(), 1u);  // no temporary left behind
}

TEST_F(PngIoTest, OverwriteReplacesWholeFile) {
  ASSERT_TRUE(write_png(path("a.png"), gradient(64, 64)).ok());
  ASSERT_TRUE(write_png(path("a.png"), gradient(3, 2)).ok());
  Result<ImageRgba8> read = read_png(path("a.png"));
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read->width(), 3);
  EXPECT_EQ(read->height(), 2);
}

TEST_F(PngIoTest, FailedWriteLeavesNothingAndNamesTheFile) {
  std::string target = path("missing_dir/out.png");
  Status status = write_png(target, gradient(4, 4));
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.error().find(target), std::string::npos) << status.error();
  EXPECT_FALSE(fs::exists(target));
  EXPECT_FALSE(write_png(path("empty.png"), ImageRgba8()).ok());
  EXPECT_FALSE(fs::exists(path("empty.png")));
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(PngIoTest, ReadErrorsNameFileAndReason) {
  Result<ImageRgba8> missing = read_png(path("nope.png"));
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("nope.png"), std::string::npos);

  std::ofstream(path("bad.png")) << "this is not a png";
  Result<ImageRgba8> bad = read_png(path("bad.png"));
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("bad.png"), std::string::npos);

  // A truncated PNG: the header is valid, the data is cut off.
  ASSERT_TRUE(write_png(path("whole.png"), gradient(50, 50)).ok());
  std::ifstream whole(path("whole.png"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(whole)), {});
  std::ofstream(path("cut.png"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_FALSE(read_png(path("cut.png")).ok());
}

TEST_F(PngIoTest, AtomicWriteOfRawBytes) {
  std::vector<unsigned char> bytes = {'h', 'i'};
  ASSERT_TRUE(write_file_atomically(path("raw.txt"), bytes).ok());
  std::ifstream in(path("raw.txt"));
  std::string text;
  in >> text;
  EXPECT_EQ(text, "hi");
}

}  // namespace
}  // namespace candela
