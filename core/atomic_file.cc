#include "core/atomic_file.h"

#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace ingress {
namespace {

// This machine's name, as a file name can hold it ("" when it has none).
std::string HostName() {
  std::array<char, 256> name{};
  if (::gethostname(name.data(), name.size() - 1) != 0) return "";
  std::string host(name.data());
  for (char& c : host) {
    if (c == '/') c = '_';
  }
  return host;
}

// Unique per machine, process and call, so two threads writing the same target do not share a
// temporary, nor two cluster tasks on different nodes (equal pids) writing one file on a shared
// file system (every task of a sweep writes its batch.json).
std::string TemporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  static const std::string host = HostName();
  return path + ".tmp." + host + "." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

}  // namespace

Status WriteFileAtomically(const std::string& path,
                           const std::function<Status(const std::string& temporary_path)>& write) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    return Error{path, "cannot write: the folder " + parent.string() + " does not exist"};
  }
  if (fs::is_directory(path, ec)) return Error{path, "cannot write: it is a directory"};
  const std::string temporary = TemporaryPathFor(path);
  Status written = write(temporary);
  if (!written.ok()) {
    fs::remove(temporary, ec);
    return written;
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(temporary, ec);
    return Error{path, "cannot write: " + reason};
  }
  return OkStatus();
}

Status WriteTextFileAtomically(const std::string& path, std::string_view contents) {
  return WriteFileAtomically(path, [&](const std::string& temporary) -> Status {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return Error{path, "cannot write: cannot create " + temporary};
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) return Error{path, "cannot write: the write failed (disk full?)"};
    return OkStatus();
  });
}

}  // namespace ingress
