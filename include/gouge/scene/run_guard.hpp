#pragma once
// Failure detection during a run: an observer for ShearCell::shear_to that
// stops the run, by throwing gouge::Error with the step, the quantity and its
// bound, as soon as
//   - an impulse, the thickness, a position or a velocity is NaN or infinite;
//   - the largest overlap exceeds `max_overlap` (in units of d);
//   - the solver has hit its iteration cap on `max_unconverged_steps`
//     consecutive steps;
//   - a particle has left the cell (its centre below the bottom wall or above
//     the top one by more than `escape_margin`).
// The program that catches it keeps every result written up to that step.
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "gouge/core/error.hpp"
#include "gouge/scene/shear_cell.hpp"

namespace gouge {

/// Bounds of the failure checks (0 disables a check).
struct GuardSettings {
    double max_overlap = 0.1;          ///< largest overlap / d
    long max_unconverged_steps = 2000; ///< consecutive steps at the iteration cap
    double escape_margin = 1.0;        ///< how far (in d) beyond a wall a centre may be
};

/// The checks, called after every step.
class RunGuard {
public:
    /// Checks with bounds `s`; `steps_done` steps were made before (a resumed run).
    explicit RunGuard(GuardSettings s = {}, long steps_done = 0) : s_(s), step_(steps_done) {
        require(s_.max_overlap >= 0.0 && s_.max_unconverged_steps >= 0 && s_.escape_margin >= 0.0,
                "run guard: the bounds must be >= 0");
    }

    template <class Cell>
    void operator()(const CellSample& c, const Cell& cell) {
        ++step_;
        const auto& r = c.report;
        if (!std::isfinite(c.thickness)) fail(fmt::format("the thickness is not finite (H = {})", c.thickness));
        // finite impulses and positions make a finite stress (measured only when sampled)
        auto check_impulses = [&](const auto& group, const char* what) {
            for (const auto& row : group.rows)
                for (double x : row.R)
                    if (!std::isfinite(x)) fail(fmt::format("a {} contact's impulse is not finite", what));
        };
        check_impulses(cell.stepper().pair_contacts(), "particle");
        check_impulses(cell.stepper().wall_contacts(), "wall");
        if (s_.max_overlap > 0.0 && r.max_overlap > s_.max_overlap)
            fail(fmt::format("the largest overlap is {:.4g} d, beyond the bound {:.4g} d (--max-overlap)",
                             r.max_overlap, s_.max_overlap));
        unconverged_ = r.solve.converged ? 0 : unconverged_ + 1;
        if (s_.max_unconverged_steps > 0 && unconverged_ >= s_.max_unconverged_steps)
            fail(fmt::format("the solver hit its iteration cap on {} consecutive steps (bound {}, "
                             "--max-unconverged-steps; last quad norm {:.3g})",
                             unconverged_, s_.max_unconverged_steps, r.solve.quad));
        const auto& sys = cell.system();
        const bool walled = sys.wall.size() >= 2;  // a Lees–Edwards cell has none to escape
        const double y0 = walled ? sys.wall[0].y - s_.escape_margin : -INFINITY;
        const double y1 = walled ? sys.wall[1].y + s_.escape_margin : INFINITY;
        for (std::size_t i = 0; i < sys.particle_count(); ++i) {
            const auto& p = sys.pose[i];
            const auto& m = sys.motion[i];
            if (!std::isfinite(p.x.x()) || !std::isfinite(p.x.y()) || !std::isfinite(p.theta) || !std::isfinite(m.vx) ||
                !std::isfinite(m.vy) || !std::isfinite(m.w))
                fail(fmt::format("particle {} has a non-finite position or velocity", i));
            if (walled && s_.escape_margin > 0.0 && (p.x.y() < y0 || p.x.y() > y1))
                fail(fmt::format("particle {} left the cell (y = {:.4g}, walls at {:.4g} and {:.4g}, margin {} d)", i,
                                 p.x.y(), sys.wall[0].y, sys.wall[1].y, s_.escape_margin));
        }
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw Error(fmt::format("step {}: {}", step_, what));
    }
    GuardSettings s_;
    long step_ = 0, unconverged_ = 0;
};

}  // namespace gouge
