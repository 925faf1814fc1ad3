// Python bindings of gouge (pybind11): the study's shear cells, their
// settings, stepping in chunks or with an observer, checkpoints, the state as
// NumPy arrays and the analysis of a state. The typed combinations of shape
// and law are chosen at run time, as gouge-shear chooses them: disks with
// Coulomb friction (mu_r = 0) or rolling friction (mu_r > 0), regular
// polygons with Coulomb friction. docs/python.md shows the use.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <fmt/format.h>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gouge/gouge.hpp>
#include <gouge/io/binary_archive.hpp>

#include "common/polygon_sides.hpp"

namespace py = pybind11;

#define GOUGE_STRINGIFY_(...) #__VA_ARGS__
#define GOUGE_STRINGIFY(...) GOUGE_STRINGIFY_(__VA_ARGS__)

namespace {

constexpr std::uint64_t python_checkpoint_magic = 0x31505948454b4347ull;  // "GCKEHYP1"
constexpr std::uint32_t python_checkpoint_version = 1;

/// The cell's contacts as arrays (one row per contact point).
struct ContactArrays {
    std::vector<std::uint32_t> i, j;
    std::vector<double> point, normal, force, branch, gap;  // (n, 2) row-major, gap (n)
    std::vector<double> moment;                             // rolling couple (0 without rolling friction)
    std::vector<std::uint8_t> wall;                         // 1: a particle–wall contact
};

template <class Group, class System>
void append_contacts(const Group& g, const System& sys, double h, bool wall, ContactArrays& out) {
    for (std::size_t c = 0; c < g.size(); ++c) {
        const auto& r = g.rows[c];
        out.i.push_back(r.i);
        out.j.push_back(r.j);
        const gouge::Vec2 point = sys.pose[r.i].x + gouge::lever_i(r), f = gouge::contact_force(r, h);
        out.point.insert(out.point.end(), {point.x(), point.y()});
        out.normal.insert(out.normal.end(), {r.nx, r.ny});
        out.force.insert(out.force.end(), {f.x(), f.y()});
        out.branch.insert(out.branch.end(), {g.branch[c].x(), g.branch[c].y()});
        out.gap.push_back(g.gap[c]);
        out.moment.push_back(Group::dofs == 3 ? r.R[Group::dofs - 1] / h : 0.0);
        out.wall.push_back(wall ? 1 : 0);
    }
}

template <class T>
py::array_t<T> to_array(std::vector<T> v, std::vector<py::ssize_t> shape) {
    auto* owned = new std::vector<T>(std::move(v));
    py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>(shape, owned->data(), free_when_done);
}

/// A shear cell of any shape and law.
class AnyCell {
public:
    virtual ~AnyCell() = default;
    virtual int compact() = 0;
    virtual void start_shear() = 0;
    virtual void set_conjugate_gradient(bool on) = 0;
    virtual py::dict step(long steps) = 0;
    virtual long shear_to(double strain, const py::object& observer, long every, py::object self) = 0;
    [[nodiscard]] virtual double strain() const = 0;
    [[nodiscard]] virtual double time() const = 0;
    [[nodiscard]] virtual double dt() const = 0;
    [[nodiscard]] virtual double width() const = 0;
    [[nodiscard]] virtual double thickness() const = 0;
    [[nodiscard]] virtual double lees_edwards_shift() const = 0;
    [[nodiscard]] virtual double solid_fraction() const = 0;
    [[nodiscard]] virtual double shear_rate() const = 0;
    [[nodiscard]] virtual double mean_diameter() const = 0;
    [[nodiscard]] virtual double overlap_per_step() const = 0;
    [[nodiscard]] virtual std::size_t particles() const = 0;
    [[nodiscard]] virtual bool shearing() const = 0;
    [[nodiscard]] virtual std::string shape() const = 0;
    [[nodiscard]] virtual std::string state_hash() const = 0;
    [[nodiscard]] virtual const gouge::ShearCellSettings& settings() const = 0;
    [[nodiscard]] virtual py::array positions(py::object self) const = 0;
    [[nodiscard]] virtual py::array orientations(py::object self) const = 0;
    [[nodiscard]] virtual py::array velocities(py::object self) const = 0;
    [[nodiscard]] virtual py::array diameters() const = 0;
    [[nodiscard]] virtual py::dict contacts() const = 0;
    [[nodiscard]] virtual py::dict measure() const = 0;
    [[nodiscard]] virtual py::dict anisotropy() const = 0;
    [[nodiscard]] virtual py::array normal_forces() const = 0;
    virtual void save_checkpoint(const std::string& path) const = 0;
    virtual void load_checkpoint(const std::string& path) = 0;
};

template <class S, class L>
class TypedCell final : public AnyCell {
public:
    TypedCell(const gouge::ShearCellSettings& s, L law, std::string shape, std::string identity)
        : cell_(s, law), shape_(std::move(shape)), identity_(std::move(identity)) {}

