#pragma once
// What one time step reports (docs/architecture.md, "The pipeline of one step").
#include <array>
#include <cstddef>
#include <string_view>

#include "gouge/solver/nlgs.hpp"

namespace gouge {

/// Wall time of each stage of a step (MoreauJean::step runs them in this order).
struct StageSeconds {
    double detect = 0.0;      ///< predicted configuration, broad phase, narrow phase → manifolds
    double rows = 0.0;        ///< a contact row per manifold point (Delassus block, gap term)
    double free = 0.0;        ///< free velocities: gravity and the walls' and height's loads
    double warm_start = 0.0;  ///< the last step's impulses of persistent contacts, applied
    double solve = 0.0;       ///< NLGS
    double error = 0.0;       ///< natural-map error, image contacts folded into the pairs
    double integrate = 0.0;   ///< particle positions
    double walls = 0.0;       ///< wall positions, or the Lees–Edwards height, shift and wrap
    /// The stages' names, in order.
    static constexpr std::array<std::string_view, 8> names{"detect", "rows",  "free",      "warm_start",
                                                           "solve",  "error", "integrate", "walls"};
    /// The times in the order of `names`.
    [[nodiscard]] std::array<double, 8> values() const {
        return {detect, rows, free, warm_start, solve, error, integrate, walls};
    }
    /// Adds another step's times.
    StageSeconds& operator+=(const StageSeconds& o) {
        detect += o.detect, rows += o.rows, free += o.free, warm_start += o.warm_start;
        solve += o.solve, error += o.error, integrate += o.integrate, walls += o.walls;
        return *this;
    }
    /// The whole step.
    [[nodiscard]] double total() const {
        double t = 0.0;
        for (double v : values()) t += v;
        return t;
    }
};

/// Contacts, solver outcome, residuals and time per stage of one step.
struct StepReport {
    NlgsResult solve;                  ///< iterations, convergence, quad/maxm norms
    double natural_map_error = 0.0;    ///< docs/method.md, "Time stepping", all contacts (NaN when not computed)
    double natural_map_error_walls = 0.0;  ///< the same over the wall contacts alone
    std::size_t pair_contacts = 0;     ///< particle–particle contact points
    std::size_t wall_contacts = 0;     ///< particle–wall contact points
    std::size_t side_side_pairs = 0;   ///< particle pairs in contact by two points or more (polygon sides)
    std::size_t active_contacts = 0;   ///< contact points with r_n > 0
    std::size_t persistent_contacts = 0;  ///< warm-started from the previous step
    double max_overlap = 0.0;          ///< max(−g) at the predicted configuration
    int redetections = 0;              ///< solves made again after a redetection (StepSettings::redetect)
    StageSeconds seconds;              ///< wall time per stage
};

}  // namespace gouge
