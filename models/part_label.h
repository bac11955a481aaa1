// Part labels: the stable integer and name of every kind of thing a simulated point can hit.
//
// The numbers are part of the file formats (truth.json, the MJCF geom `user` value, per-point
// labels in the simulated clouds): never renumber one, only add.
#ifndef INGRESS_MODELS_PART_LABEL_H_
#define INGRESS_MODELS_PART_LABEL_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace ingress::models {

enum class PartLabel : std::uint8_t {
  kNone = 0,  // no surface: a pixel or ray that hit nothing
  kGround = 1,
  kClutter = 2,
  kBody = 10,   // chassis and body shell
  kWheel = 11,  // road wheels and tyres
  kFloor = 12,  // the floor panel the robot steps onto
  kSeatCushion = 13,
  kSeatBack = 14,
  kDashboard = 15,
  kHood = 16,
  kSteeringColumn = 17,
  kSteeringRim = 18,  // the rim of the steering wheel (what a hand grips)
  kSteeringSpoke = 19,
  kSteeringHub = 20,
  kPedal = 21,
  kCargoBed = 22,
  kRollBar = 23,
};

struct PartLabelInfo {
  PartLabel label;
  std::string_view name;  // snake_case, used in URDF link and MJCF geom names
};

inline constexpr std::array kPartLabels = {
    PartLabelInfo{PartLabel::kNone, "none"},
    PartLabelInfo{PartLabel::kGround, "ground"},
    PartLabelInfo{PartLabel::kClutter, "clutter"},
    PartLabelInfo{PartLabel::kBody, "body"},
    PartLabelInfo{PartLabel::kWheel, "wheel"},
    PartLabelInfo{PartLabel::kFloor, "floor"},
    PartLabelInfo{PartLabel::kSeatCushion, "seat_cushion"},
    PartLabelInfo{PartLabel::kSeatBack, "seat_back"},
    PartLabelInfo{PartLabel::kDashboard, "dashboard"},
    PartLabelInfo{PartLabel::kHood, "hood"},
    PartLabelInfo{PartLabel::kSteeringColumn, "steering_column"},
    PartLabelInfo{PartLabel::kSteeringRim, "steering_rim"},
    PartLabelInfo{PartLabel::kSteeringSpoke, "steering_spoke"},
    PartLabelInfo{PartLabel::kSteeringHub, "steering_hub"},
    PartLabelInfo{PartLabel::kPedal, "pedal"},
    PartLabelInfo{PartLabel::kCargoBed, "cargo_bed"},
    PartLabelInfo{PartLabel::kRollBar, "roll_bar"},
};

constexpr std::string_view PartLabelName(PartLabel label) {
  for (const PartLabelInfo& info : kPartLabels) {
    if (info.label == label) return info.name;
  }
  return "unknown";
}

constexpr std::optional<PartLabel> PartLabelFromName(std::string_view name) {
  for (const PartLabelInfo& info : kPartLabels) {
    if (info.name == name) return info.label;
  }
  return std::nullopt;
}

// The label a URDF link or MJCF geom name stands for: the longest label name it starts with
// ("wheel_front_left" -> wheel, "pedal_2" -> pedal, "steering_spokes" -> steering_spoke).
constexpr std::optional<PartLabel> PartLabelFromPartName(std::string_view name) {
  std::optional<PartLabel> best;
  std::size_t best_length = 0;
  for (const PartLabelInfo& info : kPartLabels) {
    if (name.substr(0, info.name.size()) == info.name && info.name.size() > best_length) {
      best = info.label;
      best_length = info.name.size();
    }
  }
  return best;
}

// A display colour per label (RGB, 0-255), for MJCF visuals and figures.
struct Rgb {
  std::uint8_t r, g, b;
};
constexpr Rgb PartLabelColour(PartLabel label) {
  switch (label) {
    case PartLabel::kGround:
      return {150, 150, 140};
    case PartLabel::kClutter:
      return {200, 120, 60};
    case PartLabel::kBody:
      return {60, 90, 160};
    case PartLabel::kWheel:
      return {35, 35, 35};
    case PartLabel::kFloor:
      return {70, 190, 70};
    case PartLabel::kSeatCushion:
      return {230, 200, 60};
    case PartLabel::kSeatBack:
      return {200, 160, 40};
    case PartLabel::kDashboard:
      return {150, 60, 170};
    case PartLabel::kHood:
      return {90, 130, 200};
    case PartLabel::kSteeringColumn:
      return {120, 120, 120};
    case PartLabel::kSteeringRim:
      return {220, 40, 40};
    case PartLabel::kSteeringSpoke:
      return {240, 120, 120};
    case PartLabel::kSteeringHub:
      return {160, 30, 30};
    case PartLabel::kPedal:
      return {250, 150, 30};
    case PartLabel::kCargoBed:
      return {110, 80, 50};
    case PartLabel::kRollBar:
      return {180, 180, 190};
    case PartLabel::kNone:
      break;
  }
  return {255, 255, 255};
}

constexpr std::optional<PartLabel> PartLabelFromValue(int value) {
  for (const PartLabelInfo& info : kPartLabels) {
    if (static_cast<int>(info.label) == value) return info.label;
  }
  return std::nullopt;
}

}  // namespace ingress::models

#endif  // INGRESS_MODELS_PART_LABEL_H_
