// tribosph._core: the engine for Python (python/tribosph, docs/python.md). One process, one
// rank, run.threads OpenMP threads. A Simulation here is the one `tribosph run` steps: the same
// configuration loading (CONFIG and --set overrides), the same step, observables (13)-(15) and
// energy ledger, so its time series is the CLI's bit for bit at the same thread count.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/energy_ledger.hpp"
#include "app/commands.hpp"
#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "config/config_writer.hpp"
#include "integrate/simulation.hpp"
#include "integrate/simulation_checkpoint.hpp"
#include "integrate/time_step.hpp"
#include "io/checkpoint.hpp"
#include "io/input_error.hpp"
#include "particles/particle_state.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tribosph::python {
namespace {

/// A Simulation with the energy ledger that `tribosph run` keeps beside it.
class Engine {
  public:
    Engine(const std::filesystem::path& config, const std::vector<std::string>& overrides)
        : config_file_(config),
          overrides_(overrides),
          config_(config::load_config(config, overrides)),
          length_(integrate::run_length(config_)) {
#ifdef _OPENMP
        if (config_.run.threads > 0) omp_set_num_threads(static_cast<int>(config_.run.threads));
#endif
        sim_ = std::make_unique<integrate::Simulation>(config_);
        ledger_.start(sim_->observe());
    }

    void step(long n) {
        if (n < 0) throw std::invalid_argument("step(n): n must be >= 0");
        py::gil_scoped_release release;
        for (long k = 0; k < n; ++k) {
            sim_->step();
            ledger_.advance(sim_->observe(), sim_->dt());
        }
    }

    /// Steps to the configured length; with `out`, runs the configuration from step 0 into
    /// `out` exactly as `tribosph run CONFIG --out OUT --set ...` (all its outputs) and takes
    /// its final state from out/checkpoint.h5. Returns the exit status.
    int run(const std::optional<std::filesystem::path>& out, bool force, bool quiet) {
        if (!out) {
            step(length_.steps - sim_->steps_done());
            return app::exit_completed;
        }
        if (sim_->steps_done() != 0)
            throw std::invalid_argument(
                "run(out) runs the configuration from step 0, and this Simulation has done " +
                std::to_string(sim_->steps_done()) +
                " steps: call it on a new Simulation, or write_checkpoint() instead");
        app::RunOptions options{config_file_, *out, {}, overrides_, force, quiet};
        int status = 0;
        {
            py::gil_scoped_release release;
            status = app::run_command(options);
        }
        if (std::filesystem::is_regular_file(*out / "checkpoint.h5"))
            restore_checkpoint(*out / "checkpoint.h5");
        return status;
    }

    void write_checkpoint(const std::filesystem::path& file) const {
        const std::string toml = config::to_toml(config_);
        io::write_checkpoint(file, {toml, integrate::SimulationCheckpoint::view_in_place(*sim_),
                                    sim_->tags(), ledger_.save()});
    }

    void restore_checkpoint(const std::filesystem::path& file) {
        io::Checkpoint c = io::read_checkpoint(file);
        c.simulation.restore(*sim_);
        ledger_.restore(c.ledger);
    }

    py::dict observables() const {
        const analysis::Observables o = sim_->observe();
        py::dict d;
        d["time_s"] = sim_->state().time;
        d["sliding_m"] = sim_->force_model().drive_travel(sim_->state().time);
        d["F_fri_N"] = o.F_fri, d["F_nor_N"] = o.F_nor, d["CoF"] = o.cof;
        d["F_fri_spring_N"] = o.F_fri_spring, d["F_fri_interface_N"] = o.F_fri_interface;
        d["F_nor_spring_N"] = o.F_nor_spring, d["F_nor_interface_N"] = o.F_nor_interface;
        d["bottom_vx_m_s"] = o.bottom_vx;
        d["contacts"] = sim_->contacts();
        d["E_kin_J"] = o.kinetic, d["E_int_J"] = o.internal, d["E_spring_J"] = o.spring;
        d["W_drive_J"] = ledger_.work_drive(), d["W_dissipation_J"] = ledger_.work_dissipation();
        d["W_load_J"] = ledger_.work_load(), d["W_interface_J"] = ledger_.work_interface();
        d["Q_viscosity_J"] = ledger_.heat_viscosity();
        return d;
    }

