// A checking reader for the header of a PCD file (PCL's Point Cloud Data format, v0.5 to v0.7).
//
// PCL's own PCDReader::readHeader allocates width x height x point_step bytes before it looks at
// the file's size, so a 200-byte file that declares two billion points takes all the memory of the
// machine (measured: killed at 24 GB). This scanner reads only the header text, checks it for
// consistency and against the file's real size, and lets PCL parse the body only after that.
#ifndef INGRESS_PERCEPTION_INTERNAL_PCD_HEADER_H_
#define INGRESS_PERCEPTION_INTERNAL_PCD_HEADER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "perception/cloud_io.h"

namespace ingress::perception {

struct PcdField {
  std::string name;
  int size = 0;   // bytes per element: 1, 2, 4 or 8
  char type = 0;  // 'I' signed, 'U' unsigned, 'F' floating point
  int count = 1;  // elements per point
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  std::uint64_t points = 0;
  PcdEncoding encoding = PcdEncoding::kAscii;
  std::uint64_t data_offset = 0;       // byte where the body starts
  std::uint64_t point_step = 0;        // bytes per point in the binary body
  std::uint64_t values_per_point = 0;  // numbers per point (the sum of COUNT)
  int body_first_line = 0;             // line number (from 1) where an ascii body starts
  // VIEWPOINT: translation then rotation quaternion (tx ty tz qw qx qy qz); identity if absent.
  double viewpoint[7] = {0, 0, 0, 1, 0, 0, 0};

  const PcdField* Find(const std::string& name) const;
};

// Reads and checks the header of the PCD file at `path`: the keywords, field sizes and types,
// width x height = points, and that the file is large enough to hold the declared points.
Result<PcdHeader> ReadPcdHeader(const std::string& path);

// Checks an ascii body: exactly `points` rows of `values_per_point` numbers each. PCL's reader
// only prints a warning for a short or long row and returns a cloud with made-up values.
Status CheckPcdAsciiBody(const std::string& path, const PcdHeader& header);

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_INTERNAL_PCD_HEADER_H_
