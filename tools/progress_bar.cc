#include "tools/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace ingress::tools {
namespace {

constexpr int kBarWidth = 30;

std::string Duration(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  std::ostringstream out;
  if (s >= 60) out << s / 60 << " min ";
  out << s % 60 << " s";
  return out.str();
}

}  // namespace

ProgressBar::ProgressBar(std::string what, std::string unit, int total)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(std::max(total, 1)),
      terminal_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

std::string ProgressBar::Line(const std::string& what, const std::string& unit, int done, int total,
                              double elapsed) {
  done = std::clamp(done, 0, total);
  const int filled = kBarWidth * done / total;
  std::ostringstream line;
  line << what << " [" << std::string(filled, '#') << std::string(kBarWidth - filled, '.') << "] "
       << done << "/" << total << " " << unit;
  if (done > 0 && done < total) {
    line << ", " << Duration(elapsed / done * (total - done)) << " left";
  } else if (done == total) {
    line << ", " << Duration(elapsed);
  }
  return line.str();
}

void ProgressBar::Update(int done) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (terminal_) {
    std::cerr << "\r" << Line(what_, unit_, done, total_, elapsed) << "\033[K" << std::flush;
    return;
  }
  const int tenth = 10 * std::clamp(done, 0, total_) / total_;
  if (tenth == last_tenth_) return;
  last_tenth_ = tenth;
  std::cerr << Line(what_, unit_, done, total_, elapsed) << "\n";
}

void ProgressBar::Finish() {
  if (terminal_) std::cerr << "\n";
}

}  // namespace ingress::tools
