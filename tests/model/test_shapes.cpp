// Shaped surfaces (issue 36, docs/geometry.md): the lattice carved by a body's relief. A flat
// shape leaves the block as it was; a spherical cap keeps and removes as many particles as its
// volumes hold cells; the self-affine generator gives the rms height asked for and the power law
// of its spectrum for three Hurst exponents; a height-map file of a sinusoid carves the same body
// as the sinusoid; a body too thin anywhere, a shape parameter out of range and a map that is
// unreadable or does not cover the face are bad input.
#include <fftw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "model/cg_model.hpp"
#include "model/relief.hpp"

namespace tribosph::model {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kA = 0.855e-6;  // a_CG of the paper's iron at N_l = 3000

/// The paper's bodies with the slider `nx` × `ny` × `nz` cells.
config::Config slider_of(long nx, long ny, long nz) {
    config::Config c;
    c.model.slider_um = {nx * 0.855, ny * 0.855, nz * 0.855};
    c.model.substrate_um = {std::max(60L, nx) * 0.855, std::max(20L, ny) * 0.855, 10 * 0.855};
    return c;
}

TEST(Shapes, AFlatShapeKeepsTheBlock) {
    const CgModel cg = build_cg_model(config::Config{});
    EXPECT_FALSE(cg.slider.columns.has_value());
    EXPECT_FALSE(cg.substrate.columns.has_value());
    EXPECT_TRUE(cg.slider.relief.flat());
    EXPECT_EQ(cg.n_cg, 16000);
}

TEST(Shapes, ASphericalCapHoldsItsVolumeInCells) {
    // R = 30 a_CG on a 30 × 30 × 14 slider: the relief R − sqrt(R² − r²) is 8.8 a deep at the
    // corners. The cells the carve keeps and removes against the volumes over a_CG³, the volume
    // removed integrated on a grid 16 times finer than the lattice.
    config::Config c = slider_of(30, 30, 14);
    c.slider.shape.shape = "sphere";
    c.slider.shape.radius_um = 30 * 0.855;
    const CgModel cg = build_cg_model(c);
    const double R = 30 * kA, L = 30 * kA, H = 14 * kA;
    double removed = 0.0;
    const int fine = 30 * 16;
    for (int i = 0; i < fine; ++i)
        for (int j = 0; j < fine; ++j) {
            const double x = (i + 0.5) * L / fine - L / 2, y = (j + 0.5) * L / fine - L / 2;
            removed += (R - std::sqrt(R * R - x * x - y * y)) * (L / fine) * (L / fine);
        }
    const double cells_removed = removed / (kA * kA * kA);
    const double cells_kept = (L * L * H - removed) / (kA * kA * kA);
    const long kept = cg.slider.count(), gone = 30 * 30 * 14 - kept;
    std::printf("[ shapes ] sphere R = 30 a: kept %ld (volume %.1f cells), removed %ld (%.1f)\n",
                kept, cells_kept, gone, cells_removed);
    EXPECT_NEAR(static_cast<double>(kept) / cells_kept, 1.0, 0.01);
    EXPECT_NEAR(static_cast<double>(gone) / cells_removed, 1.0, 0.01);
    // One surface particle a column, the apex column's at the block's bottom.
    EXPECT_EQ(cg.n_f, 900);
    const BodyColumns& cols = *cg.slider.columns;
    long at_bottom = 0;
    for (std::size_t k = 0; k < cols.size(); ++k) at_bottom += cols.k_lo[k] == 0;
    EXPECT_GT(at_bottom, 0);
    EXPECT_LT(at_bottom, 100);
}

/// The radially averaged power spectrum of an nx × ny periodic field of spacings dx, dy, in
/// logarithmic bins of |q| between q_lo and q_hi: (log q, log C) of each non-empty bin.
std::vector<std::pair<double, double>> radial_psd(const std::vector<double>& h, std::size_t nx,
                                                  std::size_t ny, double dx, double dy, double q_lo,
                                                  double q_hi, int bins) {
    const std::size_t half = nx / 2 + 1;
    std::vector<std::complex<double>> out(ny * half);
    std::vector<double> in(h);
    fftw_plan plan =
        fftw_plan_dft_r2c_2d(static_cast<int>(ny), static_cast<int>(nx), in.data(),
                             reinterpret_cast<fftw_complex*>(out.data()), FFTW_ESTIMATE);
    fftw_execute(plan);
    fftw_destroy_plan(plan);
    std::vector<double> sum(bins, 0.0), count(bins, 0.0);
    for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < half; ++i) {
            const double mj = j <= ny / 2 ? double(j) : double(j) - double(ny);
            const double q = std::hypot(2 * kPi * double(i) / (nx * dx), 2 * kPi * mj / (ny * dy));
            if (q < q_lo || q >= q_hi) continue;
            const int b = static_cast<int>(bins * std::log(q / q_lo) / std::log(q_hi / q_lo));
            sum[b] += std::norm(out[j * half + i]), count[b] += 1.0;
        }
    std::vector<std::pair<double, double>> psd;
    for (int b = 0; b < bins; ++b)
        if (count[b] > 0) {
            const double q = q_lo * std::pow(q_hi / q_lo, (b + 0.5) / bins);
            psd.emplace_back(std::log(q), std::log(sum[b] / count[b]));
        }
    return psd;
}

