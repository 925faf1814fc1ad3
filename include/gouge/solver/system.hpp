#pragma once
// The bodies of a scene: particles of one shape type, then rigid walls.
// What the NLGS touches every iteration (velocities and inverse masses,
// BodyMotion) is kept apart from what it never touches (shapes, poses).
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "gouge/collide/wall.hpp"
#include "gouge/core/error.hpp"
#include "gouge/core/lees_edwards.hpp"
#include "gouge/core/periodic_box.hpp"
#include "gouge/shape/concepts.hpp"

namespace gouge {

/// Velocity and inverse mass of one body: the NLGS's working set (48 bytes).
/// The inverse mass is per direction so that a wall can be driven in x
/// (imposed velocity, 1/m_x = 0) and free in y (pressure controlled).
struct BodyMotion {
    double vx = 0.0, vy = 0.0, w = 0.0;       ///< velocity and angular velocity
    double inv_mass_x = 0.0, inv_mass_y = 0.0, inv_inertia = 0.0;    ///< inverse masses (x, y) and inverse inertia
};

/// Particles of shape S and horizontal walls, or particles in a Lees–Edwards
/// cell; body indices are particles 0..N−1 followed by the walls (or by the
/// Lees–Edwards cell's height).
template <Shape S>
struct System {
    PeriodicBox box;                 ///< periodicity in x
    Vec2 gravity{0.0, 0.0};          ///< acceleration of gravity
    std::vector<S> shape;            ///< particle shapes
    std::vector<Pose> pose;          ///< particle poses
    std::vector<double> mass;        ///< particle masses
    std::vector<HorizontalWall> wall;  ///< walls, bodies N..N+W−1
    std::vector<Vec2> wall_load;     ///< external force on each wall
    std::vector<BodyMotion> motion;  ///< all bodies: particles then walls
    std::optional<LeesEdwards> lees_edwards;  ///< periodic in y too, with sliding images

    /// Number of particles N.
    [[nodiscard]] std::size_t particle_count() const { return shape.size(); }
    /// Body index of wall k.
    [[nodiscard]] std::uint32_t wall_body(std::size_t k) const {
        return static_cast<std::uint32_t>(shape.size() + k);
    }
    /// Whether body b is a wall.
    [[nodiscard]] bool is_wall(std::uint32_t b) const { return b >= shape.size(); }

    /// The minimum image of a separation vector (periodic in x, and in y with
    /// the Lees–Edwards shift when the cell has one).
    [[nodiscard]] Vec2 minimum_image(const Vec2& d) const {
        return lees_edwards ? lees_edwards->minimum_image(d, box.width) : box.minimum_image(d);
    }

    /// Makes the cell periodic in y with period `height` and sliding images
    /// (core/lees_edwards.hpp) at the shear rate `shear_rate`: the height is a
    /// body of mass `mass_y` in y (infinite: a fixed height) loaded by `load`.
    /// After the particles.
    void add_lees_edwards(double height, double shear_rate, double mass_y, double load) {
        require(wall.empty() && !lees_edwards, "System: a Lees–Edwards cell has no walls and one height");
        require(height > 0.0 && mass_y > 0.0, "System: the Lees–Edwards height and its mass must be positive");
        LeesEdwards le;
        le.height = height;
        le.load = load;
        le.shear_rate = shear_rate;
        le.body = static_cast<std::uint32_t>(motion.size());
        lees_edwards = le;
        motion.push_back(BodyMotion{shear_rate * height, 0.0, 0.0, 0.0, 1.0 / mass_y, 0.0});
    }

    /// Adds a particle of density rho (before or after walls: walls keep their order).
    void add_particle(const S& s, const Pose& p, double rho = 1.0, Vec2 v = {0.0, 0.0}, double w = 0.0) {
        require(rho > 0.0 && std::isfinite(rho), "System: the density must be positive");
        require(!lees_edwards, "System: particles come before the Lees–Edwards height");
        const double m = rho * s.area();
        require(m > 0.0, "System: a particle must have a positive area");
        BodyMotion bm{v.x(), v.y(), w, 1.0 / m, 1.0 / m, 1.0 / (m * s.inertia_per_mass())};
        motion.insert(motion.begin() + static_cast<std::ptrdiff_t>(shape.size()), bm);
        shape.push_back(s);
        pose.push_back(p);
        mass.push_back(m);
    }

    /// Adds a wall moving at `velocity`; a finite `mass_y` makes its y motion
    /// free (loaded by `load`), an infinite one imposes it. Walls never rotate
    /// and their x velocity is always imposed.
    void add_wall(const HorizontalWall& w, Vec2 velocity = {0.0, 0.0},
                  double mass_y = std::numeric_limits<double>::infinity(), Vec2 load = {0.0, 0.0}) {
        require(mass_y > 0.0, "System: a wall's mass must be positive");
        wall.push_back(w);
        wall_load.push_back(load);
        motion.push_back(BodyMotion{velocity.x(), velocity.y(), 0.0, 0.0, 1.0 / mass_y, 0.0});
    }
};

}  // namespace gouge
