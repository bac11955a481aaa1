// Heightmaps as PNG images: a 16-bit data image that reads back into a Heightmap, and the colour
// figure of the paper's Fig. 4 (height as grey intensity, no data in red).
//
// Image row 0 is the grid's top row (largest y), so that with +x to the right the picture is the
// vehicle seen from above with +y up, as in the paper's figures.
#ifndef INGRESS_PERCEPTION_HEIGHTMAP_PNG_H_
#define INGRESS_PERCEPTION_HEIGHTMAP_PNG_H_

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "perception/heightmap.h"

namespace ingress::perception {

// 16-bit greyscale, one pixel a cell, the height in millimetres; 0 means no data. Heights are
// clamped to [1, 65535] mm (so a cell at or below the ground still reads as "has data"). The grid's
// origin and resolution go into text chunks so ReadHeightmapPng16 restores the geometry.
Status WriteHeightmapPng16(const Heightmap& heightmap, const std::string& path);

// Reads a file written by WriteHeightmapPng16 (heights rounded to the millimetre).
Result<Heightmap> ReadHeightmapPng16(const std::string& path);

// 8-bit RGB: grey intensity proportional to height, saturating at `max_height` metres; cells
// without data red (paper Fig. 4).
Status WriteHeightmapFigure(const Heightmap& heightmap, const std::string& path, double max_height);
// The figure's pixels (row-major RGB, row 0 the grid's top row), for callers that draw on it.
// Contract: max_height > 0.
std::vector<std::uint8_t> HeightmapFigurePixels(const Heightmap& heightmap, double max_height);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_HEIGHTMAP_PNG_H_
