#pragma once

#include <cmath>

namespace tribosph::analysis {

/// Neumaier's compensated summation: the sum of n terms with an error of about one rounding of
/// the result instead of up to n. The observables need it because the energy budget takes
/// differences of totals: at 432 000 particles the kinetic energy (1e-7 J, mostly the slider's
/// rigid motion) changes by 1e-15 J over a run, below the rounding of a plain sum, which then
/// depended on the order of the terms (and so on the number of MPI ranks).
struct CompensatedSum {
    double sum = 0.0, compensation = 0.0;

    void add(double x) {
        const double t = sum + x;
        compensation += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
        sum = t;
    }
    /// Another compensated sum's terms: its sum as a term, its compensation added to ours.
    void add(const CompensatedSum& other) {
        add(other.sum);
        compensation += other.compensation;
    }
    double value() const { return sum + compensation; }
};

}  // namespace tribosph::analysis