TEST(Shapes, SelfAffineSurfacesHaveTheirRmsAndSpectrum) {
    // 256 × 256 points of 0.25 um, wavelengths 1 … 32 um: the spectrum ∝ q^−2(1+H) between the
    // cutoffs (the slope of log C against log q fitted over 12 bins), nothing outside them, the
    // rms as asked; three seeds give three surfaces, one seed one.
    const std::size_t n = 256;
    const double d = 0.25e-6, l_min = 1e-6, l_max = 32e-6;
    for (const double hurst : {0.3, 0.6, 0.9}) {
        SCOPED_TRACE(hurst);
        const std::vector<double> h =
            self_affine_heights(n, n, d, d, hurst, 0.4e-6, l_min, l_max, 7);
        double mean = 0, square = 0;
        for (const double v : h) mean += v;
        mean /= double(h.size());
        for (const double v : h) square += (v - mean) * (v - mean);
        EXPECT_NEAR(mean, 0.0, 1e-12 * 0.4e-6);
        EXPECT_NEAR(std::sqrt(square / double(h.size())), 0.4e-6, 1e-9 * 0.4e-6);
        const auto psd =
            radial_psd(h, n, n, d, d, 2 * kPi / l_max * 1.2, 2 * kPi / l_min * 0.9, 12);
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (const auto& [x, y] : psd) sx += x, sy += y, sxx += x * x, sxy += x * y;
        const double k = double(psd.size());
        const double slope = (k * sxy - sx * sy) / (k * sxx - sx * sx);
        std::printf("[ shapes ] H = %.1f: PSD slope %.3f against %.3f\n", hurst, slope,
                    -2 * (1 + hurst));
        EXPECT_NEAR(slope, -2 * (1 + hurst), 0.1);
        // Beyond the cutoffs: no power.
        const auto outside = radial_psd(h, n, n, d, d, 2 * kPi / l_min * 1.2, 2 * kPi / (2 * d), 4);
        for (const auto& [x, y] : outside) EXPECT_LT(y, psd.front().second - 20.0);
        EXPECT_NE(h, self_affine_heights(n, n, d, d, hurst, 0.4e-6, l_min, l_max, 8));
        EXPECT_EQ(h, self_affine_heights(n, n, d, d, hurst, 0.4e-6, l_min, l_max, 7));
    }
}

TEST(Shapes, AHeightMapOfASinusoidCarvesTheSameBody) {
    // The sinusoid A (cos(2 pi x / lx) cos(2 pi y / ly) − 1), A = 1.2 um, lx = ly = 8.55 um, on a
    // 20 × 20 × 10 slider, and the same relief (heights toward the substrate: A cos cos) written
    // to a CSV map at a_CG / 16 and read back: every column keeps the same layers.
    config::Config sine = slider_of(20, 20, 10);
    sine.slider.shape.shape = "sinusoid";
    sine.slider.shape.amplitude_um = 1.2;
    sine.slider.shape.wavelength_x_um = sine.slider.shape.wavelength_y_um = 8.55;
    const auto path = std::filesystem::temp_directory_path() / "tribosph_sinusoid_map.csv";
    {
        std::ofstream out(path);
        const double spacing = 0.855 / 16;
        for (int j = 0; j <= 20 * 16; ++j) {
            for (int i = 0; i <= 20 * 16; ++i)
                out << (i ? "," : "")
                    << 1.2 * std::cos(2 * kPi * i * spacing / 8.55) *
                           std::cos(2 * kPi * j * spacing / 8.55);
            out << "\n";
        }
    }
    config::Config file = slider_of(20, 20, 10);
    file.slider.shape.shape = "file";
    file.slider.shape.file = path.string();
    file.slider.shape.file_spacing_um = 0.855 / 16;
    const CgModel a = build_cg_model(sine), b = build_cg_model(file);
    ASSERT_TRUE(a.slider.columns && b.slider.columns);
    EXPECT_EQ(a.slider.columns->k_lo, b.slider.columns->k_lo);
    EXPECT_EQ(a.slider.count(), b.slider.count());
    EXPECT_LT(a.slider.count(), 4000);  // something was carved
    // A map that does not reach the face's last cell centre is bad input naming the file.
    file.slider.shape.file_spacing_um = 0.855 / 32;
    try {
        build_cg_model(file);
        FAIL() << "a map of half the face was accepted";
    } catch (const config::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("slider.shape_file_spacing_um"), std::string::npos);
    }
    std::filesystem::remove(path);
}

TEST(Shapes, BadShapesAreNamed) {
    const auto error_of = [](const config::Config& c) {
        const auto e = geometry_error(c);
        return e ? e->key + ": " + e->message : std::string();
    };
    config::Config c;
    c.slider.shape.shape = "sphere";
    c.slider.shape.radius_um = 9.0;  // deeper than the 8.55 um slider at its corners
    EXPECT_NE(error_of(c).find("slider.shape: shape = \"sphere\" leaves the slider 0 of its 10"),
              std::string::npos)
        << error_of(c);
    c = config::Config{};
    c.substrate.shape.shape = "self_affine";
    c.substrate.shape.hurst = 1.5;
    EXPECT_NE(error_of(c).find("substrate.shape_hurst"), std::string::npos) << error_of(c);
    c.substrate.shape.hurst = 0.7;
    c.substrate.shape.wavelength_min_um = 1.0;  // below 2 a_CG
    EXPECT_NE(error_of(c).find("substrate.shape_wavelength_min_um"), std::string::npos);
    c = config::Config{};
    c.slider.shape.shape = "file";
    c.slider.shape.file = "/no/such/map.npy";
    EXPECT_NE(error_of(c).find("/no/such/map.npy: height map: cannot read"), std::string::npos)
        << error_of(c);
    EXPECT_NE(error_of(c).find("slider.shape_file"), std::string::npos);
}

}  // namespace
}  // namespace tribosph::model
