// A load the contact carries (issue 36; tests/data/contact-sinusoid-small.toml): a slider with a
// sinusoidal face pressed onto a flat substrate by the load alone (drive.spring_axes = "xy").
// - At rest at its balanced height the slider is still the rigid carved lattice: its real contact
//   area A_r against the load equals the bearing-area prediction computed here, independently,
//   from its own height map (surface_slider.csv, which the run writes) with the springs (12) of
//   a spring foundation: the lift at which the pairs within range push with the load, and the
//   surface particles that then have a pair.
// - A load that pulls the slider up (−20 uN) takes it off the substrate: exit 3, the message
//   names the lost contact; a slider started in flight lands under its load and runs on, one
//   started beyond run.max_flight_a_cg stops.
// - The shaped, loaded slider sliding gives the same series on 2 ranks as on 1, and continues
//   across a restart bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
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

// A slider started out of the springs' range is in flight: the load brings it down onto the
// substrate and the run goes on (a hop after a slip is the same motion); started more than
// run.max_flight_a_cg beyond the range, it has left: exit 3 at the first check.
TEST(ContactRun, ASliderInFlightLandsAndOneBeyondTheFlightBoundStops) {
    TempDir tmp;
    const std::string start =
        " --quiet --set load.normal_load_uN=1.0"
        " --set 'drive.slider_start_height=\"lattice\"'"
        " --set run.steps=5000 --set run.output_every=50";
    const fs::path landed = tmp.work / "landed";
    const Result r = run_tribosph(
        "run " + quote(kContact) + " --out " + quote(landed) + start + " --set model.gap_a_cg=1.5",
        tmp.io, "landed");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto t = io::read_csv_table(landed / "timeseries.csv");
    const auto& contacts = t.column("contact_particles");
    EXPECT_EQ(contacts.front(), 0.0);  // 0.29 a_CG beyond the range h0 = 1.21 a_CG
    EXPECT_GT(contacts.back(), 0.0);   // landed
    EXPECT_GT(t.column("F_nor_N").back(), 0.0);

    const Result left =
        run_tribosph("run " + quote(kContact) + " --out " + quote(tmp.work / "left") + start +
                         " --set model.gap_a_cg=2.5",
                     tmp.io, "left");
    EXPECT_EQ(left.status, 3) << left.err;
    EXPECT_TRUE(Contains(left.err, "the slider lost all contact with the substrate"));
    EXPECT_TRUE(Contains(left.err, "run.max_flight_a_cg = 1"));
}

// Impacts (item 5 of issue 36): the sinusoidal slider, its lattice aligned, driven at 100 m/s
// over a sinusoidal substrate (crests 5.13 um apart, 0.6 um high), held in z by its load and
// the interface alone: the crests meet, the contact comes and goes (the slider hops). With the
// dissipation (10) taken at v^{n+1} (run.damping = "implicit") the energy budget closes to 1e-4
// at the fixed step of C = 0.7 (2.5e-5 over 100 um) and to better than the step's square at half
// of it (3.7e-6): the impacts need no smaller step. (The default "lagged" damping closes to
// 1.5e-4 and 6.4e-5 here, first order; without damping 3.4e-5 and 4.6e-6; docs/geometry.md.)
TEST(ContactRun, ImpactsOfTwoShapedFacesAt100MsCloseTheEnergyBudget) {
    TempDir tmp;
    double errors[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
        const fs::path out = tmp.work / ("impacts" + std::to_string(k));
        const Result r = run_tribosph(
            "run " + quote(kContact) + " --out " + quote(out) +
                " --quiet --set run.steps=0 --set run.sliding_um=100 --set run.output_every=50"
                " --set drive.velocity_m_s=100 --set 'drive.slider_initial_velocity=\"drive\"'"
                " --set 'drive.spring_axes=\"x\"' --set slider.lattice_angle_deg=0.0"
                " --set 'run.damping=\"implicit\"' --set 'substrate.shape=\"sinusoid\"'"
                " --set substrate.shape_amplitude_um=0.6 --set substrate.shape_wavelength_x_um=5.13"
                " --set run.courant=" +
                std::string(k == 0 ? "0.7" : "0.35"),
            tmp.io, "impacts");
        ASSERT_EQ(r.status, 0) << r.err;
        const auto t = io::read_csv_table(out / "timeseries.csv");
        const auto& contacts = t.column("contact_particles");
        const auto [fewest, most] = std::minmax_element(contacts.begin(), contacts.end());
        EXPECT_LT(*fewest + 5.0, *most);  // the crests meet and part
        const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
        errors[k] = std::abs(summary.at("energy_balance_error").get<double>());
        std::printf("[ impacts ] C = %s: contact particles %g..%g, energy balance error %.3g\n",
                    k == 0 ? "0.7" : "0.35", *fewest, *most, errors[k]);
    }
    EXPECT_LT(errors[0], 1e-4);
    EXPECT_LT(errors[1], errors[0] / 4.0);  // at least second order in the step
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
