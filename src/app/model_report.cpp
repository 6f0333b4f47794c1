#include "app/model_report.hpp"

#include <fmt/format.h>

#include <cmath>

namespace tribosph::app {
namespace {

const model::BodyModel& body_of(const model::CgModel& cg, std::size_t b) {
    return b == 0 ? cg.substrate : cg.slider;
}

/// What a body is made of, in words: "Fe (bcc, the [material] section)" or the material's name.
std::string material_text(const model::BodyModel& b, const std::string& name) {
    return fmt::format("{} ({})", name, model::lattice_name(b.material.lattice));
}

}  // namespace

nlohmann::json model_json(const model::CgModel& cg, const integrate::TimeStep& ts,
                          const std::array<std::string, 2>& materials) {
    auto cells = [](const model::BodyModel& b) {
        return nlohmann::json{b.cells[0], b.cells[1], b.cells[2]};
    };
    nlohmann::json bodies;
    for (std::size_t b = 0; b < 2; ++b) {
        const model::BodyModel& body = body_of(cg, b);
        bodies[b == 0 ? "substrate" : "slider"] = {
            {"material", materials[b]},
            {"lattice", model::lattice_name(body.material.lattice)},
            {"n_l", body.n_l},
            {"a_m", body.a_m},
            {"a_cg_m", body.a_cg_m},
            {"m_cg_kg", body.m_cg_kg},
            {"rho0_kg_m3", body.rho0},
            {"lattice_density_kg_m3", body.m_cg_kg / std::pow(body.a_cg_m, 3)},
            {"h0_m", body.h0_m},
            {"cells", cells(body)},
            {"lattice_angle_deg", body.angle_rad * 180.0 / 3.14159265358979323846},
            {"particles", body.count()},
            {"layer_particles", body.layer_count()},
            {"neighbours_in_cutoff", body.neighbours_in_cutoff},
            {"c_longitudinal_m_s", ts.c_longitudinal[b]},
            {"c_shear_m_s", ts.c_shear[b]},
            {"dt_limit_s", ts.dt_limit[b]}};
    }
    // The top-level numbers of one body are the substrate's (the paper's bodies are alike).
    return {{"n_atom", cg.n_atom},
            {"n_l", cg.substrate.n_l},
            {"m_cg_kg", cg.substrate.m_cg_kg},
            {"a_cg_m", cg.a_cg_m},
            {"substrate_cells", cells(cg.substrate)},
            {"slider_cells", cells(cg.slider)},
            {"bodies", bodies},
            {"layout_x", model::layout_name(cg.layout)},
            {"n_substrate", cg.substrate.count()},
            {"n_slider", cg.slider.count()},
            {"n_cg", cg.n_cg},
            {"n_f", cg.n_f},
            {"n_substrate_top", cg.n_substrate_top},
            {"n_fixed", cg.n_fixed},
            {"rho0_kg_m3", cg.substrate.rho0},
            {"h0_m", cg.h0_max_m},
            {"neighbours_in_cutoff", cg.substrate.neighbours_in_cutoff},
            {"c_max_m_s", ts.c_max},
            {"dt_s", ts.dt},
            {"auto_dt_s", ts.auto_dt},
            {"courant", ts.courant},
            {"dt_limited_by", ts.limited_by},
            {"omega_spring_rad_s", ts.omega_spring}};
}

std::string model_table(const model::CgModel& cg, const integrate::TimeStep& ts,
                        const std::array<std::string, 2>& materials) {
    std::string s;
    s += fmt::format("N_atom                 {:.6g}\n", cg.n_atom);
    s += fmt::format("{:<23}{:<24}{}\n", "", "substrate", "slider");
    const auto row = [&](const char* name, auto&& value) {
        s += fmt::format("{:<23}{:<24}{}\n", name, value(cg.substrate, 0), value(cg.slider, 1));
    };
    row("material",
        [&](const model::BodyModel& b, std::size_t k) { return material_text(b, materials[k]); });
    row("N_l", [](const model::BodyModel& b, std::size_t) { return fmt::format("{}", b.n_l); });
    row("a_CG", [](const model::BodyModel& b, std::size_t) {
        return fmt::format("{:.6g} um", b.a_cg_m * 1e6);
    });
    row("M_CG",
        [](const model::BodyModel& b, std::size_t) { return fmt::format("{:.5e} kg", b.m_cg_kg); });
    row("rho0 (lattice)", [](const model::BodyModel& b, std::size_t) {
        return fmt::format("{:.5g} ({:.5g}) kg/m3", b.rho0, b.m_cg_kg / std::pow(b.a_cg_m, 3));
    });
    row("cells", [](const model::BodyModel& b, std::size_t) {
        return fmt::format("{} x {} x {}", b.cells[0], b.cells[1], b.cells[2]);
    });
    row("lattice angle", [](const model::BodyModel& b, std::size_t) {
        return fmt::format("{:.6g} deg", b.angle_rad * 180.0 / 3.14159265358979323846);
    });
    row("particles (per layer)", [](const model::BodyModel& b, std::size_t) {
        return fmt::format("{} ({})", b.count(), b.layer_count());
    });
    row("h0", [](const model::BodyModel& b, std::size_t) {
        return fmt::format("{:.6g} um", b.h0_m * 1e6);
    });
    row("neighbours in cutoff", [](const model::BodyModel& b, std::size_t) {
        return fmt::format("{}", b.neighbours_in_cutoff);
    });
    row("c_L, c_shear", [&](const model::BodyModel&, std::size_t k) {
        return fmt::format("{:.6g}, {:.6g} m/s", ts.c_longitudinal[k], ts.c_shear[k]);
    });
    row("dt limit", [&](const model::BodyModel&, std::size_t k) {
        return fmt::format("{:.6g} ps", ts.dt_limit[k] * 1e12);
    });
    s += fmt::format("layout in x            {}\n", model::layout_description(cg.layout));
    s += fmt::format("N_CG                   {}\n", cg.n_cg);
    s += fmt::format("N_f (slider bottom)    {}\n", cg.n_f);
    s += fmt::format("substrate top layer    {}\n", cg.n_substrate_top);
    s += fmt::format("fixed particles        {}\n", cg.n_fixed);
    s += fmt::format("c_max (longitudinal)   {:.6g} m/s\n", ts.c_max);
    s += fmt::format("spring frequency       {:.6g} rad/s\n", ts.omega_spring);
    s += fmt::format("dt                     {:.6g} ps (auto: {:.6g} ps)\n", ts.dt * 1e12,
                     ts.auto_dt * 1e12);
    s += fmt::format("Courant number         {:.4g} ({})\n", ts.courant, ts.limited_by);
    return s;
}

}  // namespace tribosph::app
