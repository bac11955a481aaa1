#include "perception/heightmap_png.h"

#include <gtest/gtest.h>
#include <png.h>

#include <vector>

#include "tests/support/temp_dir.h"

namespace ingress::perception {
namespace {

using testing::TempDir;

Heightmap SmallMap() {
  Heightmap map(Eigen::Vector2d(-1.25, 0.5), 0.01, 4, 3);
  map.at(0, 0) = 0.3f;    // bottom-left cell, seen from above
  map.at(3, 2) = 1.7f;    // top-right cell
  map.at(1, 1) = -0.02f;  // below the ground: clamped to 1 mm, still "has data"
  map.at(2, 1) = 80.0f;   // above 65.535 m: clamped
  return map;
}

TEST(HeightmapPngTest, DataPngRoundTripsToTheMillimetre) {
  TempDir dir;
  const Heightmap map = SmallMap();
  const std::string path = dir.File("h.png");
  ASSERT_TRUE(WriteHeightmapPng16(map, path).ok());
  Result<Heightmap> read = ReadHeightmapPng16(path);
  ASSERT_TRUE(read.ok()) << read.error().Message();
  const Heightmap& back = read.value();
  EXPECT_EQ(back.cols(), 4);
  EXPECT_EQ(back.rows(), 3);
  EXPECT_DOUBLE_EQ(back.origin().x(), -1.25);
  EXPECT_DOUBLE_EQ(back.origin().y(), 0.5);
  EXPECT_DOUBLE_EQ(back.resolution(), 0.01);
  EXPECT_FLOAT_EQ(back.at(0, 0), 0.3f);
  EXPECT_FLOAT_EQ(back.at(3, 2), 1.7f);
  EXPECT_FLOAT_EQ(back.at(1, 1), 0.001f);
  EXPECT_FLOAT_EQ(back.at(2, 1), 65.535f);
  int with_data = 0;
  for (float z : back.heights()) with_data += Heightmap::HasData(z);
  EXPECT_EQ(with_data, 4);
}

// Reads the figure with libpng's simplified API, independently of the code under test.
std::vector<png_byte> ReadRgb(const std::string& path, int& width, int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_file(&image, path.c_str()));
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr));
  width = static_cast<int>(image.width);
  height = static_cast<int>(image.height);
  return pixels;
}

TEST(HeightmapPngTest, FigureIsGreyByHeightRedWithoutDataAndNorthUp) {
  TempDir dir;
  const std::string path = dir.File("fig.png");
  ASSERT_TRUE(WriteHeightmapFigure(SmallMap(), path, 1.0).ok());
  int width = 0, height = 0;
  const std::vector<png_byte> rgb = ReadRgb(path, width, height);
  ASSERT_EQ(width, 4);
  ASSERT_EQ(height, 3);
  auto pixel = [&](int x, int y) {
    const png_byte* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    return std::vector<int>{p[0], p[1], p[2]};
  };
  // Grid row 0 (smallest y) is the bottom image row.
  EXPECT_EQ(pixel(0, 2), (std::vector<int>{77, 77, 77}));     // 0.3 m of 1 m saturation
  EXPECT_EQ(pixel(3, 0), (std::vector<int>{255, 255, 255}));  // 1.7 m saturates
  EXPECT_EQ(pixel(1, 1), (std::vector<int>{0, 0, 0}));        // below ground: black
  EXPECT_EQ(pixel(0, 0), (std::vector<int>{255, 0, 0}));      // no data: red
}

TEST(HeightmapPngTest, BadFilesAreRefused) {
  TempDir dir;
  const std::string text = dir.Write("t.png", "not a png at all");
  Result<Heightmap> read = ReadHeightmapPng16(text);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().Message(), text + ": not a PNG file");

  const std::string figure = dir.File("fig.png");
  ASSERT_TRUE(WriteHeightmapFigure(SmallMap(), figure, 1.0).ok());
  read = ReadHeightmapPng16(figure);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().what.find("not a 16-bit greyscale PNG"), std::string::npos);

  const std::string data = dir.File("h.png");
  ASSERT_TRUE(WriteHeightmapPng16(SmallMap(), data).ok());
  const std::string bytes = testing::ReadFile(data);
  const std::string cut = dir.Write("cut.png", bytes.substr(0, bytes.size() / 2));
  read = ReadHeightmapPng16(cut);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().what.find("corrupt or truncated"), std::string::npos);

  EXPECT_FALSE(ReadHeightmapPng16(dir.File("missing.png")).ok());
}

TEST(HeightmapPngTest, EmptyHeightmapAndBadSaturationAreErrors) {
  TempDir dir;
  const Heightmap empty(Eigen::Vector2d::Zero(), 0.01, 0, 0);
  EXPECT_FALSE(WriteHeightmapPng16(empty, dir.File("e.png")).ok());
  EXPECT_FALSE(WriteHeightmapFigure(SmallMap(), dir.File("f.png"), 0.0).ok());
  EXPECT_FALSE(std::filesystem::exists(dir.File("e.png")));
}

}  // namespace
}  // namespace ingress::perception
