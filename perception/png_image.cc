// PNG encoding uses libpng directly (PCL's own dependency): PCL's pcl::io::saveShortPNGFile goes
// through VTK and returns void, so a failed write could not be reported.
#include "perception/internal/png_image.h"

#include <png.h>

#include <cstdio>
#include <memory>

#include "core/atomic_file.h"

namespace ingress::perception {
namespace {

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
    return Error{path, "cannot write an empty image as PNG"};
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

}  // namespace

Status WriteRgbPng(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& rgb) {
  if (rgb.size() != static_cast<std::size_t>(width) * height * 3) {
    return Error{path, "cannot write: the pixel buffer does not match the image size"};
  }
  PngImage image{width, height, 8, PNG_COLOR_TYPE_RGB, std::vector<png_bytep>(height), {}};
  for (int r = 0; r < height; ++r) {
    image.rows[r] = const_cast<png_bytep>(rgb.data() + static_cast<std::size_t>(r) * width * 3);
  }
  return WritePng(path, image);
}

Status WriteGray16Png(const std::string& path, int width, int height,
                      const std::vector<std::uint16_t>& pixels,
                      const std::vector<std::pair<std::string, std::string>>& text) {
  if (pixels.size() != static_cast<std::size_t>(width) * height) {
    return Error{path, "cannot write: the pixel buffer does not match the image size"};
  }
  PngImage image{width, height, 16, PNG_COLOR_TYPE_GRAY, std::vector<png_bytep>(height), text};
  for (int r = 0; r < height; ++r) {
    image.rows[r] = reinterpret_cast<png_bytep>(
        const_cast<std::uint16_t*>(pixels.data() + static_cast<std::size_t>(r) * width));
  }
  return WritePng(path, image);
}

}  // namespace ingress::perception
