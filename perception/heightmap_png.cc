// PNG decoding uses libpng directly, as png_image.cc does for encoding.
#include "perception/heightmap_png.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <vector>

#include "perception/internal/png_image.h"

namespace ingress::perception {
namespace {

constexpr std::uint16_t kPngNoData = 0;
constexpr double kMillimetresPerMetre = 1000.0;
constexpr const char* kOriginXKey = "ingress.origin_x_m";
constexpr const char* kOriginYKey = "ingress.origin_y_m";
constexpr const char* kResolutionKey = "ingress.resolution_m";
// A PNG this large is not a heightmap of ours; refuse it rather than allocate for it.
constexpr std::uint64_t kMaxPixels = 2'000'000'000;

struct InputFileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using InputFile = std::unique_ptr<std::FILE, InputFileCloser>;

std::string ExactText(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// The header and pixels of a 16-bit greyscale PNG, as read by DecodeGray16.
struct Gray16 {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  std::vector<std::uint16_t> pixels;
  std::vector<std::pair<std::string, std::string>> text;
  const char* failure = nullptr;  // set when the file is not what we read
};

// As EncodePng: nothing with a destructor is created between setjmp and the libpng calls; the
// pixel vector is sized before the jump point and only written through libpng.
void DecodeGray16(std::FILE* file, Gray16& out) {
  png_byte signature[8];
  if (std::fread(signature, 1, sizeof signature, file) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0) {
    out.failure = "not a PNG file";
    return;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_read_struct(&png, &info, nullptr);
    out.failure = "out of memory";
    return;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    out.failure = "corrupt or truncated PNG data";
    return;
  }
  png_init_io(png, file);
  png_set_sig_bytes(png, sizeof signature);
  png_read_info(png, info);
  out.width = png_get_image_width(png, info);
  out.height = png_get_image_height(png, info);
  if (png_get_bit_depth(png, info) != 16 || png_get_color_type(png, info) != PNG_COLOR_TYPE_GRAY) {
    png_destroy_read_struct(&png, &info, nullptr);
    out.failure = "not a 16-bit greyscale PNG";
    return;
  }
  if (static_cast<std::uint64_t>(out.width) * out.height > kMaxPixels) {
    png_destroy_read_struct(&png, &info, nullptr);
    out.failure = "the image is too large for a heightmap";
    return;
  }
  png_textp text = nullptr;
  const int text_count = png_get_text(png, info, &text, nullptr);
  for (int i = 0; i < text_count; ++i) out.text.emplace_back(text[i].key, text[i].text);
  png_set_swap(png);
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height);
  for (png_uint_32 r = 0; r < out.height; ++r) {
    png_read_row(
        png,
        reinterpret_cast<png_bytep>(out.pixels.data() + static_cast<std::size_t>(r) * out.width),
        nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
}

}  // namespace

Status WriteHeightmapPng16(const Heightmap& heightmap, const std::string& path) {
  const int cols = heightmap.cols();
  const int rows = heightmap.rows();
  if (cols == 0 || rows == 0) return Error{path, "cannot write an empty heightmap as PNG"};
  std::vector<std::uint16_t> pixels(static_cast<std::size_t>(cols) * rows);
  for (int r = 0; r < rows; ++r) {
    const int grid_row = rows - 1 - r;
    std::uint16_t* out = pixels.data() + static_cast<std::size_t>(r) * cols;
    for (int c = 0; c < cols; ++c) {
      const float z = heightmap.at(c, grid_row);
      out[c] = Heightmap::HasData(z)
                   ? static_cast<std::uint16_t>(
                         std::clamp(std::lround(z * kMillimetresPerMetre), 1L,
                                    static_cast<long>(std::numeric_limits<std::uint16_t>::max())))
                   : kPngNoData;
    }
  }
  return WriteGray16Png(path, cols, rows, pixels,
                        {{kOriginXKey, ExactText(heightmap.origin().x())},
                         {kOriginYKey, ExactText(heightmap.origin().y())},
                         {kResolutionKey, ExactText(heightmap.resolution())}});
}

Result<Heightmap> ReadHeightmapPng16(const std::string& path) {
  InputFile file(std::fopen(path.c_str(), "rb"));
  if (!file) return Error{path, "cannot open the file"};
  Gray16 image;
  DecodeGray16(file.get(), image);
  if (image.failure != nullptr) return Error{path, image.failure};
  double origin_x = NAN, origin_y = NAN, resolution = NAN;
  for (const auto& [key, value] : image.text) {
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (key == kOriginXKey) origin_x = number;
    if (key == kOriginYKey) origin_y = number;
    if (key == kResolutionKey) resolution = number;
  }
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y) || !(resolution > 0)) {
    return Error{path,
                 "no ingress geometry (origin and resolution text chunks): not a heightmap "
                 "written by ingress"};
  }
  const int cols = static_cast<int>(image.width);
  const int rows = static_cast<int>(image.height);
  Heightmap heightmap(Eigen::Vector2d(origin_x, origin_y), resolution, cols, rows);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const std::uint16_t mm = image.pixels[static_cast<std::size_t>(r) * cols + c];
      if (mm != kPngNoData) {
        heightmap.at(c, rows - 1 - r) = static_cast<float>(mm / kMillimetresPerMetre);
      }
    }
  }
  return heightmap;
}

std::vector<std::uint8_t> HeightmapFigurePixels(const Heightmap& heightmap, double max_height) {
  constexpr int kChannels = 3;
  constexpr std::uint8_t kFull = 255;
  const int cols = heightmap.cols();
  const int rows = heightmap.rows();
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(cols) * rows * kChannels);
  for (int r = 0; r < rows; ++r) {
    const int grid_row = rows - 1 - r;
    std::uint8_t* out = pixels.data() + static_cast<std::size_t>(r) * cols * kChannels;
    for (int c = 0; c < cols; ++c, out += kChannels) {
      const float z = heightmap.at(c, grid_row);
      if (!Heightmap::HasData(z)) {
        out[0] = kFull, out[1] = 0, out[2] = 0;
        continue;
      }
      const auto grey =
          static_cast<std::uint8_t>(std::lround(std::clamp(z / max_height, 0.0, 1.0) * kFull));
      out[0] = out[1] = out[2] = grey;
    }
  }
  return pixels;
}

Status WriteHeightmapFigure(const Heightmap& heightmap, const std::string& path,
                            double max_height) {
  if (!(max_height > 0)) return Error{path, "the figure's saturation height must be positive"};
  if (heightmap.cols() == 0 || heightmap.rows() == 0) {
    return Error{path, "cannot write an empty heightmap as PNG"};
  }
  return WriteRgbPng(path, heightmap.cols(), heightmap.rows(),
                     HeightmapFigurePixels(heightmap, max_height));
}

}  // namespace ingress::perception
