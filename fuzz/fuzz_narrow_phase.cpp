// libFuzzer target: the narrow phase on poses and sizes taken from the fuzz
// input, degenerate ones included (coincident centres, tiny and huge sizes,
// touching and deeply overlapping pairs). Every contact frame must be finite,
// its normal a unit vector, and the number of frames at most three for a pair
// (ContactManifold::capacity: a separated polygon pair whose nearest features are
// corners, docs/method.md) and at most two against a wall.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "gouge/collide/disk_disk.hpp"
#include "gouge/collide/polygon_polygon.hpp"
#include "gouge/collide/wall.hpp"

namespace {

struct Bytes {
    const std::uint8_t* p;
    std::size_t n;
    double number(double lo, double hi) {  // a value in [lo, hi] from 2 bytes (or lo when they run out)
        std::uint16_t v = 0;
        if (n >= 2) {
            std::memcpy(&v, p, 2);
            p += 2, n -= 2;
        }
        return lo + (hi - lo) * v / 65535.0;
    }
};

void check(const gouge::ContactManifold& fp, int most) {
    if (fp.count < 0 || fp.count > most) __builtin_trap();
    for (int k = 0; k < fp.count; ++k) {
        const auto& f = fp.point[k];
        const double v[] = {f.normal.x(), f.normal.y(), f.lever_i.x(), f.lever_i.y(), f.lever_j.x(),
                            f.lever_j.y(), f.branch.x(), f.branch.y(), f.gap, f.rolling_arm};
        for (double x : v)
            if (!std::isfinite(x)) __builtin_trap();
        if (std::abs(f.normal.norm() - 1.0) > 1e-9) __builtin_trap();
    }
}

template <class A, class B>
void pair(Bytes& b, const A& a, const B& c) {
    const double scale = b.number(0.0, 1.0) < 0.5 ? 1e-3 : 1.0;
    const gouge::Pose pa{{0.0, 0.0}, b.number(-10.0, 10.0)};
    gouge::Pose pb{{scale * b.number(-3.0, 3.0), scale * b.number(-3.0, 3.0)}, b.number(-10.0, 10.0)};
    if (b.number(0.0, 1.0) < 0.1) pb.x = pa.x;  // coincident centres
    gouge::ContactManifold fp;
    collide(a, pa, c, pb, b.number(0.0, 0.5), fp);
    check(fp, gouge::ContactManifold::capacity);
    gouge::ContactManifold fw;
    collide(a, pa, gouge::HorizontalWall{b.number(-3.0, 3.0), b.number(0.0, 1.0) < 0.5 ? 1.0 : -1.0, 0.0},
            b.number(0.0, 0.5), fw);
    check(fw, 2);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes b{data, size};
    const double ra = b.number(1e-6, 3.0), rb = b.number(1e-6, 3.0);
    switch (static_cast<int>(b.number(0.0, 5.999))) {
        case 0: pair(b, gouge::Disk{ra}, gouge::Disk{rb}); break;
        case 1: pair(b, gouge::RegularPolygon<3>{ra}, gouge::RegularPolygon<3>{rb}); break;
        case 2: pair(b, gouge::RegularPolygon<4>{ra}, gouge::RegularPolygon<8>{rb}); break;
        case 3: pair(b, gouge::RegularPolygon<6>{ra}, gouge::RegularPolygon<6>{rb}); break;
        case 4: pair(b, gouge::RegularPolygon<60>{ra}, gouge::RegularPolygon<3>{rb}); break;
        default: pair(b, gouge::RegularPolygon<20>{ra}, gouge::RegularPolygon<20>{rb}); break;
    }
    return 0;
}
