#include "perception/cloud_io.h"

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <exception>
#include <fstream>
#include <initializer_list>

#include "core/atomic_file.h"
#include "perception/internal/pcd_header.h"
#include "perception/pcl_console.h"

namespace ingress::perception {
namespace {

// One field a point type needs, with the PCD type it must have.
struct RequiredField {
  const char* name;
  char type;  // 'F' float or 'U' unsigned, always 4 bytes and one element
};

// PCL's conversion silently leaves a field at zero when the file's type differs, which would be a
// wrong cloud rather than an error, so the types are checked first.
Status CheckFields(const std::string& path, const PcdHeader& header,
                   std::initializer_list<RequiredField> fields) {
  for (const RequiredField& required : fields) {
    const PcdField* field = header.Find(required.name);
    if (field == nullptr) {
      return Error{path, std::string("the cloud has no '") + required.name + "' field"};
    }
    if (field->type != required.type || field->size != 4 || field->count != 1) {
      return Error{path, std::string("field '") + required.name + "' is " + field->type + " " +
                             std::to_string(field->size) + " x " + std::to_string(field->count) +
                             "; ingress reads " + required.type + " 4 x 1"};
    }
  }
  return OkStatus();
}

template <typename PointT>
Result<LoadedCloud<PointT>> ReadPcd(const std::string& path, const CloudReadOptions& options,
                                    std::initializer_list<RequiredField> required_fields) {
  Result<PcdHeader> header = ReadPcdHeader(path);
  if (!header.ok()) return header.error();
  INGRESS_RETURN_IF_ERROR(CheckFields(path, header.value(), required_fields));
  if (header.value().encoding == PcdEncoding::kAscii) {
    INGRESS_RETURN_IF_ERROR(CheckPcdAsciiBody(path, header.value()));
  }
  LoadedCloud<PointT> loaded;
  loaded.encoding = header.value().encoding;
  if (header.value().points == 0) {
    // PCL's reader and its conversions index data[0] of an empty buffer (undefined behaviour,
    // caught by UBSan): an empty cloud is made here from the header alone.
    const double* v = header.value().viewpoint;
    loaded.cloud.sensor_origin_ = Eigen::Vector4f(float(v[0]), float(v[1]), float(v[2]), 0.0f);
    loaded.cloud.sensor_orientation_ =
        Eigen::Quaternionf(float(v[3]), float(v[4]), float(v[5]), float(v[6]));
    return loaded;
  }
  QuietPclConsole();  // our error names the file and the fault (pcl_console.h)
  try {
    pcl::PCDReader reader;
    if (reader.read(path, loaded.cloud) < 0) {
      return Error{path, "PCL could not parse the point data (malformed or truncated body)"};
    }
  } catch (const std::exception& e) {
    return Error{path, std::string("PCL could not read the file: ") + e.what()};
  }
  if (options.drop_non_finite) loaded.dropped_non_finite = DropNonFinitePoints(loaded.cloud);
  return loaded;
}

// PCL refuses to write a cloud without points ("no data"), but an empty view (a blank frame, a
// crop that kept nothing) is a result a dataset must keep: the header alone is a valid PCD.
template <typename PointT>
Status WriteEmptyPcd(const std::string& path, const std::string& temporary,
                     const pcl::PointCloud<PointT>& cloud, PcdEncoding encoding) {
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out) return Error{path, "cannot write: cannot create " + temporary};
  out << pcl::PCDWriter::generateHeader(cloud, 0);
  switch (encoding) {
    case PcdEncoding::kAscii:
      out << "DATA ascii\n";
      break;
    case PcdEncoding::kBinary:
      out << "DATA binary\n";
      break;
    case PcdEncoding::kBinaryCompressed:
      out << "DATA binary_compressed\n";
      break;
  }
  out.close();
  if (!out) return Error{path, "cannot write: the write failed (disk full?)"};
  return OkStatus();
}

template <typename PointT>
Status Write(const std::string& path, const pcl::PointCloud<PointT>& cloud, PcdEncoding encoding) {
  if (cloud.size() != static_cast<std::size_t>(cloud.width) * cloud.height) {
    return Error{path, "cannot write: the cloud's width x height (" + std::to_string(cloud.width) +
                           " x " + std::to_string(cloud.height) + ") is not its size (" +
                           std::to_string(cloud.size()) + ")"};
  }
  return WriteFileAtomically(path, [&](const std::string& temporary) -> Status {
    if (cloud.empty()) return WriteEmptyPcd(path, temporary, cloud, encoding);
    QuietPclConsole();
    pcl::PCDWriter writer;
    int rc = -1;
    try {
      switch (encoding) {
        case PcdEncoding::kAscii:
          rc = writer.writeASCII(temporary, cloud);
          break;
        case PcdEncoding::kBinary:
          rc = writer.writeBinary(temporary, cloud);
          break;
        case PcdEncoding::kBinaryCompressed:
          rc = writer.writeBinaryCompressed(temporary, cloud);
          break;
      }
    } catch (const std::exception& e) {
      return Error{path, std::string("cannot write: ") + e.what()};
    }
    if (rc < 0) return Error{path, "cannot write: PCL failed to write the cloud"};
    return OkStatus();
  });
}

}  // namespace

template <typename PointT>
std::size_t DropNonFinitePoints(pcl::PointCloud<PointT>& cloud) {
  std::size_t kept = 0;
  for (const PointT& point : cloud.points) {
    if (std::isfinite(point.x) && std::isfinite(point.y) && std::isfinite(point.z)) {
      cloud.points[kept++] = point;
    }
  }
  const std::size_t dropped = cloud.size() - kept;
  if (dropped > 0) {
    cloud.points.resize(kept);
    cloud.width = static_cast<std::uint32_t>(kept);
    cloud.height = 1;
  }
  cloud.is_dense = true;
  return dropped;
}

template std::size_t DropNonFinitePoints(pcl::PointCloud<pcl::PointXYZ>&);
template std::size_t DropNonFinitePoints(pcl::PointCloud<pcl::PointXYZI>&);
template std::size_t DropNonFinitePoints(pcl::PointCloud<pcl::PointXYZL>&);

Result<LoadedCloud<pcl::PointXYZ>> ReadPcdXyz(const std::string& path,
                                              const CloudReadOptions& options) {
  return ReadPcd<pcl::PointXYZ>(path, options, {{"x", 'F'}, {"y", 'F'}, {"z", 'F'}});
}

Result<LoadedCloud<pcl::PointXYZI>> ReadPcdXyzi(const std::string& path,
                                                const CloudReadOptions& options) {
  return ReadPcd<pcl::PointXYZI>(path, options,
                                 {{"x", 'F'}, {"y", 'F'}, {"z", 'F'}, {"intensity", 'F'}});
}

Result<LoadedCloud<pcl::PointXYZL>> ReadPcdXyzl(const std::string& path,
                                                const CloudReadOptions& options) {
  return ReadPcd<pcl::PointXYZL>(path, options,
                                 {{"x", 'F'}, {"y", 'F'}, {"z", 'F'}, {"label", 'U'}});
}

Status WritePcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                PcdEncoding encoding) {
  return Write(path, cloud, encoding);
}

Status WritePcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZI>& cloud,
                PcdEncoding encoding) {
  return Write(path, cloud, encoding);
}

Status WritePcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZL>& cloud,
                PcdEncoding encoding) {
  return Write(path, cloud, encoding);
}

}  // namespace ingress::perception
