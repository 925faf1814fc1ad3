#pragma once
// Lees–Edwards boundary conditions (Lees & Edwards, J. Phys. C 5, 1921, 1972):
// a cell periodic in x with period L and in y with period H, whose image
// rows slide. The image above the cell is the cell displaced by (s, H), s
// the accumulated shift (kept in [0, L)), moving at (V, Ḣ) relative to it:
// V = γ̇ H imposes the shear rate and Ḣ is the velocity of the height, a
// degree of freedom with a mass (the barostat) loaded by −σ_n L, so that σ_yy
// is held at σ_n through the cell's height (docs/method.md, "Lees–Edwards
// cell"). The height's velocity is body `body` of the system's BodyMotion
// (x velocity V imposed, y velocity Ḣ free), so that the contacts across the
// sliding boundary see it as a third body.
#include <cmath>
#include <cstdint>

#include "gouge/core/types.hpp"

namespace gouge {

/// The sliding periodic boundary of a Lees–Edwards cell.
struct LeesEdwards {
    double height = 1.0;        ///< H, the period in y
    double shift = 0.0;         ///< s ∈ [0, L): x offset of the image above
    double displacement = 0.0;  ///< the unwrapped Δx of the image above (γ = Δx / H)
    double load = 0.0;          ///< external force on the height, −σ_n L
    double shear_rate = 0.0;    ///< γ̇: the images' x velocity is V = γ̇ H, renewed as H changes
    std::uint32_t body = 0;     ///< the height's body in System::motion

    /// The minimum image of a separation vector in a cell of width L: first
    /// the nearest image row, then the nearest column.
    [[nodiscard]] Vec2 minimum_image(Vec2 d, double width) const {
        const double k = std::round(d.y() / height);
        d.x() -= k * shift;
        d.y() -= k * height;
        d.x() -= width * std::round(d.x() / width);
        return d;
    }
};

}  // namespace gouge
