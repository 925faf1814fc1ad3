#pragma once
// gouge's time stepper: the Moreau–Jean θ-method with nonlinear Gauss–Seidel.
//
//   Moreau, "Some numerical methods in multibody dynamics", Eur. J. Mech. A 13 (1994);
//   Jean, "The non-smooth contact dynamics method", CMAME 177 (1999);
//   Radjai & Richefeu, "Contact dynamics as a nonsmooth discrete element method",
//   Mech. Mater. 41 (2009).
//
// One step of size h (physics.md §4):
//   1. predicted configuration x_m = x + (1 − θ) h v; broad phase (CellGrid),
//      narrow phase (collide overloads, found by ADL) → contact frames, each
//      turned at once into a contact row (W block, gap term β g/h or g/h);
//   2. warm start from the previous step's impulses of persistent contacts;
//   3. free velocity v_free = v + h M⁻¹ F_ext, plus the warm-start impulses;
//   4. NLGS (nlgs.hpp) to tolerance or cap; the natural-map error;
//   5. v ← v_free + M⁻¹ H R (already done by the NLGS), and
//      x ← x + h (θ v_new + (1 − θ) v_old).
// Particle–particle contacts follow PairLaw, particle–wall contacts WallLaw:
// a scene whose particles have no rolling friction carries no third unknown
// for them. A Lees–Edwards cell (sys.lees_edwards) is periodic in y too: the
// particles within reach of its bottom get images above its top for the
// detection, the pairs found through them are solved with the height as a
// third body (image_contacts.hpp), and particles leaving through the top or
// the bottom come back through the other side with the images' velocity
// subtracted or added (Lees & Edwards 1972).
#include <chrono>
#include <memory>
#include <cmath>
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
#include "gouge/solver/system.hpp"

namespace gouge {

/// Settings of the θ-method.
struct StepSettings {
    double dt = 1e-3;                  ///< time step h
    double theta = 0.5;                ///< θ ∈ [0.5, 1]
    double alert = 0.01;               ///< alert distance of the detection
    bool restore_penetration = false;  ///< gap term g/h instead of max(g, 0)/h (overlap_correction 1)
    double overlap_correction = 0.0;   ///< β of the gap term β g/h of overlaps when not restore_penetration
    bool compute_error = true;         ///< natural-map error every step
    NlgsSettings nlgs;                 ///< tolerance and cap
    int threads = 1;                   ///< NLGS threads (parallel_nlgs.hpp; 1: the serial sweep)

    /// Throws gouge::Error naming the first invalid setting.
    void validate() const {
        require(dt > 0.0 && std::isfinite(dt), "step: the time step must be positive");
        require(theta >= 0.5 && theta <= 1.0, "step: theta must lie in [0.5, 1]");
        require(alert >= 0.0 && std::isfinite(alert), "step: the alert distance must be >= 0");
        require(overlap_correction >= 0.0 && overlap_correction <= 1.0, "step: the overlap correction must lie in [0, 1]");
        require(nlgs.tolerance > 0.0, "step: the solver tolerance must be positive");
        require(nlgs.max_iterations >= 1, "step: the iteration cap must be at least 1");
        require(threads >= 1 && threads <= 256, "step: threads must lie in 1..256");
    }
};

/// Moreau–Jean stepping of a System<S> with pair law PairLaw and wall law WallLaw.
template <Shape S, ContactLaw PairLaw, ContactLaw WallLaw>
class MoreauJean {
public:
    /// A stepper with the given laws and settings.
    MoreauJean(PairLaw pair_law, WallLaw wall_law, StepSettings settings)
        : pair_law_(pair_law), wall_law_(wall_law), settings_(settings) {
        settings_.validate();
    }

