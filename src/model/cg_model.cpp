#include "model/cg_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string_view>

#include "config/config_error.hpp"
#include "model/turned_lattice.hpp"

namespace tribosph::model {
namespace {

constexpr double avogadro = 6.02214076e23;
constexpr double whole_tolerance = 1e-9;
constexpr double pi = 3.14159265358979323846;

/// One body as the geometry checks see it: its name, sizes, metal, level and the key that set
/// the level.
struct BodyGeometry {
    const char* name;
    std::array<double, 3> size_um, size_m;
    double a_m;           ///< the metal's cubic lattice constant
    long n_l;             ///< its level
    std::string n_l_key;  ///< model.n_l, or slider.n_l / substrate.n_l where the body sets it
};

BodyGeometry body_geometry(const config::Config& c, const BodyParams& body, const char* name,
                           const std::array<double, 3>& size_um) {
    const bool own_level = body.n_l > 0;
    return {name,
            size_um,
            {size_um[0] * 1e-6, size_um[1] * 1e-6, size_um[2] * 1e-6},
            body_material(c, body).a_angstrom * 1e-10,
            own_level ? body.n_l : c.model.n_l,
            own_level ? std::string(name) + ".n_l" : std::string("model.n_l")};
}

/// The bodies in the order their sizes are checked: the slider first.
std::array<BodyGeometry, 2> geometries(const config::Config& c) {
    return {body_geometry(c, c.slider, "slider", c.model.slider_um),
            body_geometry(c, c.substrate, "substrate", c.model.substrate_um)};
}

/// Number of cells of size `a` in `length`, or -1 if it is not whole.
long whole_cells(double length, double a) {
    const double n = length / a;
    const double rounded = std::round(n);
    if (rounded < 1 || std::abs(n - rounded) > whole_tolerance * n) return -1;
    return static_cast<long>(rounded);
}

const char* axis_name(int k) {
    static const char* axes[3] = {"x", "y", "z"};
    return axes[k];
}

/// The valid level closest to the bodies' `n_l` (the lower one of two as close) for the bodies
/// that `bodies` lists: a level fits when it divides the cubic-cell count of every dimension of
/// each, i.e. when it divides their gcd; the divisors are found in O(sqrt(gcd)) (a search over
/// levels took minutes for n_l = 5e7, found by fuzzing).
long nearest_valid_n_l(const std::vector<const BodyGeometry*>& bodies, long n_l) {
    long g = 0;
    for (const BodyGeometry* b : bodies)
        for (int k = 0; k < 3; ++k) g = std::gcd(g, whole_cells(b->size_m[k], b->a_m));
    const auto fits = [&](long c) {
        for (const BodyGeometry* b : bodies)
            for (int k = 0; k < 3; ++k)
                if (whole_cells(b->size_m[k], static_cast<double>(c) * b->a_m) < 0) return false;
        return true;
    };
    long best = -1;
    auto consider = [&](long c) {
        const long dc = std::abs(c - n_l), db = std::abs(best - n_l);
        if (fits(c) && (best < 0 || dc < db || (dc == db && c < best))) best = c;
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

/// The slider as long as the track (within rounding): a periodic slider.
bool slider_spans_track(const ModelParams& m) {
    return std::abs(m.slider_um[0] - m.substrate_um[0]) <= whole_tolerance * m.substrate_um[0];
}

/// What a turned slider rules out: a body that must repeat (a periodic slider along x or y), and
/// a turn that leaves the block without a whole layer.
std::optional<GeometryError> turned_slider_error(const config::Config& c, const BodyGeometry& g) {
    const double angle = c.slider.lattice_angle_deg;
    if (angle == 0.0) return std::nullopt;
    if (c.model.periodic_y || (c.model.periodic_x && slider_spans_track(c.model)))
        return GeometryError{
            "slider.lattice_angle_deg",
            fmt::format(
                "lattice_angle_deg = {}: a turned lattice does not repeat, but the slider "
                "is periodic ({}); allowed: 0, or a finite slider (shorter than the track, "
                "model.periodic_y = false)",
                angle,
                c.model.periodic_y ? "model.periodic_y = true" : "as long as the periodic track")};
    const double a_cg = static_cast<double>(g.n_l) * g.a_m;
    const BodyColumns layer = turned_layer(a_cg, whole_cells(g.size_m[0], a_cg),
                                           whole_cells(g.size_m[1], a_cg), angle * pi / 180.0);
    if (layer.size() == 0)
        return GeometryError{
            "slider.lattice_angle_deg",
            fmt::format("lattice_angle_deg = {} leaves no particle of the slider's lattice inside "
                        "its {} x {} um block: a body needs a whole layer; allowed: a larger "
                        "slider or a finer slider level",
                        angle, g.size_um[0], g.size_um[1])};
    return std::nullopt;
}

/// The fewest layers a column of a carved body must keep: its surface particle and one more
/// (the substrate: its fixed layers and one more).
long fewest_layers(const config::Config& c, bool substrate) {
    return substrate ? std::max(2L, c.model.fixed_substrate_layers + 1) : 2L;
}

std::optional<GeometryError> thin_body_error(const config::Config& c, const BodyModel& b,
                                             const char* name, bool substrate) {
    if (!b.columns) return std::nullopt;
    const long fewest = fewest_layers(c, substrate);
    const BodyColumns& cols = *b.columns;
    for (std::size_t k = 0; k < cols.size(); ++k) {
        const long kept = cols.k_hi[k] - cols.k_lo[k];
        if (kept >= fewest) continue;
        return GeometryError{
            fmt::format("{}.shape", name),
            fmt::format("shape = \"{}\" leaves the {} {} of its {} layers at x = {:.6g}, y = "
                        "{:.6g} um (its relief {:.6g} um deep there): a body needs at least {} "
                        "everywhere{}; allowed: a shallower relief or a thicker body",
                        substrate ? c.substrate.shape.shape : c.slider.shape.shape, name, kept,
                        b.cells[2], cols.x[k] * 1e6, cols.y[k] * 1e6,
                        -b.relief.at(cols.x[k], cols.y[k]) * 1e6, fewest,
                        substrate ? " (its fixed layers and one more)" : "")};
    }
    return std::nullopt;
}

/// Counts the lattice points of an interior particle's neighbourhood within κ h0 (in a_CG).
long lattice_neighbours(double reach) {
    const long n = static_cast<long>(std::ceil(reach));
    long count = 0;
    for (long i = -n; i <= n; ++i)
        for (long j = -n; j <= n; ++j)
            for (long k = -n; k <= n; ++k) {
                const double r2 = static_cast<double>(i * i + j * j + k * k);
                if (r2 > 0 && r2 < reach * reach) ++count;
            }
    return count;
}

/// The columns of a body that is turned or shaped (see BodyColumns): the turned lattice's or
/// the block's, each keeping the layers whose cell centre lies inside the relief (`facing_up`:
/// the substrate, whose face toward the other body is its top).
BodyColumns carved_columns(const BodyModel& b, bool facing_up) {
    BodyColumns cols;
    if (b.angle_rad != 0.0) {
        cols = turned_layer(b.a_cg_m, b.cells[0], b.cells[1], b.angle_rad);
    } else {
        for (long j = 0; j < b.cells[1]; ++j)
            for (long i = 0; i < b.cells[0]; ++i) {
                cols.x.push_back((static_cast<double>(i) + 0.5) * b.a_cg_m);
                cols.y.push_back((static_cast<double>(j) + 0.5) * b.a_cg_m);
                cols.i.push_back(i), cols.j.push_back(j);
            }
    }
    const double nz = static_cast<double>(b.cells[2]);
    for (std::size_t c = 0; c < cols.size(); ++c) {
        // The layer k lies (k + ½) a_CG (the slider) or (n_z − k − ½) a_CG (the substrate) deep
        // below the block's face; it is kept where that is at least −s(x, y).
        const double depth = -b.relief.at(cols.x[c], cols.y[c]) / b.a_cg_m;
        if (facing_up) {
            cols.k_lo.push_back(0);
            cols.k_hi.push_back(static_cast<std::int32_t>(
                std::clamp(std::floor(nz + 0.5 - depth + 1e-9), 0.0, nz)));
        } else {
            cols.k_lo.push_back(
                static_cast<std::int32_t>(std::clamp(std::ceil(depth - 0.5 - 1e-9), 0.0, nz)));
            cols.k_hi.push_back(static_cast<std::int32_t>(b.cells[2]));
        }
    }
    return cols;
}

BodyModel build_body(const config::Config& c, const BodyParams& params,
                     const std::array<double, 3>& size_um, bool turnable, const char* name) {
    BodyModel b;
    b.material = body_material(c, params);
    b.material_section = params.material.uses_material_section();
    b.n_l = params.n_l > 0 ? params.n_l : c.model.n_l;
    b.a_m = b.material.a_angstrom * 1e-10;
    b.atom_mass_kg = b.material.atomic_mass_g_mol * 1e-3 / avogadro;
    b.a_cg_m = static_cast<double>(b.n_l) * b.a_m;
    const double nl3 = std::pow(static_cast<double>(b.n_l), 3);
    b.m_cg_kg = static_cast<double>(atoms_per_cell(b.material.lattice)) * nl3 * b.atom_mass_kg;
    b.rho0 = b.material.density_g_cm3 * 1e3;
    b.h0_m = c.sph.eta * std::cbrt(b.m_cg_kg / b.rho0);
    for (int k = 0; k < 3; ++k) b.cells[k] = whole_cells(size_um[k] * 1e-6, b.a_cg_m);
    if (turnable && params.lattice_angle_deg != 0.0)
        b.angle_rad = params.lattice_angle_deg * pi / 180.0;
    const double lx = static_cast<double>(b.cells[0]) * b.a_cg_m,
                 ly = static_cast<double>(b.cells[1]) * b.a_cg_m;
    b.relief = Relief::make(params.shape, name, lx, ly, b.a_cg_m);
    if (b.angle_rad != 0.0 || !b.relief.flat()) b.columns = carved_columns(b, !turnable);
    b.neighbours_in_cutoff = lattice_neighbours(c.sph.cutoff_h * b.h0_m / b.a_cg_m);
    return b;
}

}  // namespace

Material body_material(const config::Config& c, const BodyParams& body) {
    if (body.material.own) return *body.material.own;
    if (!body.material.name.empty()) return *find_material(body.material.name);
    const MaterialParams& m = c.material;
    return {CubicLattice::bcc, m.a_bcc_angstrom,    m.atomic_mass_g_mol,
            m.density_g_cm3,   m.shear_modulus_GPa, c.sph.bulk_modulus_GPa};
}

std::string material_label(const BodyParams& body) {
    if (body.material.own) return "own";
    return body.material.name.empty() ? "[material]" : body.material.name;
}

std::optional<GeometryError> geometry_error(const config::Config& c) {
    const auto bodies = geometries(c);
    for (const BodyGeometry& b : bodies)
        for (int k = 0; k < 3; ++k)
            if (whole_cells(b.size_m[k], b.a_m) < 0)
                return GeometryError{
                    fmt::format("model.{}_um", b.name),
                    fmt::format("the {} {} size {} um is {} cubic cells of {} angstrom, not a "
                                "whole number",
                                b.name, axis_name(k), b.size_um[k], b.size_m[k] / b.a_m,
                                b.a_m * 1e10)};
    const ModelParams& m = c.model;
    if (m.periodic_y &&
        std::abs(m.slider_um[1] - m.substrate_um[1]) > whole_tolerance * m.substrate_um[1])
        return GeometryError{
            "model.periodic_y",
            fmt::format("periodic_y = true needs equal widths, but the slider is {} um "
                        "and the substrate {} um wide in y",
                        m.slider_um[1], m.substrate_um[1])};
    for (const BodyGeometry& b : bodies) {
        const double a = static_cast<double>(b.n_l) * b.a_m;
        for (int k = 0; k < 3; ++k) {
            if (whole_cells(b.size_m[k], a) >= 0) continue;
            // The bodies that share the level at fault: the nearest level must fit each of them.
            std::vector<const BodyGeometry*> sharing;
            for (const BodyGeometry& other : bodies)
                if (other.n_l_key == b.n_l_key) sharing.push_back(&other);
            const long best = nearest_valid_n_l(sharing, b.n_l);
            const bool track = m.periodic_x && b.name == std::string_view("substrate") && k == 0;
            return GeometryError{
                b.n_l_key,
                fmt::format("n_l = {} does not fit: the {} {} size {} um is {:.6g} CG cells of "
                            "a_CG = {:.6g} um, not a whole number{}; nearest valid n_l = {}",
                            b.n_l, b.name, axis_name(k), b.size_um[k], b.size_m[k] / a, a * 1e6,
                            track ? " (the periodic track's length L_x must be one)" : "", best)};
        }
    }
    if (auto err = turned_slider_error(c, bodies[0])) return err;
    if (m.periodic_x)
        if (auto err = periodic_track_error(m)) return err;
    try {
        const BodyModel substrate = build_body(c, c.substrate, m.substrate_um, false, "substrate");
        if (auto err = thin_body_error(c, substrate, "substrate", true)) return err;
        const BodyModel slider = build_body(c, c.slider, m.slider_um, true, "slider");
        if (auto err = thin_body_error(c, slider, "slider", false)) return err;
    } catch (const ShapeError& e) {
        return GeometryError{e.key, e.what()};
    }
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

CgModel build_cg_model(const config::Config& c) {
    if (auto err = geometry_error(c)) throw config::ConfigError(err->key + ": " + err->message);
    const ModelParams& m = c.model;
    CgModel cg;
    cg.substrate = build_body(c, c.substrate, m.substrate_um, false, "substrate");
    cg.slider = build_body(c, c.slider, m.slider_um, true, "slider");
    cg.a_cg_m = cg.substrate.a_cg_m;
    cg.h0_max_m = std::max(cg.substrate.h0_m, cg.slider.h0_m);
    for (const BodyModel* b : {&cg.substrate, &cg.slider})
        cg.n_atom += static_cast<double>(atoms_per_cell(b->material.lattice)) *
                     static_cast<double>(b->count()) * std::pow(static_cast<double>(b->n_l), 3);
    cg.n_cg = cg.slider.count() + cg.substrate.count();
    cg.n_f = cg.slider.layer_count();
    cg.n_substrate_top = cg.substrate.layer_count();
    const long layers = std::min(m.fixed_substrate_layers, cg.substrate.cells[2]);
    cg.n_fixed = cg.substrate.layer_count() * layers;
    if (m.periodic_x)
        cg.layout =
            slider_spans_track(m) ? TrackLayout::periodic_slider : TrackLayout::finite_slider;
    return cg;
}

}  // namespace tribosph::model
