#pragma once
// A per-particle scalar that a stage computes for the frames (indexed like ParticleSet).
#include <string>
#include <vector>

namespace fibermps {

struct NamedField {
  std::string name;
  std::vector<double> values;
};

}  // namespace fibermps
