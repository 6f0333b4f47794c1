#pragma once

#include <string>

#include "config/key_constraint.hpp"

namespace tribosph::analysis {

/// [analysis]: how summary.json reads a time series (docs/outputs.md "Steady window and error
/// bars"). It changes no trajectory, only the analysis, so it may change on restart and `tribosph
/// analyze DIR` applies DIR/config.toml's values.
struct AnalysisOptions {
    std::string window_start = "one_a_cg";
    double window_start_um = 0.0;
    long min_blocks = 10;
    double block_correlation_times = 8.0;
    double steady_energy_tolerance = 0.05;
    double near_zero_F_nor_fraction = 0.1;

    template <class Visitor>
    void visit(Visitor& v) {
        using config::Range;
        v.choice("window_start", window_start, {"one_a_cg", "mser", "fixed"},
                 "where the steady window starts [choice]: \"one_a_cg\" one a_CG of sliding after "
                 "the start (SPEC section 6), \"mser\" where the start transient of the period "
                 "means of the CoF and of the stored energy ends by the MSER rule (from one a_CG "
                 "on), \"fixed\" at analysis.window_start_um");
        v.number("window_start_um", window_start_um, Range::non_negative, "um",
                 "the window's start in sliding distance, for window_start = \"fixed\"");
        v.integer("min_blocks", min_blocks, 2, "1",
                  "fewest batch-mean blocks for an error bar: below it every interval and standard "
                  "error is null");
        v.number("block_correlation_times", block_correlation_times, Range::positive, "1",
                 "k: a block holds 1 + ceil(k (tau - 1/2)) periods, tau the longest integrated "
                 "autocorrelation time of the period means the intervals are formed from (the "
                 "CoF's, and the residuals of the two ratio estimators; 1/2 when independent); "
                 "k = 8 gives 94 % coverage of the 95 % interval on AR(1) signals (6: 92 %, 2: "
                 "87 %)");
        v.number("steady_energy_tolerance", steady_energy_tolerance, Range::positive, "1",
                 "steady_energy holds when what stays stored per a_CG over the window is at most "
                 "this fraction of the energy that flows through it per a_CG");
        v.number("near_zero_F_nor_fraction", near_zero_F_nor_fraction, Range::non_negative, "1",
                 "F_nor_near_zero holds where F_nor's minimum over the window falls below this "
                 "fraction of its mean: the CoF signal (15) then passes near a pole, its mean is "
                 "carried by a few spikes and mean_cof gets no interval (quote ratio_of_means_cof "
                 "or drive_cof)");
    }
};

}  // namespace tribosph::analysis
