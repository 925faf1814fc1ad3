#pragma once
// What the narrow phase hands to the solver (docs/method.md, "Contacts"): for
// each pair of bodies that touch, a contact manifold of one to three points (two
// for a polygon's side on a side or on a wall, three for a separated polygon pair
// near a corner), after Box2D's b2Manifold. After
// the narrow phase nothing knows the shapes. A contact group keeps the
// manifolds and each of its rows names its manifold, so that what is counted
// per pair (z, the force PDF, the anisotropies) does not depend on the order
// of the rows.
#include <cstdint>

#include "gouge/core/types.hpp"

namespace gouge {

/// One contact point between body i and body j (or a wall).
struct ContactFrame {
    std::uint32_t i = 0;        ///< first body
    std::uint32_t j = 0;        ///< second body (a wall's body index for wall contacts)
    std::uint32_t feature = 0;  ///< which point of the pair (0 to 2)
    Vec2 normal{0.0, 1.0};      ///< unit normal, from j towards i
    Vec2 lever_i{0.0, 0.0};     ///< r_i = c − x_i
    Vec2 lever_j{0.0, 0.0};     ///< r_j = c − x_j (minimum image; zero for walls)
    Vec2 branch{0.0, 0.0};      ///< ℓ: centre of j to centre of i (walls: contact point to centre of i)
    double gap = 0.0;           ///< signed distance, negative when overlapping
    double rolling_arm = 0.0;   ///< |ℓ| of the rolling friction limit μ_r |ℓ| r_n (walls: to the mirror image)
};

/// The contact of one pair of bodies: up to three points, which share the
/// pair's bodies and branch vector, and the normal of the reference side,
/// except the first point of a separated polygon pair that is its nearest
/// point (polygon_polygon.hpp, step 4).
struct ContactManifold {
    static constexpr int capacity = 3;
    ContactFrame point[capacity];
    int count = 0;
    /// Appends a point.
    void push(const ContactFrame& f) { point[count++] = f; }
    /// Sets the bodies of every point.
    void set_bodies(std::uint32_t i, std::uint32_t j) {
        for (int k = 0; k < count; ++k) {
            point[k].i = i;
            point[k].j = j;
        }
    }
};

}  // namespace gouge
