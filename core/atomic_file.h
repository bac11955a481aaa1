// Atomic file output: write to a temporary file beside the target, then rename over it, so a reader
// (or a resumed batch) sees either the old file or the whole new one, never half of it.
#ifndef INGRESS_CORE_ATOMIC_FILE_H_
#define INGRESS_CORE_ATOMIC_FILE_H_

#include <functional>
#include <string>
#include <string_view>

#include "core/result.h"

namespace ingress {

// Calls `write(temporary_path)`; if it succeeds, renames the temporary file to `path`. On any
// failure the temporary file is removed and `path` is left as it was.
Status WriteFileAtomically(const std::string& path,
                           const std::function<Status(const std::string& temporary_path)>& write);

// Writes `contents` to `path` atomically.
Status WriteTextFileAtomically(const std::string& path, std::string_view contents);

}  // namespace ingress

#endif  // INGRESS_CORE_ATOMIC_FILE_H_
