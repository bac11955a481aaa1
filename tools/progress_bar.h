// A progress bar on stderr with the time left, for long runs (a walkaround, a batch). On a
// terminal it redraws one line; otherwise (CI logs, pipes) it prints a line every tenth.
#ifndef INGRESS_TOOLS_PROGRESS_BAR_H_
#define INGRESS_TOOLS_PROGRESS_BAR_H_

#include <chrono>
#include <string>

namespace ingress::tools {

class ProgressBar {
 public:
  // `what` names the work ("walkaround"), `unit` the things counted ("frames").
  ProgressBar(std::string what, std::string unit, int total);
  // Reports that `done` of the total are finished.
  void Update(int done);
  // Ends the line (on a terminal) with the elapsed time.
  void Finish();

  // The line drawn for `done` of `total` after `elapsed` seconds (exposed for tests).
  static std::string Line(const std::string& what, const std::string& unit, int done, int total,
                          double elapsed);

 private:
  std::string what_, unit_;
  int total_;
  bool terminal_;
  int last_tenth_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ingress::tools

#endif  // INGRESS_TOOLS_PROGRESS_BAR_H_
