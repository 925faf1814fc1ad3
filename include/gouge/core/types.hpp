#pragma once
// Scalar and 2D vector types used throughout gouge (Eigen fixed-size vectors).
#include <Eigen/Core>

namespace gouge {

/// A point or a direction in the plane.
using Vec2 = Eigen::Matrix<double, 2, 1>;

/// The scalar 2D cross product a × b = a_x b_y − a_y b_x (the z component).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// a rotated by +90°: the tangent t = (−n_y, n_x) of docs/method.md, "Contacts".
inline Vec2 perp(const Vec2& a) { return {-a.y(), a.x()}; }

/// Position and orientation of a rigid body.
struct Pose {
    Vec2 x{0.0, 0.0};  ///< centre of mass
    double theta = 0.0;  ///< rotation angle (rad)
};

}  // namespace gouge
