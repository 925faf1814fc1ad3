#pragma once
// Broad phase: a uniform cell grid over the bodies' bounding circles, periodic
// in x (docs/method.md, "The shear cell"). Cells are at least as wide as the largest bounding
// diameter plus the alert distance, so a pair that can touch lies in the same
// or in adjacent cells; each pair is visited once through a half stencil.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "gouge/core/error.hpp"
#include "gouge/core/periodic_box.hpp"

namespace gouge {

/// Candidate pairs from a uniform grid (counting sort of bodies into cells).
class CellGrid {
public:
    /// Sorts the bodies at `x` with bounding radii `radius` into cells; pairs
    /// whose bounding circles are closer than `alert` will be reported.
    void build(std::span<const Vec2> x, std::span<const double> radius, const PeriodicBox& box, double alert) {
        x_ = x;
        radius_ = radius;
        box_ = box;
        alert_ = alert;
        const std::size_t n = x.size();
        if (n == 0) return;
        double rmax = 0.0, xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
        for (std::size_t i = 0; i < n; ++i) {
            rmax = std::max(rmax, radius[i]);
            xmin = std::min(xmin, x[i].x());
            xmax = std::max(xmax, x[i].x());
            ymin = std::min(ymin, x[i].y());
            ymax = std::max(ymax, x[i].y());
        }
        const double cell = 2.0 * rmax + alert;
        if (box.periodic()) {
            require(box.width >= 2.0 * cell,
                    "CellGrid: the periodic width must be at least twice the largest diameter plus alert");
            x0_ = 0.0;
            cols_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(box.width / cell)));
            cell_w_ = box.width / static_cast<double>(cols_);
        } else {
            x0_ = xmin;
            cols_ = static_cast<std::int64_t>(std::floor((xmax - xmin) / cell)) + 1;
            cell_w_ = cell;
        }
        y0_ = ymin;
        cell_h_ = cell;
        rows_ = static_cast<std::int64_t>(std::floor((ymax - ymin) / cell)) + 1;
        const std::size_t cells = static_cast<std::size_t>(cols_ * rows_);
        start_.assign(cells + 1, 0);
        cell_of_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double xi = box.periodic() ? box.wrap(x[i].x()) : x[i].x();
            std::int64_t cx = static_cast<std::int64_t>((xi - x0_) / cell_w_);
            std::int64_t cy = static_cast<std::int64_t>((x[i].y() - y0_) / cell_h_);
            cx = std::clamp<std::int64_t>(cx, 0, cols_ - 1);
            cy = std::clamp<std::int64_t>(cy, 0, rows_ - 1);
            cell_of_[i] = static_cast<std::uint32_t>(cy * cols_ + cx);
            ++start_[cell_of_[i] + 1];
        }
        for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
        items_.resize(n);
        fill_.assign(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < n; ++i) items_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }

    /// Calls f(i, j, d) once for every pair of bodies whose bounding circles are
    /// closer than alert; d = x_i − x_j as a minimum image, i < j.
    template <class F>
    void for_each_pair(F&& f) const {
        if (x_.empty()) return;
        for (std::int64_t cy = 0; cy < rows_; ++cy)
            for (std::int64_t cx = 0; cx < cols_; ++cx) {
                const std::uint32_t here = static_cast<std::uint32_t>(cy * cols_ + cx);
                // pairs inside the cell
                for (std::uint32_t a = start_[here]; a < start_[here + 1]; ++a)
                    for (std::uint32_t b = a + 1; b < start_[here + 1]; ++b) test(items_[a], items_[b], f);
                // half stencil: (+1, 0), (−1, +1), (0, +1), (+1, +1), each distinct cell once
                std::int64_t nb[4];
                int count = 0;
                auto add = [&](std::int64_t dx, std::int64_t dy) {
                    std::int64_t x = cx + dx, y = cy + dy;
                    if (y >= rows_) return;
                    if (box_.periodic()) {
                        x = (x + cols_) % cols_;
                    } else if (x < 0 || x >= cols_) {
                        return;
                    }
                    const std::int64_t c = y * cols_ + x;
                    if (c == here) return;
                    for (int k = 0; k < count; ++k)
                        if (nb[k] == c) return;
                    nb[count++] = c;
                };
                // with two periodic columns, the right and left neighbours coincide:
                // the same-row pair is visited from column 0 only
                if (cols_ != 2 || cx == 0) add(1, 0);
                add(-1, 1);
                add(0, 1);
                add(1, 1);
                for (int k = 0; k < count; ++k) {
                    const auto other = static_cast<std::uint32_t>(nb[k]);
                    for (std::uint32_t a = start_[here]; a < start_[here + 1]; ++a)
                        for (std::uint32_t b = start_[other]; b < start_[other + 1]; ++b)
                            test(items_[a], items_[b], f);
                }
            }
    }

private:
    template <class F>
    void test(std::uint32_t i, std::uint32_t j, F& f) const {
        if (i > j) std::swap(i, j);
        const Vec2 d = box_.minimum_image(x_[i] - x_[j]);
        const double reach = radius_[i] + radius_[j] + alert_;
        if (d.squaredNorm() < reach * reach) f(i, j, d);
    }

    std::span<const Vec2> x_;
    std::span<const double> radius_;
    PeriodicBox box_;
    double alert_ = 0.0, x0_ = 0.0, y0_ = 0.0, cell_w_ = 1.0, cell_h_ = 1.0;
    std::int64_t cols_ = 0, rows_ = 0;
    std::vector<std::uint32_t> start_, fill_, items_, cell_of_;
};

}  // namespace gouge
