// Writing 8-bit RGB and 16-bit greyscale PNG images (libpng), atomically. The heightmap images and
// the figures of the tools are made with these.
#ifndef INGRESS_PERCEPTION_INTERNAL_PNG_IMAGE_H_
#define INGRESS_PERCEPTION_INTERNAL_PNG_IMAGE_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/result.h"

namespace ingress::perception {

// Pixels row-major, row 0 at the top: width x height x 3 bytes.
Status WriteRgbPng(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& rgb);

// Pixels row-major, row 0 at the top, host byte order; `text` becomes tEXt chunks (key, value).
Status WriteGray16Png(const std::string& path, int width, int height,
                      const std::vector<std::uint16_t>& pixels,
                      const std::vector<std::pair<std::string, std::string>>& text = {});

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_PNG_IMAGE_H_
