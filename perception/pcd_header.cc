#include "perception/internal/pcd_header.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace ingress::perception {
namespace {

constexpr const char* kNotPcd = "not a PCD file (it does not start with a PCD header)";
// A real header is a few hundred bytes; past this the file is not a PCD.
constexpr std::size_t kMaxHeaderBytes = 64 * 1024;
// A binary_compressed body starts with two 32-bit sizes (compressed, uncompressed).
constexpr std::uint64_t kCompressedPrefixBytes = 8;
// An ASCII point holds at least one digit and one separator per value.
constexpr std::uint64_t kMinAsciiBytesPerValue = 2;

std::vector<std::string> SplitWords(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

// A header line (not empty, not a comment) PCL reads as we do: it starts with a word, and holds no
// control character but tabs between words and the carriage return of a CRLF file at its end.
Status CheckHeaderLine(const std::string& line) {
  if (line[0] == ' ' || line[0] == '\t' || line[0] == '\r') {
    return Error{"", "a header line starts with white space (PCL would stop reading the header)"};
  }
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto byte = static_cast<unsigned char>(line[i]);
    const bool allowed = line[i] == '\t' || (line[i] == '\r' && i + 1 == line.size());
    if ((byte < 0x20 && !allowed) || byte == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", byte);
      return Error{"", std::string("a header line holds the control character ") + code +
                           " (PCL would stop reading the header)"};
    }
  }
  return OkStatus();
}

// PCL's header reader does not stop at the DATA line: it reads on line by line, skips empty lines
// and comments, and takes a line whose first word begins with a keyword as more header; the first
// other line ends it (PCL 1.13, PCDReader::readHeader). A body whose first bytes read so (binary
// data can) would give PCL another header than ours, and a FIELDS line without names crashes it,
// so such a file is refused. `in` is just past the DATA line.
Status CheckBodyStart(const std::string& path, std::istream& in) {
  static constexpr const char* kKeywords[] = {"VERSION", "FIELDS", "COLUMNS",  "SIZE",
                                              "TYPE",    "COUNT",  "WIDTH",    "HEIGHT",
                                              "POINTS",  "DATA",   "VIEWPOINT"};
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::string first = line.substr(0, line.find_first_of("\t\r "));
    for (const char* keyword : kKeywords) {
      if (first.rfind(keyword, 0) == 0) {
        return Error{path, std::string("the data after the DATA line begins with what PCL reads "
                                       "as one more header line (") +
                               keyword + "): a corrupt body"};
      }
    }
    break;
  }
  return OkStatus();
}

bool ParseUnsigned(const std::string& text, std::uint64_t& out) {
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

std::string LineRef(const std::string& path, int line) { return path + ":" + std::to_string(line); }

}  // namespace

