#pragma once
// gouge-shear's options and the small helpers of its console output.
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "gouge/analysis/force_pdf.hpp"
#include "gouge/scene/run_guard.hpp"
#include "gouge/scene/shear_cell.hpp"

namespace gouge_shear {

struct Options {
    gouge::ShearCellSettings cell;
    double mu_s = 0.4, mu_r = 0.0;
    int threads = 1;
    std::string shape = "disk";
    std::string cell_kind = "walls";
    bool restore_penetration = false;  // --restore-penetration: overlap correction 1
    int sides = 6;
    long vtk_every = 0;
    std::vector<long> fc2d_at;  // shear steps whose pair problem is written in Siconos's fc2d format
    long checkpoint_every = 2000;
    long stop_after_steps = 0;
    bool resume = false;
    gouge::GuardSettings guard;
    gouge::ForcePdfFitSettings pdf;
    double bulk_margin = 3.0;  // d: the bulk window leaves out this much along each wall
    int profile_classes = 0;   // height classes of profiles.csv; 0: about one per d
    std::string out = "gouge-shear-out";
    bool quiet = false;
};

inline std::string duration(double s) {
    if (s < 120) return fmt::format("{:.0f}s", s);
    const long whole = std::lround(s);  // rounded once: never "3m60s"
    return fmt::format("{}m{:02d}s", whole / 60, static_cast<int>(whole % 60));
}

template <class S>
std::string shape_name() {
    if constexpr (std::is_same_v<S, gouge::Disk>)
        return "disks";
    else
        return fmt::format("{}-gons", S::sides);
}

}  // namespace gouge_shear