    const integrate::Simulation& sim() const {
        return *sim_;
    }
    long planned_steps() const {
        return length_.steps;
    }
    std::string config_toml() const {
        return config::to_toml(config_);
    }

  private:
    std::filesystem::path config_file_;
    std::vector<std::string> overrides_;
    config::Config config_;
    integrate::RunLength length_;
    std::unique_ptr<integrate::Simulation> sim_;
    analysis::EnergyLedger ledger_;
};

/// A read-only numpy view of the array `v` (a std::vector of any allocator), kept alive by
/// `owner` (the Python object holding the Engine).
template <class Vector>
py::object view(const Vector& v, py::handle owner) {
    using T = typename Vector::value_type;
    py::array_t<T> a({v.size()}, {sizeof(T)}, v.data(), owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return std::move(a);
}

/// The per-particle arrays by name: the 14 evolved fields (the checkpoint's names, SI units)
/// and the tags gid, mass, body (0 substrate, 1 slider), layer, fixed.
py::object field(py::object self, const std::string& name) {
    const Engine& e = self.cast<const Engine&>();
    const auto& s = e.sim().state();
    const auto& t = e.sim().tags();
    using particles::ParticleState;
    static const std::pair<const char*, particles::Field ParticleState::*> evolved[] = {
        {"x", &ParticleState::x},     {"y", &ParticleState::y},     {"z", &ParticleState::z},
        {"vx", &ParticleState::vx},   {"vy", &ParticleState::vy},   {"vz", &ParticleState::vz},
        {"rho", &ParticleState::rho}, {"u", &ParticleState::u},     {"sxx", &ParticleState::sxx},
        {"syy", &ParticleState::syy}, {"szz", &ParticleState::szz}, {"sxy", &ParticleState::sxy},
        {"sxz", &ParticleState::sxz}, {"syz", &ParticleState::syz}};
    for (const auto& [n, member] : evolved)
        if (name == n) return view(s.*member, self);
    if (name == "gid") return view(t.gid, self);
    if (name == "mass") return view(t.mass, self);
    if (name == "layer") return view(t.layer, self);
    if (name == "fixed") return view(t.fixed, self);
    if (name == "body") {
        static_assert(sizeof(particles::Body) == 1);
        py::array_t<std::uint8_t> a({t.body.size()}, {std::size_t{1}},
                                    reinterpret_cast<const std::uint8_t*>(t.body.data()), self);
        py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        return std::move(a);
    }
    throw py::key_error("no per-particle field '" + name + "'");
}

}  // namespace
}  // namespace tribosph::python

PYBIND11_MODULE(_core, m) {
    using tribosph::python::Engine;
    m.doc() = "tribosph's engine (the C++ Simulation of `tribosph run`); see tribosph.Simulation";
    // Bad input: the CLI's exit status 2, here a ValueError subclass with the CLI's message.
    const auto& config_error =
        py::register_exception<tribosph::config::ConfigError>(m, "ConfigError", PyExc_ValueError);
    py::register_exception<tribosph::io::InputError>(m, "InputError", config_error.ptr());
    py::class_<Engine>(m, "Engine")
        .def(py::init<const std::filesystem::path&, const std::vector<std::string>&>(), "config"_a,
             "overrides"_a = std::vector<std::string>{})
        .def("step", &Engine::step, "n"_a = 1)
        .def("run", &Engine::run, "out"_a = py::none(), "force"_a = false, "quiet"_a = true)
        .def("write_checkpoint", &Engine::write_checkpoint, "file"_a)
        .def("restore_checkpoint", &Engine::restore_checkpoint, "file"_a)
        .def("observables", &Engine::observables)
        .def_property_readonly("time", [](const Engine& e) { return e.sim().state().time; })
        .def_property_readonly("steps", [](const Engine& e) { return e.sim().steps_done(); })
        .def_property_readonly("planned_steps", &Engine::planned_steps)
        .def_property_readonly("dt", [](const Engine& e) { return e.sim().dt(); })
        .def_property_readonly("config_toml", &Engine::config_toml)
        .def("field", &tribosph::python::field, "name"_a);
}
