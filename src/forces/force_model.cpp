#include "forces/force_model.hpp"

namespace tribosph::forces {

ForceModel ForceModel::from(const DriveParams& d, const InterfaceParams& i, const LoadParams& l,
                            double a_cg_m, double pair_a_cg_m) {
    ForceModel m{};
    m.velocity = d.velocity_m_s;
    m.K = d.K_N_m;
    m.spring_axes = {1.0, d.spring_axes == "x" ? 0.0 : 1.0, d.spring_axes == "xyz" ? 1.0 : 0.0};
    m.gamma_dis = d.gamma_dis_per_s;
    m.start_velocity = d.slider_initial_velocity == "drive" ? d.velocity_m_s : 0.0;
    m.ramp_duration = d.ramp_ns * 1e-9;
    const double kx = i.kx_over_K * d.K_N_m;
    m.k_interface = {kx, i.ky_over_kx * kx, i.kz_over_kx * kx};
    m.range = i.cutoff == "a_cg" ? InterfaceRange::a_cg : InterfaceRange::pair_h;
    m.a_cg = a_cg_m;
    m.pair_a_cg = pair_a_cg_m;
    m.load = l.normal_load_uN * 1e-6;
    m.load_on_top_layer = l.apply_to == "slider_top_layer";
    return m;
}

}  // namespace tribosph::forces
