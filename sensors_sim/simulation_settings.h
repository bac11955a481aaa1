// The simulated sensors' and the walkaround's settings as one tree beside the perception's: the
// same YAML, `--set`, validation and dump (core/settings_table.h), so a scenario file or the
// command line can switch the Xtion's sunlight on or raise the Hokuyo's noise.
//
// Keys: xtion.* (XtionConfig), hokuyo.* (HokuyoConfig), d435i.* and d455.* (RealSenseConfig),
// mid360.* (Mid360Config, with mid360.walk_speed and mid360.turn_rate_deg the head's motion in a
// scene),
// walkaround.* (WalkaroundConfig, with walkaround.tsdf.* its TsdfConfig). Defaults and their
// sources are in those structs.
#ifndef INGRESS_SENSORS_SIM_SIMULATION_SETTINGS_H_
#define INGRESS_SENSORS_SIM_SIMULATION_SETTINGS_H_

#include <string>
#include <string_view>

#include "core/result.h"
#include "core/settings_table.h"
#include "sensors_sim/hokuyo.h"
#include "sensors_sim/mid360.h"
#include "sensors_sim/realsense.h"
#include "sensors_sim/walkaround.h"
#include "sensors_sim/xtion.h"

namespace ingress::sensors_sim {

struct SimulationSettings {
  XtionConfig xtion;
  HokuyoConfig hokuyo;
  RealSenseConfig d435i;
  RealSenseConfig d455 = D455Config();
  Mid360Config mid360;
  WalkaroundConfig walkaround;
};

const SettingsTable<SimulationSettings>& SimulationSettingsTable();

// The table's ranges and orderings, then the walkaround's own checks (ValidateWalkaroundConfig).
Status ValidateSimulationSettings(const SimulationSettings& settings);

}  // namespace ingress::sensors_sim

#endif  // INGRESS_SENSORS_SIM_SIMULATION_SETTINGS_H_
