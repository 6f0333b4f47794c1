#pragma once

#include <array>
#include <string>

#include "config/key_constraint.hpp"
#include "model/material.hpp"

namespace tribosph::model {

/// [material]: bcc Fe constants (SPEC §1, §7): the paper's iron, what a body is made of unless
/// its own section ([slider], [substrate]) names another material.
struct MaterialParams {
    double shear_modulus_GPa = 52.5;  ///< μ of eq. (7)
    double density_g_cm3 = 7.86;      ///< ρ0, initial density [choice: 7.86 vs 2m/a_bcc³]
    double a_bcc_angstrom = 2.85;     ///< bcc lattice constant
    double atomic_mass_g_mol = 55.845;

    template <class Visitor>
    void visit(Visitor& v) {
        using config::Range;
        v.number("shear_modulus_GPa", shear_modulus_GPa, Range::positive, "GPa",
                 "shear modulus mu of eq. (7)");
        v.number("density_g_cm3", density_g_cm3, Range::positive, "g/cm^3",
                 "initial density rho0 [choice: the paper's 7.86, not 2m/a_bcc^3 = 8.012]");
        v.number("a_bcc_angstrom", a_bcc_angstrom, Range::positive, "angstrom",
                 "bcc lattice constant a_BCC");
        v.number("atomic_mass_g_mol", atomic_mass_g_mol, Range::positive, "g/mol",
                 "atomic mass m of Fe");
    }
};

/// [model]: CG level and geometry (SPEC §1, §2).
struct ModelParams {
    long n_l = 3000;  ///< bcc cells per CG particle edge
    std::array<double, 3> slider_um{17.10, 17.10, 8.55};
    std::array<double, 3> substrate_um{51.30, 17.10, 8.55};
    double slider_x_offset_um = 0.0;
    double gap_a_cg = 1.0;  ///< slider bottom layer height above substrate top layer, in a_CG
    long fixed_substrate_layers = 2;
    bool fixed_layers_evolve_state = true;
    bool periodic_x = false;
    bool periodic_y = false;

    template <class Visitor>
    void visit(Visitor& v) {
        using config::Range;
        v.integer("n_l", n_l, 1, "1", "CG level N_l: bcc cells per CG particle edge");
        v.vector3("slider_um", slider_um, Range::positive, "um", "slider size x, y, z");
        v.vector3("substrate_um", substrate_um, Range::positive, "um", "substrate size x, y, z");
        v.number("slider_x_offset_um", slider_x_offset_um, Range::non_negative, "um",
                 "slider start in x from the substrate's low-x end [choice]");
        v.number("gap_a_cg", gap_a_cg, Range::positive, "a_CG",
                 "distance of the slider's lowest layer above the substrate's highest layer");
        v.integer("fixed_substrate_layers", fixed_substrate_layers, 0, "1",
                  "lowest substrate layers whose position and velocity are held");
        v.boolean("fixed_layers_evolve_state", fixed_layers_evolve_state,
                  "fixed particles still evolve density, energy and stress [choice]");
        v.boolean("periodic_x", periodic_x,
                  "periodic track along x, the sliding direction, over the substrate's length "
                  "L_x (a whole number of a_CG): a shorter slider slides on without end, with its "
                  "two edges; one as long as the substrate is periodic too, an infinite interface; "
                  "false: the paper's finite layout [choice]");
        v.boolean("periodic_y", periodic_y,
                  "periodic boundary across the width y (needs equal slider and substrate widths); "
                  "false: no periodic boundaries [choice]");
    }
};

/// A body's facing surface (docs/geometry.md): the relief carved into the block's face toward
/// the other body.
struct ShapeParams {
    std::string shape = "flat";
    double radius_um = 20.0;                               ///< sphere
    double amplitude_um = 0.5;                             ///< sinusoid
    double wavelength_x_um = 8.55, wavelength_y_um = 0.0;  ///< sinusoid; 0: flat along it
    double hurst = 0.8;                                    ///< self_affine
    double rms_um = 0.3;
    double wavelength_min_um = 1.71, wavelength_max_um = 17.1;
    long seed = 1;
    std::string file;  ///< file
    double file_spacing_um = 0.4275;

    bool flat() const { return shape == "flat"; }

