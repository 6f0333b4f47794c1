#include "app/model_report.hpp"

#include <fmt/format.h>

namespace tribosph::app {

nlohmann::json model_json(const model::CgModel& cg, const integrate::TimeStep& ts) {
    auto cells = [](const model::BodyLattice& b) {
        return nlohmann::json{b.cells[0], b.cells[1], b.cells[2]};
    };
    return {{"n_atom", cg.n_atom},
            {"n_l", cg.n_l},
            {"m_cg_kg", cg.m_cg_kg},
            {"a_cg_m", cg.a_cg_m},
            {"substrate_cells", cells(cg.substrate)},
            {"slider_cells", cells(cg.slider)},
            {"layout_x", model::layout_name(cg.layout)},
            {"n_substrate", cg.substrate.count()},
            {"n_slider", cg.slider.count()},
            {"n_cg", cg.n_cg},
            {"n_f", cg.n_f},
            {"n_substrate_top", cg.n_substrate_top},
            {"n_fixed", cg.n_fixed},
            {"rho0_kg_m3", cg.rho0},
            {"h0_m", cg.h0_m},
            {"neighbours_in_cutoff", cg.neighbours_in_cutoff},
            {"c_max_m_s", ts.c_max},
            {"dt_s", ts.dt},
            {"auto_dt_s", ts.auto_dt},
            {"courant", ts.courant},
            {"dt_limited_by", ts.limited_by},
            {"omega_spring_rad_s", ts.omega_spring}};
}

std::string model_table(const model::CgModel& cg, const integrate::TimeStep& ts) {
    auto cells = [](const model::BodyLattice& b) {
        return fmt::format("{} x {} x {} = {}", b.cells[0], b.cells[1], b.cells[2], b.count());
    };
    std::string s;
    s += fmt::format("N_atom                 {:.6g}\n", cg.n_atom);
    s += fmt::format("N_l                    {}\n", cg.n_l);
    s += fmt::format("M_CG                   {:.5e} kg\n", cg.m_cg_kg);
    s += fmt::format("a_CG                   {:.6g} um\n", cg.a_cg_m * 1e6);
    s += fmt::format("substrate              {}\n", cells(cg.substrate));
    s += fmt::format("slider                 {}\n", cells(cg.slider));
    s += fmt::format("layout in x            {}\n", model::layout_description(cg.layout));
    s += fmt::format("N_CG                   {}\n", cg.n_cg);
    s += fmt::format("N_f (slider bottom)    {}\n", cg.n_f);
    s += fmt::format("substrate top layer    {}\n", cg.n_substrate_top);
    s += fmt::format("fixed particles        {}\n", cg.n_fixed);
    s += fmt::format("h0                     {:.6g} um\n", cg.h0_m * 1e6);
    s += fmt::format("neighbours in cutoff   {}\n", cg.neighbours_in_cutoff);
    s += fmt::format("c_max (longitudinal)   {:.6g} m/s\n", ts.c_max);
    s += fmt::format("spring frequency       {:.6g} rad/s\n", ts.omega_spring);
    s += fmt::format("dt                     {:.6g} ps (auto: {:.6g} ps)\n", ts.dt * 1e12,
                     ts.auto_dt * 1e12);
    s += fmt::format("Courant number         {:.4g} ({})\n", ts.courant, ts.limited_by);
    return s;
}

}  // namespace tribosph::app
