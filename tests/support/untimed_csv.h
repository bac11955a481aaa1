// A metrics.csv (or tune.csv) without its timing columns (time_*, *_time_ms), which no two runs
// share: what two runs of the same scenes must agree on cell for cell.
#ifndef INGRESS_TESTS_SUPPORT_UNTIMED_CSV_H_
#define INGRESS_TESTS_SUPPORT_UNTIMED_CSV_H_

#include <sstream>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace ingress::testing {

inline std::vector<std::vector<std::string>> UntimedCsv(const std::string& path) {
  std::vector<std::vector<std::string>> table;
  std::istringstream lines(ReadFile(path));
  std::vector<bool> timing;
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (timing.empty()) {
      for (const std::string& name : cells)
        timing.push_back(name.starts_with("time_") || name.ends_with("_time_ms"));
    }
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i >= timing.size() || !timing[i]) kept.push_back(cells[i]);
    }
    table.push_back(kept);
  }
  return table;
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_UNTIMED_CSV_H_
