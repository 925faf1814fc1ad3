#pragma once
// Force-network picture (Fig. 3 of the study): particles outlined, floating
// particles in light grey, normal forces as segments between centres with a
// width ∝ f_n; a segment crossing the periodic boundary is drawn from both
// ends towards the two images.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gouge/core/types.hpp"
#include "gouge/shape/disk.hpp"
#include "gouge/shape/regular_polygon.hpp"

namespace gouge {

/// One segment of the network: centres of i and j (minimum image) and f_n.
struct NetworkEdge {
    Vec2 a, b_image;  ///< centre of i, and centre of j as the image nearest to i
    Vec2 b, a_image;  ///< centre of j, and centre of i as the image nearest to j
    double normal_force = 0.0;
};

/// A circle of the picture (disks; polygons pass their outline later).
struct NetworkParticle {
    std::vector<Vec2> outline;  ///< closed polygon (empty: circle)
    Vec2 centre;
    double radius = 0.0;
    bool floating = false;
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

/// SVG text of the network in the cell [0, L] × [y0, y1].
inline std::string network_svg(const std::vector<NetworkParticle>& particles, const std::vector<NetworkEdge>& edges,
                               double L, double y0, double y1, double pixels_per_unit = 12.0) {
    const double W = L * pixels_per_unit, H = (y1 - y0) * pixels_per_unit;
    double fmax = 0.0;
    for (const auto& e : edges) fmax = std::max(fmax, e.normal_force);
    std::string s = fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.6g} {:.6g}\">\n"
        "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        "<g transform=\"translate(0,{:.6g}) scale(1,-1) translate(0,{:.6g})\">\n",
        W, H, L, y1 - y0, y1 - y0, -y0);
    s += "<g stroke=\"#888\" stroke-width=\"0.03\">\n";
    for (const auto& p : particles) {
        const char* fill = p.floating ? "#d9d9d9" : "none";
        if (p.outline.empty()) {
            s += fmt::format("<circle cx=\"{:.5g}\" cy=\"{:.5g}\" r=\"{:.5g}\" fill=\"{}\"/>\n", p.centre.x(), p.centre.y(),
                             p.radius, fill);
        } else {
            std::string pts;
            for (const auto& v : p.outline) pts += fmt::format("{:.5g},{:.5g} ", v.x(), v.y());
            s += fmt::format("<polygon points=\"{}\" fill=\"{}\"/>\n", pts, fill);
        }
    }
    s += "</g>\n<g stroke=\"black\" stroke-linecap=\"round\">\n";
    const double wmax = 0.6;  // the strongest force's width, in diameters
    for (const auto& e : edges) {
        if (!(e.normal_force > 0.0) || fmax <= 0.0) continue;
        const double w = wmax * e.normal_force / fmax;
        s += fmt::format("<line x1=\"{:.5g}\" y1=\"{:.5g}\" x2=\"{:.5g}\" y2=\"{:.5g}\" stroke-width=\"{:.4g}\"/>\n",
                         e.a.x(), e.a.y(), e.b_image.x(), e.b_image.y(), w);
        if ((e.b_image - e.b).squaredNorm() > 1e-12)  // crosses the periodic boundary
            s += fmt::format("<line x1=\"{:.5g}\" y1=\"{:.5g}\" x2=\"{:.5g}\" y2=\"{:.5g}\" stroke-width=\"{:.4g}\"/>\n",
                             e.b.x(), e.b.y(), e.a_image.x(), e.a_image.y(), w);
    }
    s += "</g>\n</g>\n</svg>\n";
    return s;
}

}  // namespace gouge
