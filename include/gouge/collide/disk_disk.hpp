#pragma once
// Narrow phase, disk against disk: one point on the line of centres.
#include <cmath>

#include "gouge/collide/contact_manifold.hpp"
#include "gouge/shape/disk.hpp"

namespace gouge {

/// Frames of disks a (at pa) and b (at pb, already the minimum image of b
/// relative to a) whose gap is below `alert`. The contact point is the middle
/// of the gap; coincident centres get the normal +y.
inline void collide(const Disk& a, const Pose& pa, const Disk& b, const Pose& pb, double alert,
                    ContactManifold& out) {
    const Vec2 l = pa.x - pb.x;
    const double d2 = l.squaredNorm();
    const double reach = a.radius + b.radius + alert;
    if (d2 >= reach * reach) return;
    const double d = std::sqrt(d2);
    ContactFrame f;
    f.normal = d > 0.0 ? Vec2(l / d) : Vec2(0.0, 1.0);
    f.gap = d - a.radius - b.radius;
    f.lever_i = -(a.radius + 0.5 * f.gap) * f.normal;
    f.lever_j = (b.radius + 0.5 * f.gap) * f.normal;
    f.branch = l;
    f.rolling_arm = d;
    out.push(f);
}

}  // namespace gouge