    /// Advances `sys` by one step and reports on it.
    StepReport step(System<S>& sys) {
        using clock = std::chrono::steady_clock;
        auto seconds = [](clock::time_point a, clock::time_point b) {
            return std::chrono::duration<double>(b - a).count();
        };
        StepReport rep;
        const double h = settings_.dt, th = settings_.theta;
        const std::size_t n = sys.particle_count();
        const auto t0 = clock::now();

        // 1. predicted configuration and detection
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
        pairs_.impulses_by_key(previous_pairs_);
        walls_.impulses_by_key(previous_walls_);
        pairs_.clear();
        walls_.clear();
        images_.clear();
        // the narrow phase's frames go straight into contact rows (no frame array is kept)
        const double beta = settings_.restore_penetration ? 1.0 : settings_.overlap_correction;
        std::size_t side_side = 0;
        const LeesEdwards* le = sys.lees_edwards ? &*sys.lees_edwards : nullptr;
        if (le) add_images_above(sys, *le, n);
        grid_.build(centre_, bound_, sys.box, settings_.alert);
        grid_.for_each_pair([&](std::uint32_t i, std::uint32_t j, const Vec2& d) {
            if (j < n) {
                side_side += add_pair_contacts(pairs_, sys, i, j, d, h, beta) == 2;
            } else if (i < n) {  // j is an image above the cell: a contact across the sliding boundary
                side_side += add_pair_contacts(images_, sys, i, image_of_[j - n], d, h, beta,
                                               &sys.motion[le->body]) == 2;
            }
        });
        for (std::size_t k = 0; k < sys.wall.size(); ++k) {
            HorizontalWall w = sys.wall[k];
            const std::uint32_t body = sys.wall_body(k);
            w.y += (1.0 - th) * h * sys.motion[body].vy;
            for (std::uint32_t i = 0; i < n; ++i) {
                FramePair fp;
                collide(sys.shape[i], predicted_[i], w, settings_.alert, fp);
                for (int c = 0; c < fp.count; ++c) {
                    ContactFrame f = fp.frame[c];
                    f.i = i;
                    f.j = body;
                    walls_.add(f, wall_law_, sys.motion, h, beta);
                }
            }
        }
        const auto t1 = clock::now();

        // 2. warm start
        rep.persistent_contacts = pairs_.warm_start_from(previous_pairs_) + walls_.warm_start_from(previous_walls_) +
                                  images_.warm_start_from(previous_pairs_);
        rep.pair_contacts = pairs_.size() + images_.size();
        rep.side_side_pairs = side_side;
        rep.wall_contacts = walls_.size();
        for (double g : pairs_.gap) rep.max_overlap = std::max(rep.max_overlap, -g);
        for (double g : walls_.gap) rep.max_overlap = std::max(rep.max_overlap, -g);
        for (double g : images_.gap) rep.max_overlap = std::max(rep.max_overlap, -g);
        const auto t2 = clock::now();

        // 3. free velocities, warm start
        for (std::size_t i = 0; i < n; ++i) {
            sys.motion[i].vx += h * sys.gravity.x();
            sys.motion[i].vy += h * sys.gravity.y();
        }
        for (std::size_t k = 0; k < sys.wall.size(); ++k) {
            BodyMotion& m = sys.motion[sys.wall_body(k)];
            m.vy += h * m.imy * sys.wall_load[k].y();
        }
        apply_impulses(pairs_, std::span<BodyMotion>(sys.motion));
        apply_impulses(walls_, std::span<BodyMotion>(sys.motion));
        if (le) {
            BodyMotion& m = sys.motion[le->body];
            m.vy += h * m.imy * le->load;
        }
        ImageContacts<PairLaw> images{images_, le ? le->body : 0};
        if (le) apply_impulses(images, std::span<BodyMotion>(sys.motion));

        // 4. NLGS (a Lees–Edwards cell's on one thread: the parallel strips do not wrap in y yet)
        if (le) {
            rep.solve = nlgs(std::span<BodyMotion>(sys.motion), settings_.nlgs, pairs_, walls_, images);
        } else if (settings_.threads > 1) {
            if (!team_) team_ = std::make_shared<ThreadTeam>(settings_.threads);
            double reach = 0.0;
            for (double b : bound_) reach = std::max(reach, b);
            const StripSchedule sched = strip_schedule(settings_.threads, std::span<const Pose>(predicted_),
                                                       std::span<const BodyMotion>(sys.motion), sys.box,
                                                       2.0 * reach + settings_.alert, pairs_, walls_);
            rep.solve = sched.usable ? parallel_nlgs(*team_, sched, std::span<BodyMotion>(sys.motion), settings_.nlgs,
                                                     pairs_, walls_)
                                     : nlgs(std::span<BodyMotion>(sys.motion), settings_.nlgs, pairs_, walls_);
        } else {
            rep.solve = nlgs(std::span<BodyMotion>(sys.motion), settings_.nlgs, pairs_, walls_);
        }
        const auto t3 = clock::now();
        rep.natural_map_error =
            !settings_.compute_error ? NAN
            : le                     ? natural_map_error(std::span<const BodyMotion>(sys.motion), pairs_, walls_, images)
                                     : natural_map_error(std::span<const BodyMotion>(sys.motion), pairs_, walls_);
        if (le) {  // the analysis and the next warm start read the image contacts as pairs
            pairs_.rows.insert(pairs_.rows.end(), images_.rows.begin(), images_.rows.end());
            pairs_.branch.insert(pairs_.branch.end(), images_.branch.begin(), images_.branch.end());
            pairs_.gap.insert(pairs_.gap.end(), images_.gap.begin(), images_.gap.end());
            pairs_.key.insert(pairs_.key.end(), images_.key.begin(), images_.key.end());
        }
        rep.natural_map_error_walls = settings_.compute_error
                                          ? natural_map_error(std::span<const BodyMotion>(sys.motion), walls_)
                                          : NAN;
        for (const auto& r : pairs_.rows) rep.active_contacts += r.R[0] > 0.0;
        for (const auto& r : walls_.rows) rep.active_contacts += r.R[0] > 0.0;

        // 5. positions
        for (std::size_t i = 0; i < n; ++i) {
            const BodyMotion &m = sys.motion[i], &o = old_[i];
            if (!std::isfinite(m.vx) || !std::isfinite(m.vy) || !std::isfinite(m.w))
                throw Error("step: the velocity of particle " + std::to_string(i) +
                            " is not finite: the solver diverged");
            Pose& p = sys.pose[i];
            p.x.x() = sys.box.wrap(p.x.x() + h * (th * m.vx + (1.0 - th) * o.vx));
            p.x.y() += h * (th * m.vy + (1.0 - th) * o.vy);
            p.theta += h * (th * m.w + (1.0 - th) * o.w);
        }
        for (std::size_t k = 0; k < sys.wall.size(); ++k) {
            const std::uint32_t b = sys.wall_body(k);
            const BodyMotion &m = sys.motion[b], &o = old_[b];
            if (!std::isfinite(m.vy)) throw Error("step: the velocity of wall " + std::to_string(k) + " is not finite");
            sys.wall[k].y += h * (th * m.vy + (1.0 - th) * o.vy);
            sys.wall[k].shift += h * (th * m.vx + (1.0 - th) * o.vx);
        }
        if (le) slide_and_wrap(sys);
        const auto t4 = clock::now();
        rep.seconds_detect = seconds(t0, t1);
        rep.seconds_build = seconds(t1, t2);
        rep.seconds_solve = seconds(t2, t3);
        rep.seconds_integrate = seconds(t3, t4);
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

    /// What the next step needs of this one (the keys and impulses of its
    /// contacts, for the warm start), written for a checkpoint.
    template <class Archive>
    void save_warm_start(Archive& a) const {
        save_group(a, pairs_);
        save_group(a, walls_);
    }
    /// Restores what save_warm_start wrote: the next step continues exactly.
    template <class Archive>
    void load_warm_start(Archive& a) {
        load_group(a, pairs_);
        load_group(a, walls_);
    }

private:
    // Images above the cell's top of the particles within reach of its bottom,
    // at the predicted configuration: appended to the detection's centres.
    void add_images_above(const System<S>& sys, const LeesEdwards& le, std::size_t n) {
        const double h = settings_.dt, th = settings_.theta;
        const BodyMotion& m = sys.motion[le.body];
        const Vec2 offset{le.shift + (1.0 - th) * h * m.vx, le.height + (1.0 - th) * h * m.vy};
        double reach = 0.0, beyond_top = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            reach = std::max(reach, bound_[i]);
            beyond_top = std::max(beyond_top, predicted_[i].x.y() - offset.y());  // predicted above the top
        }
        reach = 2.0 * reach + settings_.alert;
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
    // The contacts of particles i and j (d = x_i − x_j, minimum image in x) as
    // rows of group g; with `height`, j is seen through its image above a
    // Lees–Edwards cell and the height's mass enters the rows. Returns the
    // number of contact points (2: a side–side pair).
    int add_pair_contacts(ContactGroup<PairLaw>& g, const System<S>& sys, std::uint32_t i, std::uint32_t j,
                          const Vec2& d, double h, double beta, const BodyMotion* height = nullptr) {
        FramePair fp;
        const Pose image_j{predicted_[i].x - d, predicted_[j].theta};
        collide(sys.shape[i], predicted_[i], sys.shape[j], image_j, settings_.alert, fp);
        for (int k = 0; k < fp.count; ++k) {
            ContactFrame f = fp.frame[k];
            f.i = i;
            f.j = j;
            g.add(f, pair_law_, sys.motion, h, beta);
            if (height) add_height_mass(g.rows.back(), *height);
        }
        return fp.count;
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
    template <class Archive, class G>
    static void load_group(Archive& a, G& g) {
        std::vector<std::uint64_t> key;
        std::vector<std::remove_cvref_t<decltype(g.rows[0].R)>> R;
        a.get(key);
        a.get(R);
        require(key.size() == R.size(), "checkpoint: contact keys and impulses differ in number");
        g.clear();
        g.rows.resize(R.size());
        for (std::size_t k = 0; k < R.size(); ++k) g.rows[k].R = R[k];
        g.key = std::move(key);
        g.branch.assign(R.size(), Vec2::Zero());
        g.gap.assign(R.size(), 0.0);
    }

    PairLaw pair_law_;
    WallLaw wall_law_;
    StepSettings settings_;
    std::shared_ptr<ThreadTeam> team_;  // the NLGS threads, made at the first step that needs them
    CellGrid grid_;
    std::vector<BodyMotion> old_;
    std::vector<Pose> predicted_;
    std::vector<Vec2> centre_;
    std::vector<double> bound_;
    ContactGroup<PairLaw> pairs_;
    ContactGroup<WallLaw> walls_;
    ContactGroup<PairLaw> images_;         // across a Lees–Edwards boundary (body j through its image above)
    std::vector<std::uint32_t> image_of_;  // the particle of each image in the detection
    typename ContactGroup<PairLaw>::Impulses previous_pairs_;  // the last step's impulses, for the warm start
    typename ContactGroup<WallLaw>::Impulses previous_walls_;
};

}  // namespace gouge
