#pragma once

#include <string>

#include "config/key_constraint.hpp"

namespace tribosph::sph {

/// [sph]: smoothed-particle hydrodynamics of the solid (SPEC §3, paper eqs. 1–9).
struct SphParams {
    /// The largest κ: the pair loop's exp is valid down to −708 (κ² ≤ 708), and the kernel
    /// beyond 26 h is below 1e-290 of its value at r = 0.
    static constexpr double max_cutoff_h = 26.0;
    double eta = 1.2;       ///< η of h_i = η (m_i/ρ_i)^{1/3}
    double cutoff_h = 3.0;  ///< κ: kernel truncated at r = κ h
    double av_A = 0.1;      ///< A of eq. (5)
    double av_B = 0.1;      ///< B of eq. (5)
    double av_eps = 0.01;   ///< ε of eq. (5)
    double h_cr = 1.4;      ///< EOS exponent
    double u0_J_kg = 0.0;   ///< initial specific internal energy
    std::string eos = "ideal_gas";
    double bulk_modulus_GPa = 170.0;
    std::string continuity_form = "standard";
    std::string viscosity_form = "standard";
    std::string pair_smoothing = "mean_h";
    bool cross_body = false;

    template <class Visitor>
    void visit(Visitor& v) {
        using config::Range;
        v.number("eta", eta, Range::positive, "1",
                 "smoothing-length factor eta, h = eta (m/rho)^(1/3)");
        v.number("cutoff_h", cutoff_h, Range::positive, "h",
                 "kernel truncation radius kappa in units of h [choice], at most 26");
        v.number("av_A", av_A, Range::non_negative, "1", "artificial viscosity A of eq. (5)");
        v.number("av_B", av_B, Range::non_negative, "1", "artificial viscosity B of eq. (5)");
        v.number("av_eps", av_eps, Range::positive, "1", "regulariser epsilon of eq. (5)");
        v.number("h_cr", h_cr, Range::positive, "1", "EOS exponent, p = (h_cr - 1) rho u");
        v.number("u0_J_kg", u0_J_kg, Range::any_finite, "J/kg",
                 "initial specific internal energy [choice]");
        v.choice("eos", eos, {"ideal_gas", "linear"},
                 "\"ideal_gas\" p = (h_cr-1) rho u (paper) or \"linear\" p = K (rho/rho0 - 1)");
        v.number("bulk_modulus_GPa", bulk_modulus_GPa, Range::positive, "GPa",
                 "bulk modulus K used by eos = \"linear\"");
        v.choice("continuity_form", continuity_form, {"standard", "as_printed"},
                 "sign of eq. (1): \"standard\" (v_i - v_j) or the paper's printed (v_j - v_i) "
                 "[choice]");
        v.choice("viscosity_form", viscosity_form, {"standard", "as_printed"},
                 "Pi_ij in eqs. (2)-(3): \"standard\" -Pi (Monaghan) or the printed +Pi [choice]");
        v.choice("pair_smoothing", pair_smoothing, {"mean_h", "mean_kernel"},
                 "pair kernel: W(r, (h_i+h_j)/2) or (W(r,h_i)+W(r,h_j))/2 [choice]");
        v.boolean(
            "cross_body", cross_body,
            "SPH sums also across slider/substrate (false: bodies meet only via eq. 12) [choice]");
    }
};

}  // namespace tribosph::sph
