#pragma once
// Initial packings: random sequential placement, free of overlaps, of a list
// of diameters in a strip periodic in x (largest first, so that the small ones
// fill the holes). The dense state is then reached by compacting the loose
// placement between the walls (see shear_cell.hpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "gouge/core/error.hpp"
#include "gouge/core/periodic_box.hpp"

namespace gouge {

/// Centres for disks of the given diameters (any order) placed at random
/// without overlap in [0, L) × [0, H], with H chosen for the solid fraction
/// `nu`; H grows by 5 % whenever a disk finds no room in `attempts` tries.
/// Returns the centres in the order of `diameters`; `height` receives H.
template <class Rng>
std::vector<Vec2> random_placement(const std::vector<double>& diameters, double L, double nu, Rng& rng,
                                   double& height, int attempts = 2000) {
    require(nu > 0.0 && nu < 0.7, "random placement: the loose solid fraction must lie in (0, 0.7)");
    double area = 0.0, dmax = 0.0;
    for (double d : diameters) {
        area += 0.25 * M_PI * d * d;
        dmax = std::max(dmax, d);
    }
    require(L > 2.0 * dmax, "random placement: the width must exceed twice the largest diameter");
    height = std::max(area / (nu * L), dmax);
    std::vector<std::size_t> order(diameters.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return diameters[a] > diameters[b]; });
    const PeriodicBox box{L};
    for (;;) {  // try with this height; restart taller if a disk finds no room
        std::vector<Vec2> centre(diameters.size());
        const int cols = std::max(1, static_cast<int>(L / dmax)), rows = std::max(1, static_cast<int>(height / dmax));
        const double cw = L / cols, ch = height / rows;
        std::vector<std::vector<std::size_t>> cell(static_cast<std::size_t>(cols * rows));
        std::uniform_real_distribution<double> ux(0.0, L);
        bool ok = true;
        for (std::size_t k : order) {
            const double r = 0.5 * diameters[k];
            std::uniform_real_distribution<double> uy(r, height - r);
            bool placed = false;
            for (int a = 0; a < attempts && !placed; ++a) {
                const Vec2 c(ux(rng), uy(rng));
                const int cx = std::min(cols - 1, static_cast<int>(c.x() / cw));
                const int cy = std::min(rows - 1, static_cast<int>(c.y() / ch));
                bool free = true;
                for (int dy = -1; dy <= 1 && free; ++dy)
                    for (int dx = -1; dx <= 1 && free; ++dx) {
                        const int y = cy + dy;
                        if (y < 0 || y >= rows) continue;
                        const int x = (cx + dx + cols) % cols;
                        for (std::size_t o : cell[static_cast<std::size_t>(y * cols + x)]) {
                            const double reach = r + 0.5 * diameters[o];
                            if (box.minimum_image(c - centre[o]).squaredNorm() < reach * reach) {
                                free = false;
                                break;
                            }
                        }
                    }
                if (free) {
                    centre[k] = c;
                    cell[static_cast<std::size_t>(cy * cols + cx)].push_back(k);
                    placed = true;
                }
            }
            if (!placed) {
                ok = false;
                break;
            }
        }
        if (ok) return centre;
        height *= 1.05;
    }
}

}  // namespace gouge
