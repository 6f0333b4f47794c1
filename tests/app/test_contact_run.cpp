// A load the contact carries (issue 36; tests/data/contact-sinusoid-small.toml): a slider with a
// sinusoidal face pressed onto a flat substrate by the load alone (drive.spring_axes = "xy").
// - At rest at its balanced height the slider is still the rigid carved lattice: its real contact
//   area A_r against the load equals the bearing-area prediction computed here, independently,
//   from its own height map (surface_slider.csv, which the run writes) with the springs (12) of
//   a spring foundation: the lift at which the pairs within range push with the load, and the
//   surface particles that then have a pair.
// - A load that pulls the slider up (−20 uN) takes it off the substrate: exit 3, the message
//   names the lost contact.
// - The shaped, loaded slider sliding gives the same series on 2 ranks as on 1, and continues
//   across a restart bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/csv_table.hpp"
#include "run_dir_helpers.hpp"

namespace tribosph::e2e {
namespace {

const fs::path kContact = fs::path(TRIBOSPH_SOURCE_DIR) / "tests/data/contact-sinusoid-small.toml";

constexpr double kA = 0.855e-6;  // a_CG
constexpr double kEta = 1.2, kRho0 = 7860.0;
constexpr double kK = 0.051, kKz = 0.1 * 20.0 * kK;  // k_z = 0.1 k_x, k_x = 20 K

/// The bearing-area model of the rigid slider on the substrate's flat top layer: each surface
/// particle c (column (x_c, y_c), lowest layer k_c) at z_c + δ against the top layer's particles
/// within h0 (the pair smoothing length at the initial density), on the periodic track.
struct Bearing {
    std::vector<double> x, y, z;
    double h0 = 0;