    int compact() override {
        bool interrupted = false;
        int steps = 0;
        {
            py::gil_scoped_release unlocked;
            steps = cell_.compact({}, [&] {  // Ctrl-C stops a long preparation at the next step
                py::gil_scoped_acquire locked;  // microseconds, against a compaction step's milliseconds
                interrupted = PyErr_CheckSignals() != 0;
                return !interrupted;
            });
        }
        if (interrupted) throw py::error_already_set();
        return steps;
    }
    void start_shear() override { cell_.start_shear(); }
    py::dict step(long steps) override {
        require_shearing("step");
        gouge::require(steps >= 1, "step: the number of steps must be at least 1");
        gouge::CellSample c;
        long iterations = 0;
        double updates = 0.0;
        for (long k = 0; k < steps; ++k) {
            c = cell_.step();
            iterations += c.report.solve.iterations;
            updates += static_cast<double>(c.report.solve.updates);
            if (k % 64 == 63 && PyErr_CheckSignals() != 0) throw py::error_already_set();
        }
        py::dict d;
        d["strain"] = c.strain;
        d["time"] = c.time;
        d["thickness"] = c.thickness;
        d["iterations"] = c.report.solve.iterations;
        d["iterations_per_step"] = static_cast<double>(iterations) / static_cast<double>(steps);
        d["updates_per_step"] = updates / static_cast<double>(steps);  // local solves (skipped contacts not counted)
        d["converged"] = c.report.solve.converged;
        d["max_overlap"] = c.report.max_overlap;
        d["natural_map_error"] = c.report.natural_map_error;
        return d;
    }
    long shear_to(double strain, const py::object& observer, long every, py::object self) override {
        require_shearing("shear_to");
        gouge::require(every >= 1, "shear_to: every must be at least 1");
        long steps = 0;
        bool go_on = true;
        auto call_observer = [&](const gouge::CellSample&, const auto&) {
            ++steps;
            if (!observer.is_none() && steps % every == 0) {
                const py::object r = observer(self);
                go_on = !(py::isinstance<py::bool_>(r) && !r.cast<bool>());  // only False stops (None goes on)
            }
            if (steps % 64 == 0 && PyErr_CheckSignals() != 0) throw py::error_already_set();
        };
        return cell_.shear_to(strain, [&] { return go_on; }, call_observer);
    }
    double strain() const override { return cell_.strain(); }
    double time() const override { return cell_.time(); }
    double dt() const override { return cell_.dt(); }
    double width() const override { return cell_.width(); }
    double thickness() const override { return cell_.thickness(); }
    double lees_edwards_shift() const override {
        const auto& le = cell_.system().lees_edwards;
        return le ? le->shift : 0.0;
    }
    double solid_fraction() const override { return cell_.solid_fraction(); }
    double shear_rate() const override { return cell_.shear_rate(); }
    double mean_diameter() const override { return cell_.mean_diameter(); }
    double overlap_per_step() const override { return cell_.overlap_per_step(); }
    std::size_t particles() const override { return cell_.system().particle_count(); }
    bool shearing() const override { return cell_.shearing(); }
    std::string shape() const override { return shape_; }
    std::string state_hash() const override { return fmt::format("{:016x}", gouge::state_hash(cell_.system())); }
    const gouge::ShearCellSettings& settings() const override { return cell_.settings(); }

