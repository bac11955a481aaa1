// PNG encoding uses libpng directly (PCL's own dependency): PCL's pcl::io::saveShortPNGFile goes
// through VTK and returns void, so a failed write could not be reported.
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

#include "core/atomic_file.h"

namespace ingress::perception {
namespace {

constexpr std::uint16_t kPngNoData = 0;
constexpr double kMillimetresPerMetre = 1000.0;
constexpr const char* kOriginXKey = "ingress.origin_x_m";
constexpr const char* kOriginYKey = "ingress.origin_y_m";
constexpr const char* kResolutionKey = "ingress.resolution_m";
// A PNG this large is not a heightmap of ours; refuse it rather than allocate for it.
constexpr std::uint64_t kMaxPixels = 2'000'000'000;

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// Everything libpng needs to write one image; `rows` point into caller-owned pixel memory.
struct PngImage {
  int width = 0;
  int height = 0;
  int bit_depth = 8;
  int color_type = PNG_COLOR_TYPE_GRAY;
  std::vector<png_bytep> rows;
  std::vector<std::pair<std::string, std::string>> text;
};

// libpng reports errors by longjmp; this function holds no object with a destructor between the
// setjmp and the calls that may jump, so the jump skips no cleanup.
bool EncodePng(std::FILE* file, const PngImage& image, const png_text* text, int text_count) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), image.bit_depth, image.color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (text_count > 0) png_set_text(png, info, text, text_count);
  png_write_info(png, info);
  if (image.bit_depth == 16) png_set_swap(png);  // PNG is big-endian; our pixels are host order
  png_write_image(png, const_cast<png_bytepp>(image.rows.data()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

Status WritePng(const std::string& path, const PngImage& image) {
  if (image.width == 0 || image.height == 0) {
    return Error{path, "cannot write an empty heightmap as PNG"};
  }
  return WriteFileAtomically(path, [&](const std::string& temporary) -> Status {
    File file(std::fopen(temporary.c_str(), "wb"));
    if (!file) return Error{path, "cannot write: cannot create " + temporary};
    std::vector<png_text> text(image.text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
      text[i].compression = PNG_TEXT_COMPRESSION_NONE;
      text[i].key = const_cast<char*>(image.text[i].first.c_str());
      text[i].text = const_cast<char*>(image.text[i].second.c_str());
    }
    if (!EncodePng(file.get(), image, text.data(), static_cast<int>(text.size()))) {
      return Error{path, "cannot write: PNG encoding failed"};
    }
    if (std::fflush(file.get()) != 0 || std::ferror(file.get())) {
      return Error{path, "cannot write: the write failed (disk full?)"};
    }
    return OkStatus();
  });
}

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
    png_read_row(png,
                 reinterpret_cast<png_bytep>(out.pixels.data() +
                                             static_cast<std::size_t>(r) * out.width),
                 nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
}

}  // namespace

Status WriteHeightmapPng16(const Heightmap& heightmap, const std::string& path) {
  const int cols = heightmap.cols();
  const int rows = heightmap.rows();
  std::vector<std::uint16_t> pixels(static_cast<std::size_t>(cols) * rows);
  PngImage image{cols, rows, 16, PNG_COLOR_TYPE_GRAY, std::vector<png_bytep>(rows), {}};
  for (int r = 0; r < rows; ++r) {
    const int grid_row = rows - 1 - r;
    std::uint16_t* out = pixels.data() + static_cast<std::size_t>(r) * cols;
    image.rows[r] = reinterpret_cast<png_bytep>(out);
    for (int c = 0; c < cols; ++c) {
      const float z = heightmap.at(c, grid_row);
      out[c] = Heightmap::HasData(z)
                   ? static_cast<std::uint16_t>(std::clamp(
                         std::lround(z * kMillimetresPerMetre), 1L,
                         static_cast<long>(std::numeric_limits<std::uint16_t>::max())))
                   : kPngNoData;
    }
  }
  image.text = {{kOriginXKey, ExactText(heightmap.origin().x())},
                {kOriginYKey, ExactText(heightmap.origin().y())},
                {kResolutionKey, ExactText(heightmap.resolution())}};
  return WritePng(path, image);
}

Result<Heightmap> ReadHeightmapPng16(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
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
    return Error{path, "no ingress geometry (origin and resolution text chunks): not a heightmap "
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

Status WriteHeightmapFigure(const Heightmap& heightmap, const std::string& path,
                            double max_height) {
  if (!(max_height > 0)) return Error{path, "the figure's saturation height must be positive"};
  constexpr int kChannels = 3;
  constexpr std::uint8_t kFull = 255;
  const int cols = heightmap.cols();
  const int rows = heightmap.rows();
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(cols) * rows * kChannels);
  PngImage image{cols, rows, 8, PNG_COLOR_TYPE_RGB, std::vector<png_bytep>(rows), {}};
  for (int r = 0; r < rows; ++r) {
    const int grid_row = rows - 1 - r;
    std::uint8_t* out = pixels.data() + static_cast<std::size_t>(r) * cols * kChannels;
    image.rows[r] = out;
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
  return WritePng(path, image);
}

}  // namespace ingress::perception
