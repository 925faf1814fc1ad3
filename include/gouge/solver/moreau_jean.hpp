#pragma once
// gouge's time stepper: the Moreau–Jean θ-method with nonlinear Gauss–Seidel.
//
//   Moreau, "Some numerical methods in multibody dynamics", Eur. J. Mech. A 13 (1994);
//   Jean, "The non-smooth contact dynamics method", CMAME 177 (1999);
//   Radjai & Richefeu, "Contact dynamics as a nonsmooth discrete element method",
//   Mech. Mater. 41 (2009).
//
// One step of size h (docs/method.md, "Time stepping"; docs/architecture.md,
// "The pipeline of one step"), in the stages of step():
//   detect      predicted configuration x_m = x + (1 − θ) h v; broad phase
//               (CellGrid), narrow phase (collide overloads, found by ADL) →
//               contact manifolds of one or two points;
//   rows        a contact row per point (W block, the law's parameters, gap
//               term β g/h of overlaps);
//   free        free velocity v_free = v + h M⁻¹ F_ext;
//   warm_start  the previous step's impulses of persistent contacts applied;
//   solve       NLGS (nlgs.hpp, parallel_nlgs.hpp) to tolerance or cap;
//   error       the natural-map error (and, in a Lees–Edwards cell, the image
//               rows appended to the pairs for the analysis);
//   integrate   v ← v_free + M⁻¹ H R (done by the NLGS), and
//               x ← x + h (θ v_new + (1 − θ) v_old);
//   walls       the walls' (or the Lees–Edwards height's) motion.
// Particle–particle contacts follow PairLaw, particle–wall contacts WallLaw:
// a scene whose particles have no rolling friction carries no third unknown
// for them. A Lees–Edwards cell (sys.lees_edwards) is periodic in y too: the
// particles within reach of its bottom get images above its top for the
// detection, the pairs found through them are solved with the height as a
// third body (image_contacts.hpp), and particles leaving through the top or
// the bottom come back through the other side with the images' velocity
// subtracted or added (Lees & Edwards 1972).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "gouge/broadphase/grid.hpp"
#include "gouge/collide/disk_disk.hpp"
#include "gouge/collide/polygon_polygon.hpp"
#include "gouge/collide/wall.hpp"
#include "gouge/core/error.hpp"
#include "gouge/solver/contact_group.hpp"
#include "gouge/solver/image_contacts.hpp"
#include "gouge/solver/nlgs.hpp"
#include "gouge/solver/parallel_nlgs.hpp"
#include "gouge/solver/step_report.hpp"
#include "gouge/solver/step_settings.hpp"
#include "gouge/solver/system.hpp"

namespace gouge {

/// Moreau–Jean stepping of a `System<S>` with pair law `PairLaw` and wall law `WallLaw`.
template <Shape S, ContactLaw PairLaw, ContactLaw WallLaw>
class MoreauJean {
public:
    /// A stepper with the given laws and settings.
    MoreauJean(PairLaw pair_law, WallLaw wall_law, StepSettings settings)
        : pair_law_(pair_law), wall_law_(wall_law), settings_(settings) {
        settings_.validate();
    }

    /// Advances `sys` by one step and reports on it: the stages below, in
    /// order, each timed in the report under its own name.
    StepReport step(System<S>& sys) {
        StepReport rep;
        StageClock clock;
        detect(sys);
        rep.seconds.detect = clock.lap();
        build_rows(sys, rep);
        rep.seconds.rows = clock.lap();
        add_free_velocities(sys);
        if (settings_.redetect > 0) free_ = sys.motion;
        rep.seconds.free = clock.lap();
        warm_start(sys, rep);
        rep.seconds.warm_start = clock.lap();
        solve(sys, rep);
        for (int pass = 0; pass < settings_.redetect && redetect(sys, rep); ++pass) {
            const NlgsResult first = rep.solve;
            solve(sys, rep);
            rep.solve.iterations += first.iterations;
            rep.solve.updates += first.updates;
            rep.solve.skipped += first.skipped;
            ++rep.redetections;
        }
        rep.seconds.solve = clock.lap();
        measure_error(sys, rep);
        rep.seconds.error = clock.lap();
        integrate(sys);
        rep.seconds.integrate = clock.lap();
        move_walls(sys);
        rep.seconds.walls = clock.lap();
        return rep;
    }