    // Views into the cell's own arrays (no copy; read-only; they keep the cell alive).
    py::array positions(py::object self) const override {
        const auto& p = cell_.system().pose;
        return readonly(py::array_t<double>({static_cast<py::ssize_t>(p.size()), py::ssize_t{2}},
                                            {static_cast<py::ssize_t>(sizeof(gouge::Pose)), py::ssize_t{sizeof(double)}},
                                            p.data()->x.data(), self));
    }
    py::array orientations(py::object self) const override {
        const auto& p = cell_.system().pose;
        return readonly(py::array_t<double>({static_cast<py::ssize_t>(p.size())},
                                            {static_cast<py::ssize_t>(sizeof(gouge::Pose))}, &p.data()->theta, self));
    }
    py::array velocities(py::object self) const override {
        const auto& m = cell_.system().motion;
        const auto n = static_cast<py::ssize_t>(cell_.system().particle_count());
        return readonly(py::array_t<double>({n, py::ssize_t{3}},
                                            {static_cast<py::ssize_t>(sizeof(gouge::BodyMotion)), py::ssize_t{sizeof(double)}},
                                            &m.data()->vx, self));
    }
    py::array diameters() const override {
        std::vector<double> d;
        for (const auto& s : cell_.system().shape) d.push_back(2.0 * s.bounding_radius());
        return to_array(std::move(d), {static_cast<py::ssize_t>(cell_.system().particle_count())});
    }
    py::dict contacts() const override {
        require_shearing("contacts");
        ContactArrays a;
        const auto& st = cell_.stepper();
        append_contacts(st.pair_contacts(), cell_.system(), cell_.dt(), false, a);
        append_contacts(st.wall_contacts(), cell_.system(), cell_.dt(), true, a);
        const auto n = static_cast<py::ssize_t>(a.i.size());
        py::dict d;
        d["i"] = to_array(std::move(a.i), {n});
        d["j"] = to_array(std::move(a.j), {n});
        d["point"] = to_array(std::move(a.point), {n, 2});
        d["normal"] = to_array(std::move(a.normal), {n, 2});
        d["force"] = to_array(std::move(a.force), {n, 2});
        d["branch"] = to_array(std::move(a.branch), {n, 2});
        d["gap"] = to_array(std::move(a.gap), {n});
        d["moment"] = to_array(std::move(a.moment), {n});
        d["wall"] = to_array(std::move(a.wall), {n});
        return d;
    }
    py::dict measure() const override {
        require_shearing("measure");
        const gouge::CellMeasures m = gouge::measure(cell_);
        py::dict d;
        d["stress"] = to_array(std::vector<double>{m.stress.xx, m.stress.xy, m.stress.yx, m.stress.yy}, {2, 2});
        d["p"] = m.inv.p;
        d["q"] = m.inv.q;
        d["q_over_p"] = m.inv.q_over_p;
        d["solid_fraction"] = m.solid_fraction;
        d["coordination"] = m.z.z;
        d["coordination_backbone"] = m.z.z_backbone;
        d["floating_fraction"] = m.z.floating_fraction;
        d["wall_sigma_xy"] = m.wall_sxy;
        d["wall_sigma_yy"] = m.wall_syy;
        d["inertial_number"] = m.inertial_number;
        return d;
    }
    py::dict anisotropy() const override {
        require_shearing("anisotropy");
        const auto a = gouge::anisotropy_from_tensors(gouge::pair_forces(cell_.stepper().pair_contacts(), cell_.dt()));
        py::dict d;
        d["a_c"] = a.a_c, d["a_n"] = a.a_n, d["a_t"] = a.a_t;
        d["theta_c"] = a.theta_c, d["theta_n"] = a.theta_n, d["theta_t"] = a.theta_t;
        d["harmonic_q_over_p"] = a.harmonic_q_over_p();
        d["contacts"] = a.contacts;
        py::dict exact;
        exact["a_c"] = a.exact.a_c, exact["a_n"] = a.exact.a_n, exact["a_t"] = a.exact.a_t;
        exact["harmonic_q_over_p"] = a.exact.harmonic_q_over_p();
        d["exact"] = exact;
        return d;
    }
    py::array normal_forces() const override {
        require_shearing("normal_forces");
        std::vector<double> f;
        for (const auto& pf : gouge::pair_forces(cell_.stepper().pair_contacts(), cell_.dt())) f.push_back(pf.fn);
        const auto n = static_cast<py::ssize_t>(f.size());
        return to_array(std::move(f), {n});
    }
    void set_conjugate_gradient(bool on) override { cell_.set_conjugate_gradient(on); }
    void save_checkpoint(const std::string& path) const override {
        require_shearing("save_checkpoint");
        gouge::ArchiveWriter w;
        w.put(identity_);
        gouge::save_checkpoint(w, cell_);
        w.save(path, python_checkpoint_magic, python_checkpoint_version);
    }
    void load_checkpoint(const std::string& path) override {
        gouge::ArchiveReader r(path, python_checkpoint_magic, python_checkpoint_version);
        std::string identity;
        r.get(identity);
        gouge::require(identity == identity_,
                       fmt::format("{}: a checkpoint of a cell of {}, not of {}", path, identity, identity_));
        gouge::load_checkpoint(r, cell_);
    }

private:
    void require_shearing(const char* what) const {
        gouge::require(cell_.shearing(), fmt::format("{}: call start_shear() first", what));
    }
    static py::array readonly(py::array a) {
        a.attr("setflags")(py::arg("write") = false);
        return a;
    }
    gouge::ShearCell<S, L> cell_;
    std::string shape_;
    std::string identity_;  ///< shape, law and coefficients, checked when a checkpoint is loaded
};

template <int... N>
std::unique_ptr<AnyCell> make_polygon(const gouge::ShearCellSettings& s, int sides, double mu_s,
                                      std::integer_sequence<int, N...>) {
    std::unique_ptr<AnyCell> out;
    ((sides == N ? (out = std::make_unique<TypedCell<gouge::RegularPolygon<N>, gouge::Coulomb>>(
                        s, gouge::Coulomb(mu_s), fmt::format("polygon{}", N),
                        fmt::format("polygon{} Coulomb mu_s={}", N, mu_s)),
                    true)
                 : false) ||
     ...);
    return out;
}

using PolygonSides = std::integer_sequence<int, GOUGE_POLYGON_SIDES>;  // the programs' list

std::unique_ptr<AnyCell> make_cell(const gouge::ShearCellSettings& s, const std::string& shape, int sides, double mu_s,
                                   double mu_r) {
    s.validate();
    if (shape == "disk") {
        gouge::require(sides == 0, "ShearCell: sides is for shape='polygon'");
        if (mu_r > 0.0)
            return std::make_unique<TypedCell<gouge::Disk, gouge::RollingFriction>>(
                s, gouge::RollingFriction(mu_s, mu_r), "disk", fmt::format("disk RollingFriction mu_s={} mu_r={}", mu_s, mu_r));
        gouge::require(mu_r == 0.0, "ShearCell: mu_r must be >= 0");
        return std::make_unique<TypedCell<gouge::Disk, gouge::Coulomb>>(s, gouge::Coulomb(mu_s), "disk",
                                                                         fmt::format("disk Coulomb mu_s={}", mu_s));
    }
    if (shape == "polygon") {
        gouge::require(mu_r == 0.0, "ShearCell: polygons take no rolling friction (mu_r = 0)");
        auto cell = make_polygon(s, sides, mu_s, PolygonSides{});
        gouge::require(cell != nullptr,
                       fmt::format("ShearCell: sides must be one of {} (got {})", GOUGE_STRINGIFY(GOUGE_POLYGON_SIDES), sides));
        return cell;
    }
    throw gouge::Error(fmt::format("ShearCell: shape must be 'disk' or 'polygon' (got '{}')", shape));
}

}  // namespace

