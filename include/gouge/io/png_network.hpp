#pragma once
// The force-network picture (network_picture.hpp) as a PNG image, drawn with
// cairo (anti-aliased rasterisation and PNG encoding: a well-kept library
// does both better than code of ours would). Needs cairo at link time:
// find_package(PkgConfig) + pkg_check_modules(cairo IMPORTED_TARGET cairo).
#include <cairo.h>

#include <filesystem>
#include <memory>
#include <string>

#include "gouge/core/error.hpp"
#include "gouge/io/network_picture.hpp"

namespace gouge {

/// Draws on a cairo context whose user space is the cell (y up).
class CairoCanvas {
public:
    explicit CairoCanvas(cairo_t* cr) : cr_(cr) {}
    void circle(Vec2 c, double r, bool grey) {
        cairo_new_path(cr_);
        cairo_arc(cr_, c.x(), c.y(), r, 0.0, 2.0 * M_PI);
        outline(grey);
    }
    void polygon(const std::vector<Vec2>& pts, bool grey) {
        cairo_new_path(cr_);
        for (std::size_t k = 0; k < pts.size(); ++k)
            (k == 0 ? cairo_move_to : cairo_line_to)(cr_, pts[k].x(), pts[k].y());
        cairo_close_path(cr_);
        outline(grey);
    }
    void segment(Vec2 a, Vec2 b, double w) {
        cairo_new_path(cr_);
        cairo_move_to(cr_, a.x(), a.y());
        cairo_line_to(cr_, b.x(), b.y());
        cairo_set_source_rgb(cr_, 0.0, 0.0, 0.0);
        cairo_set_line_width(cr_, w);
        cairo_stroke(cr_);
    }

private:
    void outline(bool grey) {
        if (grey) {
            cairo_set_source_rgb(cr_, 0.85, 0.85, 0.85);
            cairo_fill_preserve(cr_);
        }
        cairo_set_source_rgb(cr_, 0.53, 0.53, 0.53);
        cairo_set_line_width(cr_, 0.03);
        cairo_stroke(cr_);
    }
    cairo_t* cr_;
};

/// Writes the network as a PNG of `pixels_per_unit` pixels per diameter
/// (atomically: a temporary file, then a rename). Throws gouge::Error.
inline void write_network_png(const NetworkPicture& pic, const std::filesystem::path& path,
                              double pixels_per_unit = 12.0) {
    const double h = pic.y1 - pic.y0;
    const int W = std::max(1, static_cast<int>(pic.width * pixels_per_unit + 0.5));
    const int H = std::max(1, static_cast<int>(h * pixels_per_unit + 0.5));
    require(W <= 32767 && H <= 32767, "network PNG: the picture would exceed 32767 pixels; lower the resolution");
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H), &cairo_surface_destroy);
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), &cairo_destroy);
    cairo_set_source_rgb(cr.get(), 1.0, 1.0, 1.0);
    cairo_paint(cr.get());
    cairo_translate(cr.get(), 0.0, H);
    cairo_scale(cr.get(), pixels_per_unit, -pixels_per_unit);
    cairo_translate(cr.get(), 0.0, -pic.y0);
    cairo_set_line_cap(cr.get(), CAIRO_LINE_CAP_ROUND);
    CairoCanvas canvas(cr.get());
    draw_network(pic, canvas);
    cairo_surface_flush(surface.get());
    const std::filesystem::path tmp = path.string() + ".tmp";
    const auto status = cairo_surface_write_to_png(surface.get(), tmp.c_str());
    require(status == CAIRO_STATUS_SUCCESS,
            "network PNG: cannot write " + path.string() + ": " + cairo_status_to_string(status));
    std::filesystem::rename(tmp, path);
}

}  // namespace gouge