    /// Particle–particle contacts of the last step.
    [[nodiscard]] const ContactGroup<PairLaw>& pair_contacts() const { return pairs_; }
    /// The contacts of the last step across a Lees–Edwards cell's sliding
    /// boundary (also among pair_contacts(); body j seen through its image above).
    [[nodiscard]] const ContactGroup<PairLaw>& image_contacts() const { return images_; }
    /// Particle–wall contacts of the last step.
    [[nodiscard]] const ContactGroup<WallLaw>& wall_contacts() const { return walls_; }
    /// The settings in use.
    [[nodiscard]] const StepSettings& settings() const { return settings_; }
    /// Replaces the NLGS settings (tolerance, cap, acceleration) from the next step on.
    void set_nlgs(const NlgsSettings& s) { settings_.nlgs = s; settings_.validate(); }
    /// Sets the OpenMP threads of the strip sweep (the trajectory does not depend on them).
    void set_threads(int threads) { settings_.threads = threads; settings_.validate(); }

    /// What the next step needs of this one (the keys and impulses of its
    /// contacts, for the warm start), written for a checkpoint.
    template <class Archive>
    void save_warm_start(Archive& a) const {
        if (warm_start_loaded_) {  // restored and not stepped since
            save_impulses(a, previous_pairs_);
            save_impulses(a, previous_walls_);
            return;
        }
        save_group(a, pairs_);
        save_group(a, walls_);
    }
    /// Restores what save_warm_start wrote: the next step continues exactly.
    template <class Archive>
    void load_warm_start(Archive& a) {
        load_impulses(a, previous_pairs_);
        load_impulses(a, previous_walls_);
        pairs_.clear();
        walls_.clear();
        images_.clear();
        warm_start_loaded_ = true;
    }

private:
    struct StageClock {
        std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
        double lap() {
            const auto now = std::chrono::steady_clock::now();
            const double t = std::chrono::duration<double>(now - last).count();
            last = now;
            return t;
        }
    };
    const LeesEdwards* lees_edwards(const System<S>& sys) const {
        return sys.lees_edwards ? &*sys.lees_edwards : nullptr;
    }

    // Stage 1: the predicted configuration x_m = x + (1 − θ) h v, the broad
    // phase (CellGrid) and the narrow phase (collide overloads, found by ADL):
    // a manifold per touching pair, in its group.
    void detect(System<S>& sys) {
        const double h = settings_.dt, th = settings_.theta;
        const std::size_t n = sys.particle_count();
        old_ = sys.motion;
        predicted_.resize(n);
        centre_.resize(n);
        bound_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const BodyMotion& m = sys.motion[i];
            predicted_[i].x = sys.pose[i].x + (1.0 - th) * h * Vec2(m.vx, m.vy);
            predicted_[i].theta = sys.pose[i].theta + (1.0 - th) * h * m.w;
            centre_[i] = predicted_[i].x;
            bound_[i] = sys.shape[i].bounding_radius();
        }
        if (!warm_start_loaded_) {
            pairs_.impulses_by_key(previous_pairs_);
            walls_.impulses_by_key(previous_walls_);
        }
        warm_start_loaded_ = false;
        find_contacts(sys, pairs_, walls_, images_, false);
    }

