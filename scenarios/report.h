// A batch's report (DESIGN.md, Files on disk): metrics.csv (every graded row), report.md (first a
// summary a reviewer reads at a glance: the gates missed, the worst row of every part with links
// to its scene folder and figure, the rows whose front/back was unresolved or wrong; then the
// accuracy table per part and sensor: median, 95th percentile and detection rates; the time per
// stage; the paper's own figures beside ours where it gives them) and figures/ (error
// histograms, and links to each scene's heightmaps with the estimates drawn over the truth).
#ifndef INGRESS_SCENARIOS_REPORT_H_
#define INGRESS_SCENARIOS_REPORT_H_

#include <string>
#include <vector>

#include "core/result.h"
#include "scenarios/gates.h"
#include "scenarios/metrics_table.h"

namespace ingress::scenarios {

struct ReportContext {
  std::string title;                       // the scenario's name
  std::vector<std::string> batch_folders;  // where the rows came from
  // Scene figures to link, relative to the report's folder (scenes/<id>/figures/model.png).
  std::vector<std::string> scene_figures;
  std::string report_folder;  // where figures/ is (WriteReport sets it)
  // The scenario's gates evaluated on the rows (empty when it has none).
  std::vector<GateOutcome> gates;
};

// report.md's text.
std::string ReportMarkdown(const CollectedRows& collected, const ReportContext& context);

// Writes metrics.csv, report.md and figures/*.png into `folder` (atomically, each file). A
// figure gnuplot cannot draw is named in report.md and in the returned warnings, not an error.
Result<std::vector<std::string>> WriteReport(const CollectedRows& collected,
                                             const ReportContext& context,
                                             const std::string& folder);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_REPORT_H_
