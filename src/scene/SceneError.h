#pragma once
// One problem found in a scene: where (JSON path) and what (found, allowed).
#include <cstdio>
#include <string>
#include <vector>

namespace fibermps {

// A number for a message, as %g prints it (1e+60, not sixty digits).
inline std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

struct SceneError {
  std::string path;     // e.g. "time.end" or "geometry.fluid_blocks[0].box"
  std::string message;  // e.g. "found -1, expected a number > 0"
  std::string line() const { return path.empty() ? message : path + ": " + message; }
};
using SceneErrors = std::vector<SceneError>;

}  // namespace fibermps