    explicit Bearing(const fs::path& relief) {
        const double mass = 2.0 * 27e9 * 55.845e-3 / 6.02214076e23;
        h0 = kEta * std::cbrt(mass / kRho0);
        const auto t = io::read_csv_table(relief);
        const auto &xs = t.column("x_um"), &ys = t.column("y_um"), &s = t.column("relief_um");
        for (std::size_t c = 0; c < xs.size(); ++c) {
            const double depth = -s[c] * 1e-6 / kA;
            const double k = std::max(0.0, std::ceil(depth - 0.5 - 1e-9));
            x.push_back(0.4275e-6 + xs[c] * 1e-6);
            y.push_back(ys[c] * 1e-6);
            z.push_back((1.0 + k) * kA);  // above the top layer: the gap a_CG, k layers up
        }
    }
    /// Calls pair(c, dx, dy, dz) for the pairs of surface particle c within h0 at lift δ.
    template <class F>
    void pairs(double lift, F&& pair) const {
        const double track = 12 * kA;
        for (std::size_t c = 0; c < x.size(); ++c)
            for (int i = 0; i < 12; ++i)
                for (int j = 0; j < 6; ++j) {
                    double dx = x[c] - (i + 0.5) * kA;
                    dx -= track * std::round(dx / track);
                    const double dy = y[c] - (j + 0.5) * kA, dz = z[c] + lift;
                    if (std::sqrt(dx * dx + dy * dy + dz * dz) < h0) pair(c, dx, dy, dz);
                }
    }
    double normal_force(double lift) const {
        double f = 0;
        pairs(lift, [&](std::size_t, double dx, double dy, double dz) {
            const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
            f += kKz * (h0 - r) / r * dz;
        });
        return f;
    }
    /// The surface particles with a pair at the lift where the springs carry `load`.
    long contact_particles(double load) const {
        double lo = -0.5 * kA, hi = h0;
        for (int n = 0; n < 200; ++n) {
            const double mid = 0.5 * (lo + hi);
            (normal_force(mid) > load ? lo : hi) = mid;
        }
        std::vector<bool> touching(x.size(), false);
        pairs(0.5 * (lo + hi), [&](std::size_t c, double, double, double) { touching[c] = true; });
        return static_cast<long>(std::count(touching.begin(), touching.end(), true));
    }
};

TEST(ContactRun, RealContactAreaAgainstLoadIsTheBearingArea) {
    TempDir tmp;
    long previous = 0;
    for (const double load_uN : {0.005, 0.02, 0.08, 0.3}) {
        const fs::path out = tmp.work / ("L" + std::to_string(load_uN));
        const Result r =
            run_tribosph("run " + quote(kContact) + " --out " + quote(out) +
                             " --quiet --set load.normal_load_uN=" + std::to_string(load_uN),
                         tmp.io, out.filename().string());
        ASSERT_EQ(r.status, 0) << r.err;
        const auto t = io::read_csv_table(out / "timeseries.csv");
        const double area = t.column("contact_area_m2")[0];
        const auto particles = static_cast<long>(t.column("contact_particles")[0]);
        const Bearing bearing(out / "surface_slider.csv");
        const long predicted = bearing.contact_particles(load_uN * 1e-6);
        std::printf(
            "[ contact ] L = %.2f uN: A_r = %ld particles (%.4g um^2), bearing area %ld; "
            "F_nor %.4g uN\n",
            load_uN, particles, area * 1e12, predicted, t.column("F_nor_N")[0] * 1e6);
        EXPECT_EQ(particles, predicted) << load_uN;
        EXPECT_NEAR(area, static_cast<double>(particles) * kA * kA, 1e-9 * area);
        EXPECT_NEAR(t.column("F_nor_N")[0], load_uN * 1e-6, 1e-6 * load_uN * 1e-6);  // balanced
        EXPECT_NEAR(t.column("contact_pressure_Pa")[0], load_uN * 1e-6 / area, 1e-9 * load_uN);
        EXPECT_GE(particles, previous);  // the contact grows with the load
        previous = particles;
    }
    EXPECT_GT(previous, 8);  // 0.3 uN presses more than the first particles into contact
}

TEST(ContactRun, ASliderPulledOffTheSubstrateStopsTheRun) {
    TempDir tmp;
    const fs::path out = tmp.work / "thrown";
    const Result r = run_tribosph("run " + quote(kContact) + " --out " + quote(out) +
                                      " --quiet --set load.normal_load_uN=-20.0"
                                      " --set 'drive.slider_start_height=\"lattice\"'"
                                      " --set run.steps=2000",
                                  tmp.io, "thrown");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(Contains(r.err, "the slider lost all contact with the substrate"));
    EXPECT_TRUE(Contains(r.err, "drive.spring_axes = \"xy\""));
}

#ifdef TRIBOSPH_MPIEXEC
TEST(ContactRun, ASlidingShapedSliderOnTwoRanksAndAcrossARestart) {
    TempDir tmp;
    const std::string sliding =
        " --quiet --set drive.velocity_m_s=1.0 --set "
        "'drive.slider_initial_velocity=\"drive\"' --set run.steps=150 --set "
        "'analysis.window_start=\"fixed\"'";
    const fs::path one = tmp.work / "np1", two = tmp.work / "np2", split = tmp.work / "split";
    ASSERT_EQ(
        run_tribosph("run " + quote(kContact) + " --out " + quote(one) + sliding, tmp.io, "np1")
            .status,
        0);
    const Result r = run_tribosph(
        "run " + quote(kContact) + " --out " + quote(two) + sliding, tmp.io, "np2",
        "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=detect_leaks=0 " +
            quote(TRIBOSPH_MPIEXEC) + " --oversubscribe -np 2");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_series(one / "timeseries.csv", two / "timeseries.csv", 1e-10,
                       {{"F_fri_spring_N", 1e-8}, {"W_drive_J", 1e-8}, {"E_int_J", 1e-8}});
    ASSERT_EQ(run_tribosph("run " + quote(kContact) + " --out " + quote(split) + sliding +
                               " --set run.steps=70",
                           tmp.io, "first")
                  .status,
              0);
    ASSERT_EQ(run_tribosph("run --restart " + quote(split) + " --quiet --set run.steps=150", tmp.io,
                           "rest")
                  .status,
              0);
    EXPECT_EQ(read_text(one / "timeseries.csv"), read_text(split / "timeseries.csv"));
    const auto summary = nlohmann::json::parse(read_text(one / "summary.json"));
    EXPECT_GT(summary["mean_contact_area_m2"].get<double>(), 0.0);
}
#endif

}  // namespace
}  // namespace tribosph::e2e
