// Sizes of the real-vehicle features (models/vehicle_features.h) that no spec sheet gives; they
// only need to scan like the real thing. Shared by the checks and the builder.
#ifndef INGRESS_MODELS_FEATURE_SIZES_H_
#define INGRESS_MODELS_FEATURE_SIZES_H_

namespace ingress::models {

inline constexpr double kPedalThickness = 0.03;
inline constexpr double kSeatBackThickness = 0.08;
inline constexpr double kWheelWellGap = 0.03;  // between a road wheel and the body around it
inline constexpr double kCageClearance = 0.1;   // rails over the seat back and the wheel
inline constexpr double kPillarRadius = 0.025;  // cage tubes, 50 mm across
inline constexpr double kRoofThickness = 0.04;
inline constexpr double kRoofOverhang = 0.1;   // beyond the pillars, front and back
inline constexpr double kLipThickness = 0.12;  // the dashboard's lip over the footwell
inline constexpr double kLipClearance = 0.05;  // the lip's underside above the pedals' tops
inline constexpr double kShroudRadius = 0.06;
inline constexpr double kShroudLength = 0.15;
inline constexpr double kHumpHalfHeight = 0.04;  // the hump's cylinder: half of it in the top
inline constexpr double kGaugeRadius = 0.045;
inline constexpr double kGaugeDepth = 0.025;  // out of the face
inline constexpr double kConsoleWidth = 0.22;
inline constexpr double kConsoleHeight = 0.18;  // above the floor
inline constexpr double kMinCushionWidth = 0.35;
inline constexpr double kHeadrestWidth = 0.26, kHeadrestHeight = 0.18, kHeadrestDepth = 0.08;
inline constexpr double kArmRadius = 0.012;
inline constexpr double kToeClearance = 0.02;  // between the pads and a kick panel's foot
inline constexpr double kKickPanelThickness = 0.02;
inline constexpr double kMatInset = 0.03;        // a floor mat short of the floor's sides and rear
inline constexpr double kMaxBedOverhang = 0.08;  // each side, past the body
// A brush guard: 40 mm tubes, the front ones this far ahead of the bumper.
inline constexpr double kGuardReach = 0.12, kGuardRadius = 0.02;

}  // namespace ingress::models

#endif  // INGRESS_MODELS_FEATURE_SIZES_H_