    // The manifolds at x_m of every pair within its alert (pair_alert) of the
    // other, into the three groups (cleared first). The pair's speed is the
    // larger of its bounds at the step's start (old_) and, when `solved`, at
    // sys.motion (redetect(); in detect() they are old_ itself).
    void find_contacts(const System<S>& sys, ContactGroup<PairLaw>& pairs, ContactGroup<WallLaw>& walls,
                       ContactGroup<PairLaw>& images, bool solved) {
        const double h = settings_.dt, th = settings_.theta;
        const std::size_t n = sys.particle_count();
        const bool swept = settings_.alert_sweep > 0.0;
        centre_.resize(n);
        bound_.resize(n);
        // The broad phase's alert covers every pair's: |v_i − v_j| ≤ 2 max|v|, plus the images' own velocity.
        double fastest = 0.0, image = 0.0;
        const LeesEdwards* le = lees_edwards(sys);
        const std::vector<BodyMotion>* const velocities[] = {&old_, &sys.motion};
        if (swept)
            for (const std::vector<BodyMotion>* v : std::span(velocities, solved ? 2 : 1)) {
                for (std::size_t i = 0; i < n; ++i)
                    fastest = std::max(fastest, std::hypot((*v)[i].vx, (*v)[i].vy) + std::abs((*v)[i].w) * bound_[i]);
                for (std::size_t k = 0; k < sys.wall.size(); ++k)
                    fastest = std::max(fastest, std::hypot((*v)[sys.wall_body(k)].vx, (*v)[sys.wall_body(k)].vy));
                if (le) image = std::max(image, std::hypot((*v)[le->body].vx, (*v)[le->body].vy));
            }
        broad_alert_ = pair_alert(2.0 * fastest + image);
        pairs.clear();
        walls.clear();
        images.clear();
        if (le) add_images_above(*le, n);
        grid_.build(centre_, bound_, sys.box, broad_alert_);
        grid_.for_each_pair([&](std::uint32_t i, std::uint32_t j, const Vec2& d) {
            if (j < n) {
                add_pair_manifold(pairs, sys, i, j, d, std::numeric_limits<std::uint32_t>::max(), solved);
            } else if (i < n) {  // j is an image above the cell: a contact across the sliding boundary
                add_pair_manifold(images, sys, i, image_of_[j - n], d, le->body, solved);
            }
        });
        for (std::size_t k = 0; k < sys.wall.size(); ++k) {
            HorizontalWall w = sys.wall[k];
            const std::uint32_t body = sys.wall_body(k);
            w.y += (1.0 - th) * h * old_[body].vy;
            for (std::uint32_t i = 0; i < n; ++i) {
                ContactManifold m;
                const double alert = detection_alert(
                    [&](const std::vector<BodyMotion>& v) { return wall_speed(v, i, body); }, sys.motion, solved);
                collide(sys.shape[i], predicted_[i], w, alert, m);
                if (m.count == 0) continue;
                m.set_bodies(i, body);
                walls.manifolds.push_back(m);
            }
        }
    }

    // After the solve: the contacts that the solved velocities' swept alert
    // adds (a pair whose speed grew in the step: a grain tipping over a corner,
    // a chain giving way), at the same x_m. When there are any, the rows are
    // built anew with every impulse kept by its contact's key (the new ones
    // at zero) and the velocities made from them, and the step is solved
    // again from there. Returns whether it added contacts.
    bool redetect(System<S>& sys, StepReport& rep) {
        find_contacts(sys, more_pairs_, more_walls_, more_images_, true);
        // from the second pass on the solved velocities can be slower than the
        // last pass's, and an alert smaller: every pair found before is kept
        keep_found(pairs_, more_pairs_);
        keep_found(walls_, more_walls_);
        keep_found(images_, more_images_);
        auto points = [](const auto& g) {
            std::size_t c = 0;
            for (const auto& m : g.manifolds) c += static_cast<std::size_t>(m.count);
            return c;
        };
        // the old points are among the new: an unchanged count adds nothing
        if (points(more_pairs_) + points(more_walls_) + points(more_images_) ==
            points(pairs_) + points(walls_) + points(images_))
            return false;
        typename ContactGroup<PairLaw>::Impulses kept_pairs, kept_images;
        typename ContactGroup<WallLaw>::Impulses kept_walls;
        pairs_.impulses_by_key(kept_pairs);
        walls_.impulses_by_key(kept_walls);
        images_.impulses_by_key(kept_images);
        std::swap(pairs_.manifolds, more_pairs_.manifolds);
        std::swap(walls_.manifolds, more_walls_.manifolds);
        std::swap(images_.manifolds, more_images_.manifolds);
        rep.side_side_pairs = 0;
        build_rows(sys, rep);
        pairs_.warm_start_from(kept_pairs);
        walls_.warm_start_from(kept_walls);
        images_.warm_start_from(kept_images);
        // v = v_free + M⁻¹ Hᵀ R anew: a manifold that gained a point may number
        // its points otherwise, so a kept impulse can sit on another point now
        sys.motion = free_;
        apply_every_impulse(sys);
        return true;
    }

