#pragma once
// The regular polygon shape policy (docs/method.md, "Bodies"): N sides, circumradius R
// (the size distributions draw the circumscribed diameter d = 2R), vertices
// at angles θ + 2πk/N. Area (N/2) R² sin(2π/N), I = (m R²/6)(1 + 2 cos²(π/N)).
#include <cmath>
#include <numbers>

#include "gouge/core/error.hpp"
#include "gouge/core/types.hpp"
#include "gouge/shape/concepts.hpp"

namespace gouge {

/// A regular polygon with N sides and circumradius R, centred on its body's position.
template <int N>
struct RegularPolygon {
    static_assert(N >= 3, "gouge::RegularPolygon: a polygon has at least 3 sides");
    static constexpr int sides = N;  ///< number of sides
    double radius = 0.5;             ///< circumradius R

    /// Area (N/2) R² sin(2π/N).
    [[nodiscard]] double area() const { return 0.5 * N * radius * radius * std::sin(2.0 * std::numbers::pi / N); }
    /// I/m = (R²/6)(1 + 2 cos²(π/N)).
    [[nodiscard]] double inertia_per_mass() const {
        const double c = std::cos(std::numbers::pi / N);
        return radius * radius * (1.0 + 2.0 * c * c) / 6.0;
    }
    /// The circumscribed circle.
    [[nodiscard]] double bounding_radius() const { return radius; }
    /// Distance from the centre to a side, R cos(π/N).
    [[nodiscard]] double apothem() const { return radius * std::cos(std::numbers::pi / N); }
    /// Length of a side, 2 R sin(π/N).
    [[nodiscard]] double side_length() const { return 2.0 * radius * std::sin(std::numbers::pi / N); }
    /// Perimeter 2 N R sin(π/N).
    [[nodiscard]] double perimeter() const { return N * side_length(); }
    /// Vertex k (taken modulo N) at pose p.
    [[nodiscard]] Vec2 vertex(const Pose& p, int k) const {
        const double a = p.theta + 2.0 * std::numbers::pi * k / N;
        return p.x + radius * Vec2(std::cos(a), std::sin(a));
    }
    /// Area of the part of the polygon at `p` between the lines y = lo and y = hi
    /// (lo ≤ hi): the polygon clipped by both half-planes (Sutherland & Hodgman,
    /// CACM 17, 1974), then the shoelace formula.
    [[nodiscard]] double area_between(const Pose& p, double lo, double hi) const {
        if (p.x.y() - radius >= lo && p.x.y() + radius <= hi) return area();
        Vec2 a[N + 2], b[N + 2];  // clipping a convex N-gon by one line adds at most one vertex
        int n = 0;
        for (int k = 0; k < N; ++k) a[n++] = vertex(p, k);
        auto clip = [](const Vec2* in, int count, Vec2* out, double level, double side) {
            int m = 0;
            for (int k = 0; k < count; ++k) {
                const Vec2 &u = in[k], &v = in[(k + 1) % count];
                const double du = side * (u.y() - level), dv = side * (v.y() - level);
                if (du >= 0.0) out[m++] = u;
                if ((du >= 0.0) != (dv >= 0.0)) out[m++] = u + (v - u) * (du / (du - dv));
            }
            return m;
        };
        n = clip(a, n, b, lo, 1.0);   // keep y ≥ lo
        n = clip(b, n, a, hi, -1.0);  // keep y ≤ hi
        double twice = 0.0;
        for (int k = 0; k < n; ++k) twice += cross(a[k], a[(k + 1) % n]);
        return 0.5 * std::abs(twice);
    }
    /// Outward unit normal of side k (from vertex k to vertex k + 1).
    [[nodiscard]] static Vec2 side_normal(const Pose& p, int k) {
        const double a = p.theta + std::numbers::pi * (2 * k + 1) / N;
        return {std::cos(a), std::sin(a)};
    }
    /// Index of the vertex furthest along the direction of angle a (the support vertex).
    [[nodiscard]] static int support_at_angle(const Pose& p, double a) {
        const int k = static_cast<int>(std::lround((a - p.theta) * N / (2.0 * std::numbers::pi)));
        return ((k % N) + N) % N;
    }
    /// Index of the vertex furthest along direction u.
    [[nodiscard]] static int support(const Pose& p, const Vec2& u) {
        return support_at_angle(p, std::atan2(u.y(), u.x()));
    }
    /// Index of the side whose outward normal is nearest to direction u.
    [[nodiscard]] static int side_facing(const Pose& p, const Vec2& u) {
        const double a = std::atan2(u.y(), u.x()) - p.theta - std::numbers::pi / N;
        const int k = static_cast<int>(std::lround(a * N / (2.0 * std::numbers::pi)));
        return ((k % N) + N) % N;
    }
    /// The polygon of circumscribed diameter d.
    static RegularPolygon from_diameter(double d) {
        require(d > 0.0, "gouge::RegularPolygon: the diameter must be positive");
        return RegularPolygon{0.5 * d};
    }
};

static_assert(Shape<RegularPolygon<3>> && Shape<RegularPolygon<60>>);

}  // namespace gouge
