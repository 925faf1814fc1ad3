#pragma once
// The settings of one Moreau–Jean step and of its NLGS (docs/method.md,
// "Time stepping"), apart from the solver so that programs which only pass
// them on (gouge-reproduce) need not compile it.
#include <cmath>

#include "gouge/core/error.hpp"

namespace gouge {

/// Settings of the NLGS.
struct NlgsSettings {
    double tolerance = 1.666e-4;  ///< on the quad norm (maxm: 16 × tolerance)
    int max_iterations = 1000;    ///< iteration cap
    bool conjugate_gradient = false;  ///< NNCG acceleration of the sweeps (nlgs.hpp; serial, contact order)
    double relaxation = 1.0;  ///< ω ∈ (0, 2) of the relaxed local update Π_K(R_old + ω (R_GS − R_old)) (nlgs.hpp)
    int skip_open = 0;  ///< 0: off; else about the longest run of sweeps an open contact (R = 0) sits out,
                        ///< rounded up to a multiple of 4 (nlgs.hpp; ignored by NNCG)
    int check_every = 1;  ///< k: the norms are summed and the tolerance tested on the last two sweeps of every k (and on
                          ///< the full sweeps that skipping asks for, and the last one the cap allows; 1 or 2:
                          ///< every sweep; nlgs.hpp, docs/method.md; ignored by NNCG)
    double normal_jump = 0.0;  ///< > 0: a tested sweep also ends the solve only if no contact's own update raised its
                               ///< normal velocity by this much or more (velocity units; nlgs.hpp); 0: off
};

/// β, the share of an overlap the gap term β g/h corrects in one step: the
/// default of every scene and program (chosen in docs/accuracy.md,
/// "Convergence in the numerical parameters"; 0: max(g, 0)/h, overlaps are
/// left alone; 1: g/h, an overlap is removed in one step).
inline constexpr double default_overlap_correction = 0.05;

/// Settings of the θ-method.
struct StepSettings {
    double dt = 1e-3;                  ///< time step h
    double theta = 0.5;                ///< θ ∈ [0.5, 1]
    double alert = 0.01;               ///< alert distance of the detection
    double alert_sweep = 0.0;          ///< k: a pair's alert grows by k h times a bound on its points' relative
                                       ///< speed at the step's start (moreau_jean.hpp, docs/method.md); 0: fixed
                                       ///< (the shear cell's shear: 1, ShearCellSettings)
    int redetect = 0;                  ///< after the solve, detect again with the swept alert of the solved
                                       ///< velocities and solve again if contacts were added, at most this many
                                       ///< times (needs alert_sweep > 0)
    double overlap_correction = default_overlap_correction;  ///< β of the gap term β g/h of overlaps
    bool compute_error = true;         ///< natural-map error every step
    NlgsSettings nlgs;                 ///< tolerance and cap
    bool strips = true;                ///< sweep on the strips of strip_schedule.hpp where the cell is wide enough
                                       ///< (false: one sweep in contact order)
    int threads = 1;                   ///< OpenMP threads of the strip sweep (parallel_nlgs.hpp): any count, same bits
    int max_strips = 64;               ///< at most this many strips (a multiple of 4 in 4..64; strip_count())

    /// Throws gouge::Error naming the first invalid setting.
    void validate() const {
        require(dt > 0.0 && std::isfinite(dt), "step: the time step must be positive");
        require(theta >= 0.5 && theta <= 1.0, "step: theta must lie in [0.5, 1]");
        require(alert >= 0.0 && std::isfinite(alert), "step: the alert distance must be >= 0");
        require(alert_sweep >= 0.0 && alert_sweep <= 100.0, "step: the alert sweep must lie in [0, 100]");
        require(redetect >= 0 && redetect <= 16, "step: redetect must lie in 0..16");
        require(redetect == 0 || alert_sweep > 0.0, "step: redetect needs a swept alert (alert sweep > 0)");
        require(overlap_correction >= 0.0 && overlap_correction <= 1.0, "step: the overlap correction must lie in [0, 1]");
        require(nlgs.tolerance > 0.0, "step: the solver tolerance must be positive");
        require(nlgs.max_iterations >= 1, "step: the iteration cap must be at least 1");
        require(nlgs.relaxation > 0.0 && nlgs.relaxation < 2.0, "step: the relaxation must lie in (0, 2)");
        require(nlgs.skip_open >= 0 && nlgs.skip_open <= 4096, "step: skip-open must lie in 0..4096");
        require(nlgs.check_every >= 1 && nlgs.check_every <= 64, "step: check-every must lie in 1..64");
        require(nlgs.normal_jump >= 0.0 && std::isfinite(nlgs.normal_jump), "step: the normal jump bound must be >= 0");
        require(threads >= 1 && threads <= 256, "step: threads must lie in 1..256");
        require(max_strips >= 4 && max_strips <= 64 && max_strips % 4 == 0,
                "step: max-strips must be a multiple of 4 in 4..64");
    }
};

}  // namespace gouge
