#pragma once
// The force-network picture (network_picture.hpp) as SVG text.
#include <string>

#include <fmt/format.h>

#include "gouge/io/network_picture.hpp"

namespace gouge {

/// Collects SVG elements; y points up (the group flips it).
class SvgCanvas {
public:
    void circle(Vec2 c, double r, bool grey) {
        body_ += fmt::format("<circle cx=\"{:.5g}\" cy=\"{:.5g}\" r=\"{:.5g}\" fill=\"{}\" stroke=\"#888\" stroke-width=\"0.03\"/>\n",
                             c.x(), c.y(), r, grey ? "#d9d9d9" : "none");
    }
    void polygon(const std::vector<Vec2>& pts, bool grey) {
        std::string p;
        for (const auto& v : pts) p += fmt::format("{:.5g},{:.5g} ", v.x(), v.y());
        body_ += fmt::format("<polygon points=\"{}\" fill=\"{}\" stroke=\"#888\" stroke-width=\"0.03\"/>\n", p,
                             grey ? "#d9d9d9" : "none");
    }
    void segment(Vec2 a, Vec2 b, double w) {
        body_ += fmt::format("<line x1=\"{:.5g}\" y1=\"{:.5g}\" x2=\"{:.5g}\" y2=\"{:.5g}\" stroke-width=\"{:.4g}\"/>\n",
                             a.x(), a.y(), b.x(), b.y(), w);
    }
    [[nodiscard]] const std::string& body() const { return body_; }

private:
    std::string body_;
};

/// SVG text of the network.
inline std::string network_svg(const NetworkPicture& pic, double pixels_per_unit = 12.0) {
    const double L = pic.width, h = pic.y1 - pic.y0;
    SvgCanvas canvas;
    draw_network(pic, canvas);
    return fmt::format(
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.6g} {:.6g}\">\n"
               "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
               "<g transform=\"translate(0,{:.6g}) scale(1,-1) translate(0,{:.6g})\" stroke=\"black\" "
               "stroke-linecap=\"round\">\n",
               L * pixels_per_unit, h * pixels_per_unit, L, h, h, -pic.y0) +
           canvas.body() + "</g>\n</svg>\n";
}

}  // namespace gouge
