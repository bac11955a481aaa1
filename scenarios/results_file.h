// results.json: one scene's graded rows (scenarios/grading.h) and its plan, written atomically as
// the scene's last file; and read back by the report, the gate and a resumed batch.
#ifndef INGRESS_SCENARIOS_RESULTS_FILE_H_
#define INGRESS_SCENARIOS_RESULTS_FILE_H_

#include <string>
#include <vector>

#include "core/result.h"
#include "scenarios/grading.h"
#include "scenarios/scene_plan.h"

namespace ingress::scenarios {

// Extra facts about a scene beyond the metric rows: what each source found and why not.
struct SceneNotes {
  std::vector<std::pair<std::string, std::string>> notes;  // {source, sentence}
};

Status WriteSceneResults(const std::string& path, const ScenePlan& plan,
                         const std::vector<MetricRow>& rows, const SceneNotes& notes);
Result<std::vector<MetricRow>> ReadSceneResults(const std::string& path);

// The plan as JSON text (scene.json): every choice with units in the key names.
std::string SceneJson(const ScenePlan& plan);

}  // namespace ingress::scenarios

#endif  // INGRESS_SCENARIOS_RESULTS_FILE_H_
