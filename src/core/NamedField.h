#pragma once
// A per-particle scalar that a stage computes for the frames (indexed like ParticleSet).
#include <string>
#include <vector>

namespace fibermps {

struct NamedField {
  std::string name;
  std::vector<double> values;
  std::string unit = "1";  // SI; "1" for a pure number
};

}  // namespace fibermps
