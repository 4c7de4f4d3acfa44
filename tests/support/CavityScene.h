#pragma once
// A 5 mm x 5 mm cavity fed by a piston at 0.5 m/s through its 5 mm wide bottom, 2 mm of
// it full at the start: the rest (15 mm^2) fills in 15e-6 / (0.5 x 5e-3) = 6 ms, and the
// run stops when it is full. Shared by the fill and the ensemble tests.
#include <nlohmann/json.hpp>

namespace fibermps::testing {

inline nlohmann::json cavityScene() {
  return nlohmann::json::parse(R"({
    "name": "cavity_fill",
    "particles": { "spacing": 0.25e-3 },
    "fluid": { "density": 900, "viscosity": 200, "viscosity_scheme": "implicit" },
    "geometry": {
      "walls": [ { "polyline": [[0, -2e-3], [0, 5e-3], [5e-3, 5e-3], [5e-3, -2e-3]], "layers": 3, "side": "left" } ],
      "fluid_blocks": [ { "box": [[0, 0], [5e-3, 2e-3]], "velocity": [0, 0.5] } ]
    },
    "inflow": { "piston": { "box": [[0, -0.75e-3], [5e-3, 0]] }, "direction": [0, 1], "speed": 0.5 },
    "time": { "end": 0.02, "stop_when_full": true },
    "pressure": { "pnd_relaxation": 0.01 },
    "stability": { "max_pnd_ratio": 3 },
    "output": { "every": 0.001 }
  })");
}

}  // namespace fibermps::testing
