#pragma once
// What one time step reports (architecture.md: "a step returns a report").
#include <cstddef>

#include "gouge/solver/nlgs.hpp"

namespace gouge {

/// Contacts, solver outcome, residuals and time per stage of one step.
struct StepReport {
    NlgsResult solve;                  ///< iterations, convergence, quad/maxm norms
    double natural_map_error = 0.0;    ///< physics.md §4b, all contacts (NaN when not computed)
    double natural_map_error_walls = 0.0;  ///< the same over the wall contacts alone
    std::size_t pair_contacts = 0;     ///< particle–particle contact points
    std::size_t wall_contacts = 0;     ///< particle–wall contact points
    std::size_t side_side_pairs = 0;   ///< particle pairs in contact by two points (polygon sides)
    std::size_t active_contacts = 0;   ///< contact points with r_n > 0
    std::size_t persistent_contacts = 0;  ///< warm-started from the previous step
    double max_overlap = 0.0;          ///< max(−g) at the predicted configuration
    double seconds_detect = 0.0;       ///< broad and narrow phase, each frame turned into its contact row
    double seconds_build = 0.0;        ///< warm start from the last step's impulses
    double seconds_solve = 0.0;        ///< NLGS
    double seconds_integrate = 0.0;    ///< velocities, positions, error measure
};

}  // namespace gouge
