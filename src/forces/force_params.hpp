#pragma once

#include <string>

#include "config/key_constraint.hpp"

namespace tribosph::forces {

/// [drive]: Prandtl–Tomlinson drive, eqs. (10)–(11).
struct DriveParams {
    double velocity_m_s = 100.0;      ///< V
    double K_N_m = 0.051;             ///< PT spring constant K
    double gamma_dis_per_s = 1000.0;  ///< γ_dis of eq. (10)
    std::string slider_initial_velocity = "drive";
    double ramp_ns = 0.0;  ///< drive velocity ramp after the start (see ForceModel::drive_velocity)
    std::string slider_start_height = "lattice";
    std::string spring_axes = "xyz";

    template <class Visitor>
    void visit(Visitor& v) {
        using config::Range;
        v.number("velocity_m_s", velocity_m_s, Range::any_finite, "m/s", "sliding velocity V");
        v.number("K_N_m", K_N_m, Range::non_negative, "N/m",
                 "Prandtl-Tomlinson spring constant K of eq. (11)");
        v.number("gamma_dis_per_s", gamma_dis_per_s, Range::non_negative, "1/s",
                 "dissipation rate gamma_dis of eq. (10)");
        v.choice("slider_initial_velocity", slider_initial_velocity, {"drive", "rest"},
                 "slider starts at (V,0,0) (\"drive\") or at rest [choice]");
        v.number("ramp_ns", ramp_ns, Range::non_negative, "ns",
                 "a slider started at rest: the drive velocity (anchors of eq. (11), reference "
                 "of eq. (10)) rises linearly from 0 to V over this time; 0: V from t = 0");
        v.choice("spring_axes", spring_axes, {"xyz", "xy", "x"},
                 "the axes along which the springs (11) hold the slider: \"xyz\" (the paper's: "
                 "they also hold it in z, so the load never reaches the contact), \"xy\" or "
                 "\"x\" (the load presses the slider onto the substrate and only the interface "
                 "holds it in z; docs/geometry.md)");
        v.choice("slider_start_height", slider_start_height, {"lattice", "equilibrium"},
                 "slider starts on its lattice (at its anchors) or shifted in z to where the "
                 "interface (12), its springs (11) and the load balance (at rest: at its initial "
                 "place; started at V: averaged over one a_CG of sliding)");
    }
};

/// [interface]: slider–substrate springs, eq. (12).
struct InterfaceParams {
    double kx_over_K = 0.2;
    double ky_over_kx = 0.1;
    double kz_over_kx = 0.1;
    std::string cutoff = "h";

    template <class Visitor>
    void visit(Visitor& v) {
        using config::Range;
        v.number("kx_over_K", kx_over_K, Range::non_negative, "K", "k_x of eq. (12) in units of K");
        v.number("ky_over_kx", ky_over_kx, Range::non_negative, "k_x", "k_y in units of k_x");
        v.number("kz_over_kx", kz_over_kx, Range::non_negative, "k_x", "k_z in units of k_x");
        v.choice("cutoff", cutoff, {"h", "a_cg"},
                 "range h of eq. (12): the pair smoothing length h_ij or a_CG [choice]");
    }
};

/// [load]: external normal load pressing the slider down.
struct LoadParams {
    double normal_load_uN = 0.1;
    std::string apply_to = "slider";

    template <class Visitor>
    void visit(Visitor& v) {
        using config::Range;
        v.number("normal_load_uN", normal_load_uN, Range::any_finite, "uN",
                 "total normal load L, pushing the slider in -z");
        v.choice("apply_to", apply_to, {"slider", "slider_top_layer"},
                 "spread L evenly over all slider particles or its top layer [choice]");
    }
};

}  // namespace tribosph::forces
