// Compile-time checks of the concepts: what is a shape and what is a law.
#include <catch2/catch.hpp>

#include "gouge/law/coulomb.hpp"
#include "gouge/law/rolling_friction.hpp"
#include "gouge/law/rough_wall.hpp"
#include "gouge/shape/disk.hpp"

using namespace gouge;

namespace {
struct NotAShape {
    double area() const { return 1.0; }
};
struct NotALaw {
    static constexpr int dofs = 4;
};
}  // namespace

static_assert(Shape<Disk>);
static_assert(!Shape<NotAShape>);
static_assert(!Shape<int>);
static_assert(ContactLaw<Coulomb> && Coulomb::dofs == 2);
static_assert(ContactLaw<RollingFriction> && RollingFriction::dofs == 3);
static_assert(ContactLaw<RoughWall>);
static_assert(!ContactLaw<NotALaw>);
static_assert(!ContactLaw<Disk>);

TEST_CASE("Concepts accept the policies and refuse other types (checked at compile time)", "[static]") {
    SUCCEED("the static_asserts of this file compiled");
}
