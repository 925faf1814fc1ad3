#pragma once
// The force-network picture of Fig. 3 of the study, independent of the output
// format: particles outlined (floating ones filled light grey), normal forces
// as segments between centres with a width ∝ f_n (a side–side pair as one
// resultant); a segment crossing the periodic boundary is drawn from both ends
// towards the two images. draw_network() paints it on any Canvas (SVG in
// svg_network.hpp, PNG in png_network.hpp).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "gouge/analysis/contact_forces.hpp"
#include "gouge/analysis/coordination.hpp"
#include "gouge/shape/disk.hpp"
#include "gouge/shape/regular_polygon.hpp"
#include "gouge/solver/system.hpp"

namespace gouge {

/// One segment of the network: centres of i and j (minimum image) and f_n.
struct NetworkEdge {
    Vec2 a{0.0, 0.0}, b_image{0.0, 0.0};  ///< centre of i, and centre of j as the image nearest to i
    Vec2 b{0.0, 0.0}, a_image{0.0, 0.0};  ///< centre of j, and centre of i as the image nearest to j
    double normal_force = 0.0;
};

/// A particle of the picture: a circle, or a closed outline.
struct NetworkParticle {
    std::vector<Vec2> outline;  ///< closed polygon (empty: circle)
    Vec2 centre{0.0, 0.0};
    double radius = 0.0;
    bool floating = false;
};

/// The picture: particles, segments and the cell [0, L] × [y0, y1].
struct NetworkPicture {
    std::vector<NetworkParticle> particles;
    std::vector<NetworkEdge> edges;
    double width = 1.0, y0 = 0.0, y1 = 1.0;
};

/// How a disk is drawn: a circle.
inline NetworkParticle network_particle(const Disk& d, const Pose& p, bool floating) {
    return {{}, p.x, d.radius, floating};
}

/// How a polygon is drawn: its outline.
template <int N>
NetworkParticle network_particle(const RegularPolygon<N>& s, const Pose& p, bool floating) {
    NetworkParticle q{{}, p.x, s.radius, floating};
    for (int k = 0; k < N; ++k) q.outline.push_back(s.vertex(p, k));
    return q;
}

/// The picture of a system in the cell between its first two walls, from the
/// contacts of the last step (time step h).
template <Shape S, ContactLaw P, ContactLaw W>
NetworkPicture network_picture(const System<S>& sys, const ContactGroup<P>& pairs, const ContactGroup<W>& walls,
                               double h) {
    NetworkPicture pic;
    const auto floating = floating_particles(sys.particle_count(), force_bearing_pairs(pairs), walls);
    for (std::size_t i = 0; i < sys.particle_count(); ++i)
        pic.particles.push_back(network_particle(sys.shape[i], sys.pose[i], floating[i] != 0));
    for (const auto& f : pair_forces(pairs, h)) {
        const Vec2 a = sys.pose[f.i].x, b = sys.pose[f.j].x;
        const Vec2 d = sys.minimum_image(a - b);
        pic.edges.push_back({a, a - d, b, b + d, f.fn});
    }
    pic.width = sys.box.width;
    pic.y0 = sys.wall.size() > 0 ? sys.wall[0].y : 0.0;
    pic.y1 = sys.lees_edwards ? sys.lees_edwards->height : sys.wall.size() > 1 ? sys.wall[1].y : pic.y0 + 1.0;
    return pic;
}

/// What draw_network needs of an output format (coordinates in cell units).
template <class C>
concept Canvas = requires(C c, Vec2 v, double x, bool b, const std::vector<Vec2>& pts) {
    c.circle(v, x, b);   // centre, radius, filled grey
    c.polygon(pts, b);   // closed outline, filled grey
    c.segment(v, v, x);  // from, to, width
};

/// Paints the picture: outlines first, then the force segments on top.
template <Canvas C>
void draw_network(const NetworkPicture& pic, C& canvas) {
    for (const auto& p : pic.particles) {
        if (p.outline.empty())
            canvas.circle(p.centre, p.radius, p.floating);
        else
            canvas.polygon(p.outline, p.floating);
    }
    double fmax = 0.0;
    for (const auto& e : pic.edges) fmax = std::max(fmax, e.normal_force);
    if (!(fmax > 0.0)) return;
    const double wmax = 0.6;  // the strongest force's width, in diameters
    for (const auto& e : pic.edges) {
        const double w = wmax * e.normal_force / fmax;
        canvas.segment(e.a, e.b_image, w);
        if ((e.b_image - e.b).squaredNorm() > 1e-12) canvas.segment(e.b, e.a_image, w);  // crosses x = 0 or L
    }
}

}  // namespace gouge