    // Stage 2: a contact row per manifold point (W block, gap term β g/h or
    // g/h); the rows across a Lees–Edwards boundary carry the height's mass.
    void build_rows(const System<S>& sys, StepReport& rep) {
        const double h = settings_.dt;
        const double beta = settings_.overlap_correction;
        pairs_.build_rows(pair_law_, sys.motion, h, beta);
        walls_.build_rows(wall_law_, sys.motion, h, beta);
        images_.build_rows(pair_law_, sys.motion, h, beta);
        if (const LeesEdwards* le = lees_edwards(sys))
            for (auto& r : images_.rows) add_height_mass(r, sys.motion[le->body]);
        rep.pair_contacts = pairs_.size() + images_.size();
        rep.wall_contacts = walls_.size();
        for (const auto& m : pairs_.manifolds) rep.side_side_pairs += m.count >= 2;
        for (const auto& m : images_.manifolds) rep.side_side_pairs += m.count >= 2;
        for (double g : pairs_.gap) rep.max_overlap = std::max(rep.max_overlap, -g);
        for (double g : walls_.gap) rep.max_overlap = std::max(rep.max_overlap, -g);
        for (double g : images_.gap) rep.max_overlap = std::max(rep.max_overlap, -g);
    }

    // Stage 3: free velocities v + h M⁻¹ F_ext (gravity, the walls' loads, the
    // Lees–Edwards height's load).
    void add_free_velocities(System<S>& sys) const {
        const double h = settings_.dt;
        for (std::size_t i = 0; i < sys.particle_count(); ++i) {
            sys.motion[i].vx += h * sys.gravity.x();
            sys.motion[i].vy += h * sys.gravity.y();
        }
        for (std::size_t k = 0; k < sys.wall.size(); ++k) {
            BodyMotion& m = sys.motion[sys.wall_body(k)];
            m.vy += h * m.inv_mass_y * sys.wall_load[k].y();
        }
        if (const LeesEdwards* le = lees_edwards(sys)) {
            BodyMotion& m = sys.motion[le->body];
            m.vy += h * m.inv_mass_y * le->load;
        }
    }

    // Stage 4: the impulses of contacts that persist (same bodies and
    // feature) taken from the last step and applied to the free velocities.
    void warm_start(System<S>& sys, StepReport& rep) {
        rep.persistent_contacts = pairs_.warm_start_from(previous_pairs_) + walls_.warm_start_from(previous_walls_) +
                                  images_.warm_start_from(previous_pairs_);
        apply_every_impulse(sys);
    }
    // v ← v + M⁻¹ Hᵀ R of every group's rows (the images' through the height).
    void apply_every_impulse(System<S>& sys) {
        apply_impulses(pairs_, std::span<BodyMotion>(sys.motion));
        apply_impulses(walls_, std::span<BodyMotion>(sys.motion));
        if (const LeesEdwards* le = lees_edwards(sys))
            apply_impulses(ImageContacts<PairLaw>{images_, le->body}, std::span<BodyMotion>(sys.motion));
    }

    // Stage 5: NLGS (nlgs.hpp) to tolerance or cap, swept on the strips of
    // strip_schedule.hpp when the cell is wide enough (on settings_.threads
    // threads, parallel_nlgs.hpp: the same bits for any thread count); a
    // Lees–Edwards cell's rows across its sliding boundary, which all load
    // its height, after the strips on one thread.
    void solve(System<S>& sys, StepReport& rep) {
        const std::span<BodyMotion> motion(sys.motion);
        const LeesEdwards* le = lees_edwards(sys);
        ImageContacts<PairLaw> images{images_, le ? le->body : 0};
        if (settings_.nlgs.conjugate_gradient) {  // NNCG: serial, in contact order
            rep.solve = le ? nlgs(motion, settings_.nlgs, pairs_, walls_, images)
                           : nlgs(motion, settings_.nlgs, pairs_, walls_);
            return;
        }
        double reach = 0.0;
        for (double b : bound_) reach = std::max(reach, b);
        const int strips = settings_.strips ? strip_count(sys.box.width, 2.0 * reach + broad_alert_, settings_.max_strips) : 0;
        const StripSchedule sched = strip_schedule(strips, std::span<const Pose>(predicted_),
                                                   std::span<const BodyMotion>(sys.motion), sys.box, pairs_, walls_);
        if (le) {
            rep.solve = sched.usable()
                            ? strip_nlgs(sched, settings_.threads, motion, settings_.nlgs, images, pairs_, walls_)
                            : nlgs(motion, settings_.nlgs, pairs_, walls_, images);
            return;
        }
        rep.solve = sched.usable() ? strip_nlgs(sched, settings_.threads, motion, settings_.nlgs, pairs_, walls_)
                                   : nlgs(motion, settings_.nlgs, pairs_, walls_);
    }

