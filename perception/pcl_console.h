// PCL's console: the library speaks through its results, not through PCL's messages.
//
// PCL prints its own diagnostics to stderr at the "error" level for data that is merely
// degenerate (RANSAC on collinear points prints "[pcl::SampleConsensusModelPlane::isSampleGood]
// Sample points too similar or collinear!" for every rejected sample: a thousand lines for a
// three-point cloud), while our result already says what is wrong with the cloud. PCL 1.13 has no
// hook to route its console, so every place in the library that runs a PCL algorithm first calls
// QuietPclConsole(), which lowers PCL's verbosity to L_ALWAYS once per process. A program that
// wants PCL's messages back sets pcl::console::setVerbosityLevel after its first call.
#ifndef INGRESS_PERCEPTION_PCL_CONSOLE_H_
#define INGRESS_PERCEPTION_PCL_CONSOLE_H_

namespace ingress::perception {

// Thread-safe; only the first call changes the level.
void QuietPclConsole();

}  // namespace ingress::perception

#endif  // INGRESS_PERCEPTION_PCL_CONSOLE_H_