const PcdField* PcdHeader::Find(const std::string& name) const {
  for (const PcdField& field : fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

Result<PcdHeader> ReadPcdHeader(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path, "no such file"};
  if (std::filesystem::is_directory(path, ec)) return Error{path, "is a directory, not a PCD file"};
  const std::uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return Error{path, "cannot read the file size: " + ec.message()};
  if (file_size == 0) return Error{path, "the file is empty"};

  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the file"};

  PcdHeader header;
  std::vector<int> sizes;
  std::vector<char> types;
  std::vector<int> counts;
  bool has_width = false, has_height = false, has_points = false, has_data = false;
  bool seen_keyword = false;
  int line_number = 0;
  std::uint64_t consumed = 0;  // bytes of header read so far (tellg is -1 once eof is hit)
  std::string line;
  while (!has_data && std::getline(in, line)) {
    ++line_number;
    consumed += line.size() + (in.eof() ? 0 : 1);
    if (consumed > kMaxHeaderBytes) {
      return Error{path, "no DATA line in the first 64 KiB: not a PCD file"};
    }
    if (line.empty() || line[0] == '#') continue;
    const std::string where = LineRef(path, line_number);
    // PCL 1.13's header reader splits a line at spaces, tabs and carriage returns only, and at
    // the first line that does not begin with a keyword (an indented or blank-looking line, a
    // form feed) it stops without an error, having read no fields; its reader then indexes the
    // empty field list and crashes (found by fuzzing). So such a line is refused here.
    if (const Status layout = CheckHeaderLine(line); !layout.ok()) {
      if (!seen_keyword) return Error{path, kNotPcd};
      return Error{where, layout.error().what};
    }
    if (line.back() == '\r') line.pop_back();  // a CRLF file
    const std::vector<std::string> words = SplitWords(line);
    const std::string& key = words[0];
    const std::vector<std::string> values(words.begin() + 1, words.end());
    if (!seen_keyword && key != "VERSION" && key != "FIELDS" && key != "COLUMNS") {
      return Error{path, kNotPcd};
    }
    seen_keyword = true;
    if (key == "VERSION") {
      continue;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      for (const std::string& name : values) header.fields.push_back({name});
    } else if (key == "SIZE") {
      for (const std::string& value : values) {
        std::uint64_t size = 0;
        if (!ParseUnsigned(value, size) || (size != 1 && size != 2 && size != 4 && size != 8)) {
          return Error{where, "SIZE '" + value + "' is not 1, 2, 4 or 8"};
        }
        sizes.push_back(static_cast<int>(size));
      }
    } else if (key == "TYPE") {
      for (const std::string& value : values) {
        if (value.size() != 1 || std::strchr("IUF", value[0]) == nullptr) {
          return Error{where, "TYPE '" + value + "' is not I, U or F"};
        }
        types.push_back(value[0]);
      }
    } else if (key == "COUNT") {
      for (const std::string& value : values) {
        std::uint64_t count = 0;
        if (!ParseUnsigned(value, count) || count == 0 || count > 1'000'000) {
          return Error{where, "COUNT '" + value + "' is not a positive element count"};
        }
        counts.push_back(static_cast<int>(count));
      }
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      std::uint64_t value = 0;
      if (values.size() != 1 || !ParseUnsigned(values[0], value)) {
        return Error{where, key + " must be one whole number, got '" + line + "'"};
      }
      if (key == "WIDTH") header.width = value, has_width = true;
      if (key == "HEIGHT") header.height = value, has_height = true;
      if (key == "POINTS") header.points = value, has_points = true;
    } else if (key == "VIEWPOINT") {
      if (values.size() != 7)
        return Error{where, "VIEWPOINT needs 7 numbers (tx ty tz qw qx qy qz)"};
      for (int i = 0; i < 7; ++i) {
        char* end = nullptr;
        header.viewpoint[i] = std::strtod(values[i].c_str(), &end);
        if (end != values[i].c_str() + values[i].size() || !std::isfinite(header.viewpoint[i])) {
          return Error{where, "VIEWPOINT value '" + values[i].substr(0, 40) + "' is not a number"};
        }
      }
    } else if (key == "DATA") {
      if (values.size() != 1)
        return Error{where, "DATA needs one of ascii, binary, binary_compressed"};
      if (values[0] == "ascii") {
        header.encoding = PcdEncoding::kAscii;
      } else if (values[0] == "binary") {
        header.encoding = PcdEncoding::kBinary;
      } else if (values[0] == "binary_compressed") {
        header.encoding = PcdEncoding::kBinaryCompressed;
      } else {
        return Error{where, "unknown DATA encoding '" + values[0] + "'"};
      }
      has_data = true;
    } else {
      return Error{where, "unknown header keyword '" + key.substr(0, 40) + "'"};
    }
  }
  if (!has_data) return Error{path, "the header ends without a DATA line: truncated or not a PCD"};
  header.data_offset = consumed;
  INGRESS_RETURN_IF_ERROR(CheckBodyStart(path, in));
  header.body_first_line = line_number + 1;

  if (header.fields.empty()) return Error{path, "the header has no FIELDS"};
  if (counts.empty()) counts.assign(header.fields.size(), 1);
  if (sizes.size() != header.fields.size() || types.size() != header.fields.size() ||
      counts.size() != header.fields.size()) {
    return Error{path, "FIELDS, SIZE, TYPE and COUNT list different numbers of fields"};
  }
  std::uint64_t& values_per_point = header.values_per_point;
  for (std::size_t i = 0; i < header.fields.size(); ++i) {
    header.fields[i].size = sizes[i];
    header.fields[i].type = types[i];
    header.fields[i].count = counts[i];
    header.point_step += static_cast<std::uint64_t>(sizes[i]) * counts[i];
    values_per_point += counts[i];
  }
  if (!has_width) return Error{path, "the header has no WIDTH"};
  if (!has_height) header.height = 1;
  // Both are at most 2^32 (PCL stores them as uint32), so the product does not overflow.
  if (header.width > UINT32_MAX || header.height > UINT32_MAX) {
    return Error{path, "WIDTH or HEIGHT is larger than a PCD can hold"};
  }
  if (!has_points) header.points = header.width * header.height;
  if (header.points != header.width * header.height) {
    return Error{path, "POINTS " + std::to_string(header.points) + " is not WIDTH x HEIGHT = " +
                           std::to_string(header.width * header.height)};
  }

  std::uint64_t binary_bytes = 0;  // the body of a binary file
  std::uint64_t ascii_bytes = 0;   // the least an ascii body can take
  if (__builtin_mul_overflow(header.points, header.point_step, &binary_bytes) ||
      __builtin_mul_overflow(header.points, values_per_point * kMinAsciiBytesPerValue,
                             &ascii_bytes)) {
    return Error{path, "declares " + std::to_string(header.points) +
                           " points, more data than any file can hold"};
  }
  const std::uint64_t body_bytes = file_size - header.data_offset;
  std::uint64_t needed = 0;
  switch (header.encoding) {
    case PcdEncoding::kBinary:
      needed = binary_bytes;
      break;
    case PcdEncoding::kAscii:
      needed = ascii_bytes - (header.points ? 1 : 0);  // the last value needs no separator
      break;
    case PcdEncoding::kBinaryCompressed: {
      if (header.points == 0) break;
      if (body_bytes < kCompressedPrefixBytes) {
        return Error{path, "truncated: the compressed body has no size prefix"};
      }
      std::uint32_t compressed = 0, uncompressed = 0;
      in.seekg(static_cast<std::streamoff>(header.data_offset));
      in.read(reinterpret_cast<char*>(&compressed), sizeof compressed);
      in.read(reinterpret_cast<char*>(&uncompressed), sizeof uncompressed);
      if (!in) return Error{path, "truncated: cannot read the compressed body's size prefix"};
      if (uncompressed != binary_bytes) {
        return Error{path, "the compressed body unpacks to " + std::to_string(uncompressed) +
                               " bytes, but " + std::to_string(header.points) + " points need " +
                               std::to_string(binary_bytes)};
      }
      needed = kCompressedPrefixBytes + compressed;
      break;
    }
  }
  if (body_bytes < needed) {
    return Error{path, "truncated: " + std::to_string(header.points) + " points need at least " +
                           std::to_string(needed) + " bytes of data, the file has " +
                           std::to_string(body_bytes)};
  }
  return header;
}

Status CheckPcdAsciiBody(const std::string& path, const PcdHeader& header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the file"};
  in.seekg(static_cast<std::streamoff>(header.data_offset));
  std::uint64_t rows = 0;
  int line_number = header.body_first_line - 1;
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream words(line);
    std::uint64_t values = 0;
    for (std::string word; words >> word; ++values) {
      char* end = nullptr;
      std::strtod(word.c_str(), &end);  // accepts nan and inf, which PCD allows
      if (end != word.c_str() + word.size()) {
        return Error{LineRef(path, line_number), "'" + word.substr(0, 40) + "' is not a number"};
      }
    }
    if (values == 0) continue;  // PCL skips blank lines too
    ++rows;
    if (rows > header.points) {
      return Error{LineRef(path, line_number),
                   "more rows than the " + std::to_string(header.points) + " points declared"};
    }
    if (values != header.values_per_point) {
      return Error{LineRef(path, line_number),
                   "point " + std::to_string(rows) + " has " + std::to_string(values) +
                       " values; the header declares " + std::to_string(header.values_per_point)};
    }
  }
  if (rows != header.points) {
    return Error{path, "truncated: " + std::to_string(rows) + " rows of the " +
                           std::to_string(header.points) + " points declared"};
  }
  return OkStatus();
}

}  // namespace ingress::perception