    // Stage 6: the natural-map error of the solution; then the image contacts
    // join the pairs, where the analysis and the next warm start read them.
    void measure_error(const System<S>& sys, StepReport& rep) {
        const std::span<const BodyMotion> motion(sys.motion);
        const LeesEdwards* le = lees_edwards(sys);
        rep.natural_map_error =
            !settings_.compute_error ? NAN
            : le ? natural_map_error(motion, pairs_, walls_, ImageContacts<PairLaw>{images_, le->body})
                 : natural_map_error(motion, pairs_, walls_);
        if (le) pairs_.append(images_);
        rep.natural_map_error_walls = settings_.compute_error ? natural_map_error(motion, walls_) : NAN;
        for (const auto& r : pairs_.rows) rep.active_contacts += r.R[0] > 0.0;
        for (const auto& r : walls_.rows) rep.active_contacts += r.R[0] > 0.0;
    }

    // Stage 7: x ← x + h (θ v_new + (1 − θ) v_old), x wrapped into [0, L).
    void integrate(System<S>& sys) const {
        const double h = settings_.dt, th = settings_.theta;
        for (std::size_t i = 0; i < sys.particle_count(); ++i) {
            const BodyMotion &m = sys.motion[i], &o = old_[i];
            if (!std::isfinite(m.vx) || !std::isfinite(m.vy) || !std::isfinite(m.w))
                throw Error("step: the velocity of particle " + std::to_string(i) +
                            " is not finite: the solver diverged");
            Pose& p = sys.pose[i];
            p.x.x() = sys.box.wrap(p.x.x() + h * (th * m.vx + (1.0 - th) * o.vx));
            p.x.y() += h * (th * m.vy + (1.0 - th) * o.vy);
            p.theta += h * (th * m.w + (1.0 - th) * o.w);
        }
    }

    // Stage 8: the walls by the same rule, or a Lees–Edwards cell's height and
    // shift and the particles that left through its top or bottom.
    void move_walls(System<S>& sys) const {
        const double h = settings_.dt, th = settings_.theta;
        for (std::size_t k = 0; k < sys.wall.size(); ++k) {
            const std::uint32_t b = sys.wall_body(k);
            const BodyMotion &m = sys.motion[b], &o = old_[b];
            if (!std::isfinite(m.vy)) throw Error("step: the velocity of wall " + std::to_string(k) + " is not finite");
            sys.wall[k].y += h * (th * m.vy + (1.0 - th) * o.vy);
            sys.wall[k].shift += h * (th * m.vx + (1.0 - th) * o.vx);
        }
        if (sys.lees_edwards) slide_and_wrap(sys);
    }