    template <class Visitor>
    void visit(Visitor& v) {
        using config::Range;
        v.choice("shape", shape, {"flat", "sphere", "sinusoid", "self_affine", "file"},
                 "the body's face toward the other body: \"flat\" (the paper's block), \"sphere\" "
                 "(a spherical cap of shape_radius_um, its apex on the face: one asperity), "
                 "\"sinusoid\" (relief A (cos(2 pi x/lx) cos(2 pi y/ly) - 1)), \"self_affine\" "
                 "(a random-phase rough surface) or \"file\" (a height map); the lattice is carved "
                 "by it (docs/geometry.md)");
        v.number("shape_radius_um", radius_um, Range::positive, "um",
                 "shape = \"sphere\": the cap's radius R");
        v.number("shape_amplitude_um", amplitude_um, Range::non_negative, "um",
                 "shape = \"sinusoid\": its amplitude A (the relief spans 2 A)");
        v.number("shape_wavelength_x_um", wavelength_x_um, Range::non_negative, "um",
                 "shape = \"sinusoid\": its wavelength lx along x (0: none along x)");
        v.number("shape_wavelength_y_um", wavelength_y_um, Range::non_negative, "um",
                 "shape = \"sinusoid\": its wavelength ly along y (0: none along y)");
        v.number("shape_hurst", hurst, Range::positive, "1",
                 "shape = \"self_affine\": the Hurst exponent H, 0 < H < 1 (PSD ~ q^-2(1+H))");
        v.number("shape_rms_um", rms_um, Range::non_negative, "um",
                 "shape = \"self_affine\": the rms height");
        v.number("shape_wavelength_min_um", wavelength_min_um, Range::positive, "um",
                 "shape = \"self_affine\": the shortest wavelength (at least 2 a_CG)");
        v.number("shape_wavelength_max_um", wavelength_max_um, Range::positive, "um",
                 "shape = \"self_affine\": the longest wavelength (at most the body's extent)");
        v.integer("shape_seed", seed, 0, "1",
                  "shape = \"self_affine\": the seed of its random phases");
        v.text("shape_file", file,
               "shape = \"file\": a height map on a regular grid, heights in um toward the other "
               "body: CSV (rows along y, columns along x), NPY (2-D float64, [y][x]) or HDF5 "
               "(dataset height_um); the path as given (relative to the working directory)");
        v.number("shape_file_spacing_um", file_spacing_um, Range::positive, "um",
                 "shape = \"file\": the grid spacing of the height map (interpolated)");
    }
};

/// [slider] and [substrate]: what each body is made of, how finely it is coarse-grained, its
/// facing surface and (the slider) how its lattice is turned (docs/materials.md,
/// docs/geometry.md).
struct BodyParams {
    MaterialChoice material;  ///< "" : the [material] section (the paper's bcc Fe)
    long n_l = 0;             ///< 0: model.n_l
    std::string eos = "auto";
    double lattice_angle_deg = 0.0;
    ShapeParams shape;
    bool turnable = false;  ///< the slider: lattice_angle_deg is one of its keys

    BodyParams() = default;
    explicit BodyParams(bool turnable_body) : turnable(turnable_body) {}

    template <class Visitor>
    void visit(Visitor& v) {
        using config::Range;
        v.material("material", material,
                   "what the body is made of: \"\" the [material] section (the paper's bcc Fe), "
                   "a metal of configs/materials.toml by name (Fe, W, Mo, Cr, Cu, Al, Ni, Ag, "
                   "Au), or a table of its keys {lattice, a_angstrom, atomic_mass_g_mol, "
                   "density_g_cm3, shear_modulus_GPa, bulk_modulus_GPa} for one of your own");
        v.integer("n_l", n_l, 0, "1",
                  "the body's CG level N_l (cubic cells per CG particle edge); 0: model.n_l");
        v.choice("eos", eos, {"auto", "ideal_gas", "linear"},
                 "the body's equation of state: \"auto\" sph.eos for the [material] body (the "
                 "paper's), \"linear\" with the material's bulk modulus for a named or own "
                 "material; \"ideal_gas\" p = (h_cr-1) rho u or \"linear\" p = K (rho/rho0 - 1)");
        if (turnable)
            v.number("lattice_angle_deg", lattice_angle_deg, Range::any_finite, "deg",
                     "the slider's lattice turned about z by this angle before it is carved to "
                     "its block (particles kept whose cell centre lies inside)");
        shape.visit(v);
    }
};

}  // namespace tribosph::model
