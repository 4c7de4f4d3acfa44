#pragma once
// `fibermps fit-ci RESULT_DIR`: the interaction coefficient of each region of a run or
// ensemble whose scene had analysis.orientation_model with several C_I values.
#include <string>

namespace fibermps {

// Reads RESULT_DIR/orientation.csv, prints per region the fibers' a11, the model's a11 at
// each C_I and the fitted C_I, and writes the chart to svgPath (default RESULT_DIR/
// fit_ci.svg). Exit code 0; 1 when the CSV is missing, unreadable or has no model columns.
int fitInteractionCommand(const std::string& resultDir, std::string svgPath);

}  // namespace fibermps
