#pragma once
// A dense fiber suspension: a 5 mm x 2.5 mm periodic shear box at 100 1/s, 40 % of it in
// 4-particle fibers at random places (the scene's seed), 200 Pa s resin. Fibers touch each
// other, their periodic images and the plates all the time (FiberContactTest's dense pack,
// CheckpointTest's case with Bullet contacts). The seed and time.end are set by the tests.
namespace fibermps::testing {

inline const char* kDensePackScene = R"({
    "name": "dense_pack",
    "particles": { "spacing": 0.25e-3 },
    "fluid": { "density": 900, "viscosity": 200, "viscosity_scheme": "implicit" },
    "fibers": { "density": 2540, "particles_per_fiber": 4,
                "generate": [ { "region": [[0, -1.25e-3], [5e-3, 1.25e-3]], "volume_fraction": 0.4 } ] },
    "geometry": {
      "walls": [
        { "polyline": [[0, -1.25e-3], [5e-3, -1.25e-3]], "layers": 3, "side": "right", "velocity": [-0.125, 0] },
        { "polyline": [[0, 1.25e-3], [5e-3, 1.25e-3]], "layers": 3, "side": "left", "velocity": [0.125, 0] }
      ],
      "fluid_blocks": [ { "box": [[0, -1.25e-3], [5e-3, 1.25e-3]], "velocity_gradient": [[0, 100], [0, 0]] } ],
      "periodic": { "x": [0, 5e-3] }
    },
    "time": { "end": 1.0 },
    "pressure": { "pnd_relaxation": 0.01 },
    "stability": { "max_pnd_ratio": 3 }
  })";

}  // namespace fibermps::testing
