#include "perception/pcl_console.h"

#include <pcl/console/print.h>

#include <mutex>

namespace ingress::perception {

void QuietPclConsole() {
  static std::once_flag once;
  std::call_once(once, [] { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); });
}

}  // namespace ingress::perception
