#pragma once
// The vector and matrix types of the project: 2D Eigen types (SI units).
#include <Eigen/Core>

namespace fibermps {
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;  // a velocity gradient L_ab = du_a / dx_b, a strain rate, a tensor
}
