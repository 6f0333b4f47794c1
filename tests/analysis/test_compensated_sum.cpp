// Compensated (Neumaier) summation of the observables: the result does not depend on the order
// of the terms to within about one rounding, where a plain sum loses the small terms entirely.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "analysis/compensated_sum.hpp"

namespace tribosph::analysis {
namespace {

TEST(CompensatedSum, KeepsTermsBelowTheRoundingOfTheTotal) {
    CompensatedSum s;
    double plain = 0;
    for (const double x : {1e16, 1.0, -1e16, 1.0, 1e16, 1.0, -1e16}) {
        s.add(x);
        plain += x;
    }
    EXPECT_EQ(s.value(), 3.0);
    EXPECT_NE(plain, 3.0);  // what the plain sum gives instead
}

TEST(CompensatedSum, OrderOfTermsDoesNotMatter) {
    // Like the kinetic energy of a sliding body: 100 000 large equal terms and small
    // fluctuations whose sum is what the energy budget looks at.
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 1e-9);
    std::vector<double> terms(100000);
    for (double& t : terms) t = 1.0 + noise(rng);
    auto total = [](const std::vector<double>& v) {
        CompensatedSum s;
        for (const double x : v) s.add(x);
        return s.value();
    };
    const double forward = total(terms);
    std::shuffle(terms.begin(), terms.end(), rng);
    EXPECT_NEAR(total(terms), forward, 2e-16 * forward);
    std::reverse(terms.begin(), terms.end());
    EXPECT_NEAR(total(terms), forward, 2e-16 * forward);
}

}  // namespace
}  // namespace tribosph::analysis
