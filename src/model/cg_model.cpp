#include "model/cg_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numeric>
#include <string_view>

#include "config/config_error.hpp"

namespace tribosph::model {
namespace {

constexpr double avogadro = 6.02214076e23;
constexpr double whole_tolerance = 1e-9;

struct Dimension {
    const char* body;
    const char* axis;
    double length_m;
};

std::array<Dimension, 6> dimensions(const ModelParams& m) {
    const char* axes[3] = {"x", "y", "z"};
    std::array<Dimension, 6> d{};
    for (int k = 0; k < 3; ++k) {
        d[k] = {"slider", axes[k], m.slider_um[k] * 1e-6};
        d[3 + k] = {"substrate", axes[k], m.substrate_um[k] * 1e-6};
    }
    return d;
}

/// Number of cells of size `a` in `length`, or -1 if it is not whole.
long whole_cells(double length, double a) {
    const double n = length / a;
    const double rounded = std::round(n);
    if (rounded < 1 || std::abs(n - rounded) > whole_tolerance * n) return -1;
    return static_cast<long>(rounded);
}

bool fits(const MaterialParams& mat, const ModelParams& m, long n_l) {
    const double a = n_l * mat.a_bcc_angstrom * 1e-10;
    for (const auto& d : dimensions(m))
        if (whole_cells(d.length_m, a) < 0) return false;
    return true;
}

/// The valid level closest to m.n_l (the lower one of two as close). A level fits when it
/// divides the bcc cell count of every dimension, i.e. when it divides their gcd; the divisors
/// are found in O(sqrt(gcd)) (a search over levels took minutes for n_l = 5e7, found by fuzzing).
long nearest_valid_n_l(const MaterialParams& mat, const ModelParams& m) {
    const double a_bcc = mat.a_bcc_angstrom * 1e-10;
    long g = 0;
    for (const auto& d : dimensions(m)) g = std::gcd(g, whole_cells(d.length_m, a_bcc));
    long best = -1;
    auto consider = [&](long c) {
        const long dc = std::abs(c - m.n_l), db = std::abs(best - m.n_l);
        if (fits(mat, m, c) && (best < 0 || dc < db || (dc == db && c < best))) best = c;
    };
    for (long k = 1; k <= g / k; ++k) {
        if (g % k != 0) continue;
        consider(k);
        consider(g / k);
    }
    return best;
}

/// What model.periodic_x = true rules out: a slider longer than the track, or a start that is
/// not a place on it.
std::optional<GeometryError> periodic_track_error(const ModelParams& m) {
    const double track = m.substrate_um[0], slider = m.slider_um[0];
    if (slider > track * (1.0 + whole_tolerance))
        return GeometryError{
            "model.slider_um",
            fmt::format("periodic_x = true: the slider is {} um long in x, longer than the "
                        "substrate's {} um track; allowed: a slider at most as long as the "
                        "substrate (shorter: a finite slider with two edges; as long: a periodic "
                        "slider, an infinite interface)",
                        slider, track)};
    if (m.slider_x_offset_um >= track)
        return GeometryError{
            "model.slider_x_offset_um",
            fmt::format("periodic_x = true: slider_x_offset_um = {} is not a place on the track "
                        "of length {} um; allowed: 0 <= slider_x_offset_um < {}",
                        m.slider_x_offset_um, track, track)};
    return std::nullopt;
}

}  // namespace

std::optional<GeometryError> geometry_error(const MaterialParams& mat, const ModelParams& m) {
    const double a_bcc = mat.a_bcc_angstrom * 1e-10;
    for (const auto& d : dimensions(m)) {
        if (whole_cells(d.length_m, a_bcc) < 0)
            return GeometryError{
                fmt::format("model.{}_um", d.body),
                fmt::format(
                    "the {} {} size {} um is {} bcc cells of {} angstrom, not a whole number",
                    d.body, d.axis, d.length_m * 1e6, d.length_m / a_bcc, mat.a_bcc_angstrom)};
    }
    if (m.periodic_y &&
        std::abs(m.slider_um[1] - m.substrate_um[1]) > whole_tolerance * m.substrate_um[1])
        return GeometryError{
            "model.periodic_y",
            fmt::format("periodic_y = true needs equal widths, but the slider is {} um "
                        "and the substrate {} um wide in y",
                        m.slider_um[1], m.substrate_um[1])};
    const double a = m.n_l * a_bcc;
    for (const auto& d : dimensions(m)) {
        if (whole_cells(d.length_m, a) < 0) {
            const long best = nearest_valid_n_l(mat, m);
            const bool track = m.periodic_x && d.body == std::string_view("substrate") &&
                               d.axis == std::string_view("x");
            return GeometryError{
                "model.n_l",
                fmt::format("n_l = {} does not fit: the {} {} size {} um is {:.6g} CG cells of "
                            "a_CG = {:.6g} um, not a whole number{}; nearest valid n_l = {}",
                            m.n_l, d.body, d.axis, d.length_m * 1e6, d.length_m / a, a * 1e6,
                            track ? " (the periodic track's length L_x must be one)" : "", best)};
        }
    }
    if (m.periodic_x) return periodic_track_error(m);
    return std::nullopt;
}

const char* layout_name(TrackLayout layout) {
    switch (layout) {
        case TrackLayout::finite_slider:
            return "periodic_track_finite_slider";
        case TrackLayout::periodic_slider:
            return "periodic_track_periodic_slider";
        default:
            return "finite";
    }
}

const char* layout_description(TrackLayout layout) {
    switch (layout) {
        case TrackLayout::finite_slider:
            return "periodic track in x, finite slider with two edges (slides without end)";
        case TrackLayout::periodic_slider:
            return "periodic track in x, periodic slider as long as it (infinite interface, no "
                   "edges)";
        default:
            return "finite in x (the paper's layout: the run ends where the substrate does)";
    }
}

CgModel build_cg_model(const MaterialParams& mat, const ModelParams& m, const sph::SphParams& sph) {
    if (auto err = geometry_error(mat, m))
        throw config::ConfigError(err->key + ": " + err->message);
    CgModel cg;
    cg.n_l = m.n_l;
    cg.a_bcc_m = mat.a_bcc_angstrom * 1e-10;
    cg.atom_mass_kg = mat.atomic_mass_g_mol * 1e-3 / avogadro;
    cg.a_cg_m = static_cast<double>(m.n_l) * cg.a_bcc_m;
    const double nl3 = std::pow(static_cast<double>(m.n_l), 3);
    cg.m_cg_kg = 2.0 * nl3 * cg.atom_mass_kg;
    double volume = 0;
    for (int k = 0; k < 3; ++k) {
        cg.slider.cells[k] = whole_cells(m.slider_um[k] * 1e-6, cg.a_cg_m);
        cg.substrate.cells[k] = whole_cells(m.substrate_um[k] * 1e-6, cg.a_cg_m);
    }
    volume = m.slider_um[0] * m.slider_um[1] * m.slider_um[2] +
             m.substrate_um[0] * m.substrate_um[1] * m.substrate_um[2];
    cg.n_atom = 2.0 * volume * 1e-18 / std::pow(cg.a_bcc_m, 3);
    cg.n_cg = cg.slider.count() + cg.substrate.count();
    if (std::abs(cg.n_cg * 2.0 * nl3 - cg.n_atom) > 1e-9 * cg.n_atom)
        throw std::logic_error("CG particle count inconsistent with N_atom");
    cg.n_f = cg.slider.cells[0] * cg.slider.cells[1];
    cg.n_substrate_top = cg.substrate.cells[0] * cg.substrate.cells[1];
    const long layers = std::min(m.fixed_substrate_layers, cg.substrate.cells[2]);
    cg.n_fixed = cg.substrate.cells[0] * cg.substrate.cells[1] * layers;
    cg.rho0 = mat.density_g_cm3 * 1e3;
    cg.h0_m = sph.eta * std::cbrt(cg.m_cg_kg / cg.rho0);
    if (m.periodic_x)
        cg.layout = cg.slider.cells[0] == cg.substrate.cells[0] ? TrackLayout::periodic_slider
                                                                : TrackLayout::finite_slider;
    const double reach = sph.cutoff_h * cg.h0_m / cg.a_cg_m;
    const long n = static_cast<long>(std::ceil(reach));
    for (long i = -n; i <= n; ++i)
        for (long j = -n; j <= n; ++j)
            for (long k = -n; k <= n; ++k) {
                const double r2 = static_cast<double>(i * i + j * j + k * k);
                if (r2 > 0 && r2 < reach * reach) ++cg.neighbours_in_cutoff;
            }
    return cg;
}

}  // namespace tribosph::model
