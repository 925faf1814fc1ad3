#pragma once
// VTK XML PolyData (.vtp) snapshots of a packing, and ParaView collection
// files (.pvd) that make a time series of them (VTK file formats, Kitware,
// "VTK XML Formats"): particles_NNNNNN.vtp holds the centres (vertices) with
// radius, number of sides (0: disk), rotation angle, velocity, angular
// velocity and whether the particle floats; contacts_NNNNNN.vtp holds one
// line per force-bearing pair (centre of i to the image of j nearest to it)
// with the normal and tangential force and the normal. Every file is written
// atomically, the .pvd rewritten after each snapshot, so an interrupted run
// leaves a readable series.
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gouge/analysis/contact_forces.hpp"
#include "gouge/analysis/coordination.hpp"
#include "gouge/io/atomic_file.hpp"
#include "gouge/shape/disk.hpp"
#include "gouge/shape/regular_polygon.hpp"
#include "gouge/solver/system.hpp"

namespace gouge {

namespace detail {
inline int shape_sides(const Disk&) { return 0; }
template <int N>
int shape_sides(const RegularPolygon<N>&) {
    return N;
}

inline std::string vtk_array(const char* type, const char* name, int components, const std::string& values) {
    return fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n{}</DataArray>\n",
                       type, name, components, values);
}
}  // namespace detail

/// Writes a numbered series of particle and contact snapshots into a directory.
class VtkSeries {
public:
    /// Snapshots go to `dir` (created), the collections to dir/particles.pvd and dir/contacts.pvd.
    explicit VtkSeries(std::filesystem::path dir) : dir_(std::move(dir)) { std::filesystem::create_directories(dir_); }

    /// Writes the snapshot at `time` (contacts of the last step, time step h).
    template <Shape S, ContactLaw P, ContactLaw W>
    void write(double time, const System<S>& sys, const ContactGroup<P>& pairs, const ContactGroup<W>& walls, double h) {
        const std::size_t n = sys.particle_count();
        const auto floating = floating_particles(n, force_bearing_pairs(pairs), walls);
        std::string pts, radius, sides, angle, vel, omega, flo, conn, offs;
        for (std::size_t i = 0; i < n; ++i) {
            const auto& p = sys.pose[i];
            const auto& m = sys.motion[i];
            pts += fmt::format("{:.9g} {:.9g} 0\n", p.x.x(), p.x.y());
            radius += fmt::format("{:.9g}\n", sys.shape[i].radius);
            sides += fmt::format("{}\n", detail::shape_sides(sys.shape[i]));
            angle += fmt::format("{:.9g}\n", p.theta);
            vel += fmt::format("{:.9g} {:.9g} 0\n", m.vx, m.vy);
            omega += fmt::format("{:.9g}\n", m.w);
            flo += floating[i] ? "1\n" : "0\n";
            conn += fmt::format("{}\n", i);
            offs += fmt::format("{}\n", i + 1);
        }
        std::string particles = header(n, n, 0);
        particles += "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
        particles += detail::vtk_array("Float64", "radius", 1, radius);
        particles += detail::vtk_array("Int32", "sides", 1, sides);
        particles += detail::vtk_array("Float64", "angle", 1, angle);
        particles += detail::vtk_array("Float64", "velocity", 3, vel);
        particles += detail::vtk_array("Float64", "angular_velocity", 1, omega);
        particles += detail::vtk_array("UInt8", "floating", 1, flo);
        particles += "</PointData>\n<Points>\n" + detail::vtk_array("Float64", "Points", 3, pts) + "</Points>\n";
        particles += "<Verts>\n" + detail::vtk_array("Int64", "connectivity", 1, conn) +
                     detail::vtk_array("Int64", "offsets", 1, offs) + "</Verts>\n" + footer();

        const auto forces = pair_forces(pairs, h);
        std::string cpts, fn, ft, normal, cconn, coffs;
        std::size_t k = 0;
        for (const auto& f : forces) {
            const Vec2 a = sys.pose[f.i].x;
            const Vec2 b = a - sys.box.minimum_image(a - sys.pose[f.j].x);
            cpts += fmt::format("{:.9g} {:.9g} 0\n{:.9g} {:.9g} 0\n", a.x(), a.y(), b.x(), b.y());
            fn += fmt::format("{:.9g}\n", f.fn);
            ft += fmt::format("{:.9g}\n", f.ft);
            normal += fmt::format("{:.9g} {:.9g} 0\n", f.normal.x(), f.normal.y());
            cconn += fmt::format("{} {}\n", 2 * k, 2 * k + 1);
            coffs += fmt::format("{}\n", 2 * k + 2);
            ++k;
        }
        std::string contacts = header(2 * k, 0, k);
        contacts += "<CellData Scalars=\"normal_force\">\n" + detail::vtk_array("Float64", "normal_force", 1, fn) +
                    detail::vtk_array("Float64", "tangential_force", 1, ft) +
                    detail::vtk_array("Float64", "normal", 3, normal) + "</CellData>\n";
        contacts += "<Points>\n" + detail::vtk_array("Float64", "Points", 3, cpts) + "</Points>\n";
        contacts += "<Lines>\n" + detail::vtk_array("Int64", "connectivity", 1, cconn) +
                    detail::vtk_array("Int64", "offsets", 1, coffs) + "</Lines>\n" + footer();

        const std::string pname = fmt::format("particles_{:06d}.vtp", frames_.size());
        const std::string cname = fmt::format("contacts_{:06d}.vtp", frames_.size());
        write_file_atomically(dir_ / pname, particles);
        write_file_atomically(dir_ / cname, contacts);
        frames_.push_back(time);
        write_collection("particles");
        write_collection("contacts");
    }

    /// The times of the snapshots written so far (for a checkpoint).
    [[nodiscard]] const std::vector<double>& times() const { return frames_; }
    /// Continues a series whose first snapshots (at `times`) are on disk.
    void restore(std::vector<double> times) {
        frames_ = std::move(times);
        if (!frames_.empty()) {
            write_collection("particles");
            write_collection("contacts");
        }
    }
    /// Snapshots written so far.
    [[nodiscard]] std::size_t frames() const { return frames_.size(); }

private:
    static std::string header(std::size_t points, std::size_t verts, std::size_t lines) {
        return fmt::format(
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
            "header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
            "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
            points, verts, lines);
    }
    static std::string footer() { return "</Piece>\n</PolyData>\n</VTKFile>\n"; }
    void write_collection(const char* stem) const {
        std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
        for (std::size_t k = 0; k < frames_.size(); ++k)
            s += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}_{:06d}.vtp\"/>\n", frames_[k], stem, k);
        s += "</Collection>\n</VTKFile>\n";
        write_file_atomically(dir_ / (std::string(stem) + ".pvd"), s);
    }
    std::filesystem::path dir_;
    std::vector<double> frames_;
};

}  // namespace gouge
