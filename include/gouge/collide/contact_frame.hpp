#pragma once
// What the narrow phase hands to the solver: a contact frame (physics.md §2).
// After the narrow phase nothing knows the shapes.
#include <cstdint>

#include "gouge/core/types.hpp"

namespace gouge {

/// One contact point between body i and body j (or a wall).
struct ContactFrame {
    std::uint32_t i = 0;        ///< first body
    std::uint32_t j = 0;        ///< second body (a wall's body index for wall contacts)
    std::uint32_t feature = 0;  ///< which point of the pair (0 or 1 for a side–side pair)
    Vec2 normal{0.0, 1.0};      ///< unit normal, from j towards i
    Vec2 lever_i{0.0, 0.0};     ///< r_i = c − x_i
    Vec2 lever_j{0.0, 0.0};     ///< r_j = c − x_j (minimum image; zero for walls)
    Vec2 branch{0.0, 0.0};      ///< ℓ: centre of j to centre of i (walls: contact point to centre of i)
    double gap = 0.0;           ///< signed distance, negative when overlapping
    double rolling_arm = 0.0;   ///< |ℓ| of the rolling friction limit μ_r |ℓ| r_n (walls: to the mirror image)
};

/// Up to two frames for one pair of shapes (a side–side contact gives two).
struct FramePair {
    ContactFrame frame[2];
    int count = 0;
    /// Appends a frame.
    void push(const ContactFrame& f) { frame[count++] = f; }
};

}  // namespace gouge
