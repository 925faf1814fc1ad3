// Uses the installed headers: one disk falls on a floor and comes to rest.
#include <cstdio>
#include <gouge/gouge.hpp>

int main() {
    gouge::System<gouge::Disk> sys;
    sys.add_particle(gouge::Disk{0.5}, gouge::Pose{{0.0, 0.6}, 0.0});
    sys.add_wall(gouge::HorizontalWall{0.0, 1.0, 0.0});
    sys.gravity = {0.0, -1.0};
    gouge::StepSettings st;
    st.dt = 1e-2;
    st.alert = 0.2;
    gouge::MoreauJean<gouge::Disk, gouge::Coulomb, gouge::RoughWall> stepper(gouge::Coulomb(0.4), gouge::RoughWall{},
                                                                           st);
    for (int k = 0; k < 200; ++k) stepper.step(sys);
    const double y = sys.pose[0].x.y();
    std::printf("gouge %s: disk at rest at y = %.6f (expected 0.5)\n", gouge::version_string, y);
    return (std::abs(y - 0.5) < 1e-3 && std::abs(sys.motion[0].vy) < 1e-9) ? 0 : 1;
}
