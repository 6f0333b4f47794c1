#pragma once

#include "analysis/analysis_options.hpp"
#include "forces/force_params.hpp"
#include "integrate/run_params.hpp"
#include "model/model_params.hpp"
#include "neighbors/neighbor_params.hpp"
#include "parallel/parallel_params.hpp"
#include "sph/sph_params.hpp"

namespace tribosph::config {

/// The whole configuration: one typed parameter struct per module, each owning its TOML
/// section. Defaults are the paper's values (SPEC §7, §9).
struct Config {
    model::MaterialParams material;
    model::ModelParams model;
    model::BodyParams slider{true};
    model::BodyParams substrate;
    sph::SphParams sph;
    forces::DriveParams drive;
    forces::InterfaceParams interface;
    forces::LoadParams load;
    integrate::RunParams run;
    neighbors::NeighborParams neighbors;
    parallel::ParallelParams parallel;
    analysis::AnalysisOptions analysis;

    /// Calls f(section_name, params) for every section, in file order.
    template <class F>
    void visit_sections(F&& f) {
        f("material", material);
        f("model", model);
        f("slider", slider);
        f("substrate", substrate);
        f("sph", sph);
        f("drive", drive);
        f("interface", interface);
        f("load", load);
        f("run", run);
        f("neighbors", neighbors);
        f("parallel", parallel);
        f("analysis", analysis);
    }
};

}  // namespace tribosph::config
