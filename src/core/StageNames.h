#pragma once
// The names of a step's stages, as the timers, summary.json (`stages`, `stage_seconds`)
// and the tests know them: one list, so a stage is named the same everywhere.
namespace fibermps::stage {

inline constexpr const char* kNeighbourSearch = "neighbour search";
inline constexpr const char* kFiberClearance = "fiber clearance";
inline constexpr const char* kGravity = "gravity";
inline constexpr const char* kPredictor = "predictor";
inline constexpr const char* kNumberDensity = "number density";
inline constexpr const char* kFreeSurface = "free surface";
inline constexpr const char* kPressureAssemble = "pressure assemble";
inline constexpr const char* kPressureSolve = "pressure solve";
inline constexpr const char* kCorrection = "correction";
inline constexpr const char* kShifting = "shifting";
inline constexpr const char* kFiberFlow = "fiber flow";
inline constexpr const char* kMovingWalls = "moving walls";
inline constexpr const char* kInflow = "inflow";
inline constexpr const char* kRigid = "rigid";
inline constexpr const char* kVelocityGradient = "velocity gradient";
inline constexpr const char* kOrientationModel = "orientation model";
inline constexpr const char* kOutput = "output";

}  // namespace fibermps::stage