PYBIND11_MODULE(gouge, m) {
    m.doc() = "gouge: 2D granular media by the contact dynamics method (the study's shear cells from Python)";
    m.attr("__version__") = gouge::version_string;
    py::register_exception<gouge::Error>(m, "Error", PyExc_ValueError);

    py::class_<gouge::ShearCellSettings> settings(m, "ShearCellSettings",
                                                  "Settings of a shear cell (lengths in d, stresses in sigma_n)");
    settings.def(py::init<>())
        .def_readwrite("particles", &gouge::ShearCellSettings::particles)
        .def_readwrite("d_min", &gouge::ShearCellSettings::d_min)
        .def_readwrite("d_max", &gouge::ShearCellSettings::d_max)
        .def_readwrite("width", &gouge::ShearCellSettings::width)
        .def_readwrite("pressure", &gouge::ShearCellSettings::pressure)
        .def_readwrite("density", &gouge::ShearCellSettings::density)
        .def_readwrite("inertial_number", &gouge::ShearCellSettings::inertial_number)
        .def_readwrite("strain", &gouge::ShearCellSettings::strain)
        .def_readwrite("strain_per_step", &gouge::ShearCellSettings::strain_per_step)
        .def_readwrite("dt", &gouge::ShearCellSettings::dt)
        .def_readwrite("theta", &gouge::ShearCellSettings::theta)
        .def_readwrite("overlap_correction", &gouge::ShearCellSettings::overlap_correction)
        .def_readwrite("alert", &gouge::ShearCellSettings::alert)
        .def_readwrite("alert_sweep", &gouge::ShearCellSettings::alert_sweep)
        .def_readwrite("redetect", &gouge::ShearCellSettings::redetect)
        .def_readwrite("tolerance", &gouge::ShearCellSettings::tolerance)
        .def_readwrite("max_iterations", &gouge::ShearCellSettings::max_iterations)
        .def_readwrite("conjugate_gradient", &gouge::ShearCellSettings::conjugate_gradient)
        .def_readwrite("relaxation", &gouge::ShearCellSettings::relaxation)
        .def_readwrite("skip_open", &gouge::ShearCellSettings::skip_open)
        .def_readwrite("check_every", &gouge::ShearCellSettings::check_every)
        .def_readwrite("overlap_per_step", &gouge::ShearCellSettings::overlap_per_step)
        .def_readwrite("wall_mass", &gouge::ShearCellSettings::wall_mass)
        .def_readwrite("loose_fraction", &gouge::ShearCellSettings::loose_fraction)
        .def_readwrite("compaction_max_steps", &gouge::ShearCellSettings::compaction_max_steps)
        .def_readwrite("compaction_tolerance", &gouge::ShearCellSettings::compaction_tolerance)
        .def_readwrite("seed", &gouge::ShearCellSettings::seed)
        .def_readwrite("threads", &gouge::ShearCellSettings::threads)
        .def_readwrite("max_strips", &gouge::ShearCellSettings::max_strips)
        .def_readwrite("lees_edwards", &gouge::ShearCellSettings::lees_edwards)
        .def("validate", &gouge::ShearCellSettings::validate, "raises gouge.Error naming the first invalid setting");

    py::class_<AnyCell>(m, "ShearCell",
                        "The study's shear cell (rough walls, or Lees-Edwards with settings.lees_edwards) of disks "
                        "(Coulomb, or rolling friction with mu_r > 0) or regular polygons (Coulomb)")
        .def(py::init(&make_cell), py::arg("settings"), py::arg("shape") = "disk", py::arg("sides") = 0,
             py::arg("mu_s") = 0.4, py::arg("mu_r") = 0.0)
        .def("compact", &AnyCell::compact, "compacts the loose packing under sigma_n; returns the steps")
        .def("start_shear", &AnyCell::start_shear, "starts the shear (after compact)")
        .def("step", &AnyCell::step, py::arg("steps") = 1, "makes `steps` shear steps; returns the last one's report")
        .def(
            "shear_to",
            [](py::object self, double strain, py::object observer, long every) {
                return self.cast<AnyCell&>().shear_to(strain, observer, every, self);
            },
            py::arg("strain"), py::arg("observer") = py::none(), py::arg("every") = 1,
            "shears to `strain`, calling observer(cell) every `every` steps (it returns False to stop; None or "
            "anything else goes on); returns the steps")
        .def_property_readonly("strain", &AnyCell::strain)
        .def_property_readonly("time", &AnyCell::time)
        .def_property_readonly("dt", &AnyCell::dt)
        .def_property_readonly("width", &AnyCell::width)
        .def_property_readonly("thickness", &AnyCell::thickness)
        .def_property_readonly("lees_edwards_shift", &AnyCell::lees_edwards_shift,
                               "x offset in [0, width) of the images above a Lees-Edwards cell (0 in the wall cell)")
        .def_property_readonly("solid_fraction", &AnyCell::solid_fraction)
        .def_property_readonly("shear_rate", &AnyCell::shear_rate)
        .def_property_readonly("mean_diameter", &AnyCell::mean_diameter)
        .def_property_readonly("overlap_per_step", &AnyCell::overlap_per_step,
                               "the shear's epsilon of the test per contact: the setting, or the shape's default "
                               "(5e-4 for polygons, 0 for disks) when it is None")
        .def_property_readonly("particles", &AnyCell::particles)
        .def_property_readonly("shearing", &AnyCell::shearing)
        .def_property_readonly("shape", &AnyCell::shape)
        .def_property_readonly("settings", &AnyCell::settings, py::return_value_policy::copy,
                               "a copy of the settings (fixed when the cell was made)")
        .def("state_hash", &AnyCell::state_hash, "the trajectory's hash, as gouge-shear's summary.json state_hash")
        .def_property_readonly(
            "positions", [](py::object self) { return self.cast<const AnyCell&>().positions(self); },
            "(N, 2) centres, a read-only view of the cell's state")
        .def_property_readonly(
            "orientations", [](py::object self) { return self.cast<const AnyCell&>().orientations(self); },
            "(N,) rotation angles (rad), a read-only view")
        .def_property_readonly(
            "velocities", [](py::object self) { return self.cast<const AnyCell&>().velocities(self); },
            "(N, 3) v_x, v_y, omega, a read-only view")
        .def_property_readonly("diameters", &AnyCell::diameters, "(N,) diameters (circumscribed, for polygons)")
        .def("contacts", &AnyCell::contacts,
             "the last step's contact points: i, j, point (the centre of i after the step plus the lever found at "
             "detection, in the predicted configuration), normal, force (on i), branch, gap, moment, wall")
        .def("measure", &AnyCell::measure, "stress (Love-Weber), p, q, q/p, nu, z, wall tractions, I")
        .def("anisotropy", &AnyCell::anisotropy, "the study's Fourier anisotropies a_c, a_n, a_t (and 'exact')")
        .def("normal_forces", &AnyCell::normal_forces, "normal force of each force-bearing pair")
        .def("set_conjugate_gradient", &AnyCell::set_conjugate_gradient, py::arg("on"),
             "NNCG acceleration of the shear's NLGS on or off (after start_shear; the compaction is unchanged)")
        .def("save_checkpoint", &AnyCell::save_checkpoint, py::arg("path"))
        .def("load_checkpoint", &AnyCell::load_checkpoint, py::arg("path"));

    py::class_<gouge::ForcePdf>(m, "ForcePdf",
                                "The PDF of normal forces normalised by their mean, pooled over states, and the "
                                "study's fits: P ~ (f/<f>)^-alpha below the mean, exp(-beta f/<f>) above")
        .def(py::init<>())
        .def(
            "add_forces",
            [](gouge::ForcePdf& pdf, const std::vector<double>& fn) {
                std::vector<gouge::PairForce> forces(fn.size());
                double sum = 0.0;
                for (std::size_t k = 0; k < fn.size(); ++k) sum += (forces[k].fn = fn[k]);
                gouge::require(!fn.empty() && sum > 0.0, "ForcePdf.add_forces: need positive normal forces");
                pdf.add(forces);  // each over their mean
            },
            py::arg("normal_forces"), "adds one state's normal forces (e.g. cell.normal_forces()), each over their mean")
        .def("__len__", &gouge::ForcePdf::size)
        .def(
            "density",
            [](const gouge::ForcePdf& pdf, const std::vector<double>& edges) {
                std::vector<double> d;
                for (const auto& c : pdf.density(edges)) d.push_back(c.density);
                const auto n = static_cast<py::ssize_t>(d.size());
                return to_array(std::move(d), {n});
            },
            py::arg("edges"), "the density in the classes between consecutive edges (f/<f>)")
        .def(
            "fit",
            [](const gouge::ForcePdf& pdf, int batches) {
                const auto f = pdf.fit_with_errors({}, batches);
                py::dict d;
                d["alpha"] = f.alpha, d["beta"] = f.beta, d["alpha_sem"] = f.alpha_sem, d["beta_sem"] = f.beta_sem;
                d["batches"] = f.batches;
                return d;
            },
            py::arg("batches") = 8, "alpha and beta, with standard errors by batch means over `batches` parts");

    m.def(
        "block_average",
        [](std::vector<double> x) {
            const auto b = gouge::block_average(std::move(x));
            py::dict d;
            d["mean"] = b.mean, d["sem"] = b.sem, d["std"] = b.std, d["sem_error"] = b.sem_error;
            d["inefficiency"] = b.inefficiency, d["block"] = b.block, d["samples"] = b.samples, d["plateau"] = b.plateau;
            return d;
        },
        py::arg("series"), "mean and standard error of a correlated series (Flyvbjerg & Petersen 1989)");
}
