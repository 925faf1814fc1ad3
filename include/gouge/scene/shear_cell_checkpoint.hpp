#pragma once
// A shear cell's checkpoint (docs/method.md, "Checkpoints"): the state a
// resumed run needs once the shear has started (poses, velocities, walls or
// the Lees–Edwards height, the time, and the warm start of the next step).
// The particles themselves are rebuilt from the settings (same seed) and
// checked against a hash of their radii. Archive: io/binary_archive.hpp's
// ArchiveWriter / ArchiveReader, or any type with put / get of the same.
#include <cstdint>
#include <vector>

#include <algorithm>

#include "gouge/core/error.hpp"
#include "gouge/scene/shear_cell.hpp"

namespace gouge {

/// Writes what load_checkpoint() needs into `a` (after start_shear).
template <class Archive, Shape S, ContactLaw L>
void save_checkpoint(Archive& a, const ShearCell<S, L>& cell) {
    require(cell.stepper_.has_value(), "shear cell: a checkpoint is written while shearing");
    const System<S>& sys = cell.sys_;
    a.put(cell.radius_hash());
    std::vector<double> pose;
    for (const auto& p : sys.pose) pose.insert(pose.end(), {p.x.x(), p.x.y(), p.theta});
    a.put(pose);
    a.put(sys.motion);
    a.put(sys.wall);
    if (sys.lees_edwards) {
        const LeesEdwards& le = *sys.lees_edwards;
        a.put(le.height), a.put(le.shift), a.put(le.displacement);
    }
    a.put(cell.time_);
    a.put(cell.initial_overlap_);
    a.put(static_cast<std::uint8_t>(cell.compacted_));
    cell.stepper_->save_warm_start(a);
}

/// Restores what save_checkpoint() wrote into a cell built with the same settings.
template <class Archive, Shape S, ContactLaw L>
void load_checkpoint(Archive& a, ShearCell<S, L>& cell) {
    System<S>& sys = cell.sys_;
    std::uint64_t h = 0;
    a.get(h);
    require(h == cell.radius_hash(), "checkpoint: its particles differ from these settings' (another seed or size?)");
    std::vector<double> pose;
    a.get(pose);
    require(pose.size() == 3 * sys.pose.size(), "checkpoint: the number of particles differs");
    for (std::size_t i = 0; i < sys.pose.size(); ++i)
        sys.pose[i] = Pose{Vec2{pose[3 * i], pose[3 * i + 1]}, pose[3 * i + 2]};
    std::vector<BodyMotion> motion;
    std::vector<HorizontalWall> wall;
    a.get(motion);
    a.get(wall);
    require(motion.size() == sys.motion.size() && wall.size() == sys.wall.size(),
            "checkpoint: the number of bodies differs");
    std::copy(motion.begin(), motion.end(), sys.motion.begin());  // in place: views of the arrays stay valid
    std::copy(wall.begin(), wall.end(), sys.wall.begin());
    if (sys.lees_edwards) {
        LeesEdwards& le = *sys.lees_edwards;
        a.get(le.height), a.get(le.shift), a.get(le.displacement);
        le.shear_rate = cell.shear_rate_;
    }
    a.get(cell.time_);
    a.get(cell.initial_overlap_);
    std::uint8_t c = 0;
    a.get(c);
    cell.compacted_ = c != 0;
    cell.stepper_.emplace(cell.law_, RoughWall{}, cell.step_settings());
    cell.stepper_->load_warm_start(a);
}

}  // namespace gouge