    // Images above the cell's top of the particles within reach of its bottom,
    // at the predicted configuration: appended to the detection's centres.
    void add_images_above(const LeesEdwards& le, std::size_t n) {
        const double h = settings_.dt, th = settings_.theta;
        const BodyMotion& m = old_[le.body];  // the step's start (detect() and redetect() alike)
        const Vec2 offset{le.shift + (1.0 - th) * h * m.vx, le.height + (1.0 - th) * h * m.vy};
        double reach = 0.0, beyond_top = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            reach = std::max(reach, bound_[i]);
            beyond_top = std::max(beyond_top, predicted_[i].x.y() - offset.y());  // predicted above the top
        }
        reach = 2.0 * reach + broad_alert_;
        require(offset.y() > 2.0 * reach, "step: a Lees–Edwards cell must be higher than twice the contact reach");
        const double band = reach + beyond_top;  // every partner of a particle near (or past) the top
        image_of_.clear();
        for (std::uint32_t i = 0; i < n; ++i)
            if (predicted_[i].x.y() < band) {
                centre_.push_back(predicted_[i].x + offset);
                bound_.push_back(bound_[i]);
                image_of_.push_back(i);
            }
    }
    // Puts into `found` each manifold of `old` that it lacks, or in which it has
    // fewer points (by the pair's bodies), so that redetection only adds.
    template <class Group>
    static void keep_found(const Group& old, Group& found) {
        std::vector<std::pair<std::uint64_t, std::uint32_t>> index;
        index.reserve(found.manifolds.size());
        auto bodies = [](const ContactManifold& m) {
            return (static_cast<std::uint64_t>(m.point[0].i) << 32) | m.point[0].j;
        };
        for (std::uint32_t k = 0; k < found.manifolds.size(); ++k) index.emplace_back(bodies(found.manifolds[k]), k);
        std::sort(index.begin(), index.end());
        for (const ContactManifold& m : old.manifolds) {
            const auto it = std::lower_bound(index.begin(), index.end(), std::pair{bodies(m), std::uint32_t{0}});
            if (it == index.end() || it->first != bodies(m)) {
                found.manifolds.push_back(m);
            } else if (found.manifolds[it->second].count < m.count) {
                found.manifolds[it->second] = m;
            }
        }
    }
    // The alert distance of a pair whose points approach at most at `speed`:
    // the fixed alert plus k h speed (k = alert_sweep), the most their gap can
    // close in the rest of the step at that speed (for k ≥ θ): the bound of
    // conservative advancement (Mirtich, "Impulse-based dynamic simulation of
    // rigid body systems", PhD thesis, UC Berkeley 1996; docs/method.md).
    double pair_alert(double speed) const {
        return settings_.alert + settings_.alert_sweep * settings_.dt * speed;
    }
    // The alert a pair is detected with: the fixed alert, or the swept alert of its
    // speed(v) at the step's start (old_), or, when `solved`, of the larger of that
    // and its speed at `now` (redetection).
    template <class Speed>
    double detection_alert(Speed speed, const std::vector<BodyMotion>& now, bool solved) const {
        if (!(settings_.alert_sweep > 0.0)) return settings_.alert;
        return pair_alert(solved ? std::max(speed(old_), speed(now)) : speed(old_));
    }
    // The fastest any point of particle i approaches any point of body j under
    // velocities v: |v_i − v_j| + |ω_i| ρ_i + |ω_j| ρ_j; `image` names the body
    // whose velocity j's image adds (a Lees–Edwards height), or none (max()).
    double pair_speed(const std::vector<BodyMotion>& v, std::uint32_t i, std::uint32_t j, std::uint32_t image) const {
        double vx = v[i].vx - v[j].vx, vy = v[i].vy - v[j].vy;
        if (image != std::numeric_limits<std::uint32_t>::max()) {
            vx -= v[image].vx;
            vy -= v[image].vy;
        }
        return std::hypot(vx, vy) + std::abs(v[i].w) * bound_[i] + std::abs(v[j].w) * bound_[j];
    }
    // The same for particle i and a wall body (which never turns).
    double wall_speed(const std::vector<BodyMotion>& v, std::uint32_t i, std::uint32_t wall) const {
        return std::hypot(v[i].vx - v[wall].vx, v[i].vy - v[wall].vy) + std::abs(v[i].w) * bound_[i];
    }
    // The manifold of particles i and j (d = x_i − x_j, minimum image in x, or
    // j's image above a Lees–Edwards cell, which also moves with body `image`),
    // appended to group g if they touch.
    void add_pair_manifold(ContactGroup<PairLaw>& g, const System<S>& sys, std::uint32_t i, std::uint32_t j,
                           const Vec2& d, std::uint32_t image, bool solved) {
        ContactManifold m;
        const Pose image_j{predicted_[i].x - d, predicted_[j].theta};
        const double alert = detection_alert(
            [&](const std::vector<BodyMotion>& v) { return pair_speed(v, i, j, image); }, sys.motion, solved);
        collide(sys.shape[i], predicted_[i], sys.shape[j], image_j, alert, m);
        if (m.count == 0) return;
        m.set_bodies(i, j);
        g.manifolds.push_back(m);
    }
    // The height and the shift of a Lees–Edwards cell by the θ-method, then the
    // particles that left through the top or the bottom back into the cell.
    void slide_and_wrap(System<S>& sys) const {
        const double h = settings_.dt, th = settings_.theta;
        LeesEdwards& le = *sys.lees_edwards;
        BodyMotion& m = sys.motion[le.body];
        const BodyMotion& o = old_[le.body];
        if (!std::isfinite(m.vy)) throw Error("step: the velocity of the Lees–Edwards height is not finite");
        le.height += h * (th * m.vy + (1.0 - th) * o.vy);
        const double dx = h * (th * m.vx + (1.0 - th) * o.vx);
        le.displacement += dx;
        le.shift = sys.box.wrap(le.shift + dx);
        m.vx = le.shear_rate * le.height;  // γ̇ held as H changes: wrapping by it keeps v_x − γ̇ y continuous
        for (std::size_t i = 0; i < sys.particle_count(); ++i) {
            Pose& p = sys.pose[i];
            BodyMotion& v = sys.motion[i];
            while (p.x.y() >= le.height) {
                p.x.y() -= le.height;
                p.x.x() = sys.box.wrap(p.x.x() - le.shift);
                v.vx -= m.vx;
                v.vy -= m.vy;
            }
            while (p.x.y() < 0.0) {
                p.x.y() += le.height;
                p.x.x() = sys.box.wrap(p.x.x() + le.shift);
                v.vx += m.vx;
                v.vy += m.vy;
            }
        }
    }

    template <class Archive, class G>
    static void save_group(Archive& a, const G& g) {
        std::vector<decltype(g.rows[0].R)> R;
        for (const auto& r : g.rows) R.push_back(r.R);
        a.put(g.key);
        a.put(R);
    }
    template <class Archive, class Impulses>
    static void save_impulses(Archive& a, const Impulses& previous) {
        std::vector<std::uint64_t> key;
        std::vector<typename Impulses::value_type::second_type> R;
        for (const auto& [k, r] : previous) {
            key.push_back(k);
            R.push_back(r);
        }
        a.put(key);
        a.put(R);
    }
    template <class Archive, class Impulses>
    static void load_impulses(Archive& a, Impulses& previous) {
        std::vector<std::uint64_t> key;
        std::vector<typename Impulses::value_type::second_type> R;
        a.get(key);
        a.get(R);
        require(key.size() == R.size(), "checkpoint: contact keys and impulses differ in number");
        previous.resize(R.size());
        for (std::size_t k = 0; k < R.size(); ++k) previous[k] = {key[k], R[k]};
        std::sort(previous.begin(), previous.end());
    }

    PairLaw pair_law_;
    WallLaw wall_law_;
    StepSettings settings_;
    CellGrid grid_;
    std::vector<BodyMotion> old_;
    std::vector<Pose> predicted_;
    std::vector<Vec2> centre_;
    std::vector<double> bound_;
    double broad_alert_ = 0.0;  // the alert of the broad phase, at least every pair's
    ContactGroup<PairLaw> more_pairs_, more_images_;  // redetect()'s
    ContactGroup<WallLaw> more_walls_;
    std::vector<BodyMotion> free_;  // v_free, which redetect() applies the kept impulses to
    ContactGroup<PairLaw> pairs_;
    ContactGroup<WallLaw> walls_;
    ContactGroup<PairLaw> images_;         // across a Lees–Edwards boundary (body j through its image above)
    std::vector<std::uint32_t> image_of_;  // the particle of each image in the detection
    typename ContactGroup<PairLaw>::Impulses previous_pairs_;  // the last step's impulses, for the warm start
    typename ContactGroup<WallLaw>::Impulses previous_walls_;
    bool warm_start_loaded_ = false;  // previous_* come from a checkpoint, not from the rows
};

}  // namespace gouge
