// Experiment of issue 13, not part of gouge's build: random draws of separated
// pairs of squares and of octagons (200 000 each, circumscribed diameter 1, alerts
// 0.02 and 0.1), and, for the pairs that get the narrow phase's second point (a
// corner near the other's side, collide/polygon_polygon.hpp), whether the nearest
// features are vertex–side (the gap's normal is a side's normal) or vertex–vertex,
// the angle between the two points' normals, their distance and their gaps'
// difference (docs/performance.md, "Contacts that close within a step").
//   g++ -std=c++20 -O2 -Iinclude -I/usr/include/eigen3 benchmarks/experiments/second_point_draws.cpp -o /tmp/draws
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "gouge/collide/polygon_polygon.hpp"

using namespace gouge;

namespace {

double quantile(std::vector<double> v, double f) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(f * static_cast<double>(v.size() - 1))];
}

template <int N>
void draws(double alert) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const RegularPolygon<N> a{0.5}, b{0.5};
    std::vector<double> angle, distance, gap_difference;
    int contacts = 0, vertex_side = 0, vertex_vertex = 0;
    for (int t = 0; t < 200000; ++t) {
        const double dir = 2 * std::numbers::pi * u(rng);
        const double dist = std::cos(std::numbers::pi / N) - 0.02 + 0.4 * u(rng);
        const Pose pa{{0, 0}, 2 * std::numbers::pi * u(rng)};
        const Pose pb{dist * Vec2(std::cos(dir), std::sin(dir)), 2 * std::numbers::pi * u(rng)};
        ContactManifold m;
        collide(a, pa, b, pb, alert, m);
        if (m.count >= 1) ++contacts;
        if (m.count != 2 || (m.point[0].normal - m.point[1].normal).norm() < 1e-9) continue;  // not a second point
        const auto& nearest = m.point[0];
        const auto& second = m.point[1];
        bool side_normal = false;
        for (int k = 0; k < N; ++k)
            for (const Pose* p : {&pa, &pb})
                side_normal |= std::abs(std::abs(RegularPolygon<N>::side_normal(*p, k).dot(nearest.normal)) - 1) < 1e-9;
        ++(side_normal ? vertex_side : vertex_vertex);
        angle.push_back(std::acos(std::clamp(nearest.normal.dot(second.normal), -1.0, 1.0)) * 180 / std::numbers::pi);
        distance.push_back((nearest.lever_i - second.lever_i).norm());
        gap_difference.push_back(second.gap - nearest.gap);
    }
    std::printf("%d-gons, alert %.2f: %zu second points in %d contacts (vertex-side %d, vertex-vertex %d); "
                "angle median %.2f, max %.2f deg; distance median %.4f, max %.4f; gap difference median %.2e, max %.2e\n",
                N, alert, angle.size(), contacts, vertex_side, vertex_vertex, quantile(angle, 0.5), quantile(angle, 1),
                quantile(distance, 0.5), quantile(distance, 1), quantile(gap_difference, 0.5), quantile(gap_difference, 1));
}

}  // namespace

int main() {
    draws<4>(0.02);
    draws<4>(0.1);
    draws<8>(0.02);
    draws<8>(0.1);
}
