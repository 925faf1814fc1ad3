#pragma once
// Narrow phase against a rigid straight wall parallel to x (docs/method.md, "The shear cell"):
// the bottom wall faces +y, the top wall faces −y.
#include "gouge/collide/contact_manifold.hpp"
#include "gouge/shape/disk.hpp"

namespace gouge {

/// A rigid horizontal line y = `y`; particles live on the side `facing` points to.
struct HorizontalWall {
    double y = 0.0;        ///< position of the line
    double facing = 1.0;   ///< +1: particles above (bottom wall); −1: particles below (top wall)
    double shift = 0.0;    ///< cumulative horizontal displacement Δx (for the strain)
};

/// The frame of disk a at pa against wall w, when its gap is below `alert`.
/// The normal points from the wall to the disk; the branch vector is the lever
/// from the contact point to the disk's centre; the rolling arm is the distance
/// to the disk's mirror image, 2(R + g), the diameter at contact (as in Fig. 1
/// of the study, where the branch length of a disk on a plane is its diameter).
inline void collide(const Disk& a, const Pose& pa, const HorizontalWall& w, double alert, ContactManifold& out) {
    const double gap = w.facing * (pa.x.y() - w.y) - a.radius;
    if (gap >= alert) return;
    ContactFrame f;
    f.normal = Vec2(0.0, w.facing);
    f.gap = gap;
    f.lever_i = -(a.radius + 0.5 * gap) * f.normal;
    f.lever_j = Vec2(0.0, 0.0);
    f.branch = -f.lever_i;
    f.rolling_arm = 2.0 * (a.radius + gap);
    out.push(f);
}

}  // namespace gouge
