#pragma once
// Puts a scene's fibers into its particles: explicit ones where the scene says, generated
// ones at random (seeded) in a region until the target fraction of its fluid is fiber.
// A fiber replaces the fluid particles within 0.55 l0 of its axis (the band removes about
// as many particles as the fiber adds), never overlaps another fiber or a wall, and starts
// with the rigid motion that best fits the initial fluid velocity under it.
#include "core/FiberSet.h"
#include "scene/Geometry.h"
#include "scene/Scene.h"
#include "scene/SceneError.h"

namespace fibermps {

FiberSet placeFibers(const Scene& scene, BuiltGeometry& geometry, SceneErrors& errors);

// Static shapes for fiber contact: one slab per polyline segment, one per resting box wall.
std::vector<WallSlab> wallSlabs(const GeometrySpec& spec, double l0);

}  // namespace fibermps
