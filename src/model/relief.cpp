#include "model/relief.hpp"

#include <fftw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <random>

#include "config/config_error.hpp"
#include "io/height_map_file.hpp"

namespace tribosph::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void bad_shape(const std::string& body, const char* key, double value,
                            const std::string& allowed) {
    const std::string name = body + "." + key;
    throw ShapeError(name, fmt::format("{} = {}: {}", name, value, allowed));
}

/// The grid's values shifted so that their largest is 0 (the relief of the highest point).
std::vector<double> below_top(std::vector<double> v) {
    const double top = *std::max_element(v.begin(), v.end());
    for (double& x : v) x -= top;
    return v;
}

}  // namespace

std::vector<double> self_affine_heights(std::size_t nx, std::size_t ny, double dx, double dy,
                                        double hurst, double rms, double wavelength_min,
                                        double wavelength_max, long seed) {
    const std::size_t half = nx / 2 + 1;
    std::vector<std::complex<double>> spectrum(ny * half);
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const auto phase = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 * kPi; };
    const double q_min = 2.0 * kPi / wavelength_max, q_max = 2.0 * kPi / wavelength_min;
    const double lx = static_cast<double>(nx) * dx, ly = static_cast<double>(ny) * dy;
    for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < half; ++i) {
            const double mj = j <= ny / 2 ? static_cast<double>(j)
                                          : static_cast<double>(j) - static_cast<double>(ny);
            const double qx = 2.0 * kPi * static_cast<double>(i) / lx, qy = 2.0 * kPi * mj / ly;
            const double q = std::hypot(qx, qy);
            const double phi = phase();  // drawn for every mode: the seed's phases do not
                                         // depend on the cutoffs
            if (q < q_min || q > q_max || q == 0.0) continue;
            spectrum[j * half + i] = std::polar(std::pow(q, -(1.0 + hurst)), phi);
        }
    // The columns i = 0 (and i = nx/2 for even nx) of a real field's half spectrum are their own
    // conjugate mirror along y: keep one of each pair of modes, its mirror the conjugate.
    for (const std::size_t i : {std::size_t{0}, nx % 2 == 0 ? nx / 2 : std::size_t{0}})
        for (std::size_t j = 1; j < ny; ++j)
            if (j > ny - j)
                spectrum[j * half + i] = std::conj(spectrum[(ny - j) * half + i]);
            else if (j == ny - j)
                spectrum[j * half + i] = spectrum[j * half + i].real();
    spectrum[0] = 0.0;
    if (nx % 2 == 0) spectrum[nx / 2] = spectrum[nx / 2].real();
    std::vector<double> heights(nx * ny);
    fftw_plan plan = fftw_plan_dft_c2r_2d(static_cast<int>(ny), static_cast<int>(nx),
                                          reinterpret_cast<fftw_complex*>(spectrum.data()),
                                          heights.data(), FFTW_ESTIMATE);
    fftw_execute(plan);
    fftw_destroy_plan(plan);
    double mean = 0.0, square = 0.0;
    for (const double h : heights) mean += h;
    mean /= static_cast<double>(heights.size());
    for (double& h : heights) h -= mean, square += h * h;
    const double now = std::sqrt(square / static_cast<double>(heights.size()));
    if (now > 0.0)
        for (double& h : heights) h *= rms / now;
    return heights;
}

Relief Relief::make(const ShapeParams& p, const std::string& body, double lx, double ly,
                    double a_cg) {
    Relief r;
    if (p.shape == "sphere") {
        r.kind_ = Kind::sphere;
        r.cx_ = 0.5 * lx, r.cy_ = 0.5 * ly, r.radius_ = p.radius_um * 1e-6;
    } else if (p.shape == "sinusoid") {
        r.kind_ = Kind::sinusoid;
        r.amplitude_ = p.amplitude_um * 1e-6;
        r.kx_ = p.wavelength_x_um > 0 ? 2.0 * kPi / (p.wavelength_x_um * 1e-6) : 0.0;
        r.ky_ = p.wavelength_y_um > 0 ? 2.0 * kPi / (p.wavelength_y_um * 1e-6) : 0.0;
    } else if (p.shape == "self_affine") {
        if (!(p.hurst > 0.0 && p.hurst < 1.0))
            bad_shape(body, "shape_hurst", p.hurst, "the Hurst exponent must lie in (0, 1)");
        if (p.wavelength_min_um * 1e-6 < 2.0 * a_cg * (1.0 - 1e-9))
            bad_shape(body, "shape_wavelength_min_um", p.wavelength_min_um,
                      fmt::format("must be at least 2 a_CG = {:.6g} um (the lattice cannot carry "
                                  "a shorter wave)",
                                  2e6 * a_cg));
        if (p.wavelength_max_um < p.wavelength_min_um ||
            p.wavelength_max_um * 1e-6 > std::max(lx, ly) * (1.0 + 1e-9))
            bad_shape(body, "shape_wavelength_max_um", p.wavelength_max_um,
                      fmt::format("must lie between shape_wavelength_min_um = {} and the body's "
                                  "extent {:.6g} um",
                                  p.wavelength_min_um, std::max(lx, ly) * 1e6));
        // Four grid points a CG cell: the relief is sampled at the cells' centres.
        r.nx_ = static_cast<std::size_t>(std::lround(4.0 * lx / a_cg));
        r.ny_ = static_cast<std::size_t>(std::lround(4.0 * ly / a_cg));
        r.dx_ = lx / static_cast<double>(r.nx_), r.dy_ = ly / static_cast<double>(r.ny_);
        r.values_ = below_top(self_affine_heights(r.nx_, r.ny_, r.dx_, r.dy_, p.hurst,
                                                  p.rms_um * 1e-6, p.wavelength_min_um * 1e-6,
                                                  p.wavelength_max_um * 1e-6, p.seed));
        r.periodic_ = true;
        r.kind_ = Kind::grid;
    } else if (p.shape == "file") {
        const std::string key = body + ".shape_file";
        if (p.file.empty())
            throw ShapeError(key, key + " is empty: shape = \"file\" needs a height map");
        io::HeightMap map;
        try {
            map = io::read_height_map(p.file);
        } catch (const config::ConfigError& e) {
            throw ShapeError(key, key + ": " + e.what());
        }
        r.nx_ = map.nx, r.ny_ = map.ny;
        r.dx_ = r.dy_ = p.file_spacing_um * 1e-6;
        // The cells' centres lie within [a/2, L - a/2]: the map must reach them.
        const double reach_x = static_cast<double>(r.nx_ - 1) * r.dx_,
                     reach_y = static_cast<double>(r.ny_ - 1) * r.dy_;
        if (reach_x < lx - 0.5 * a_cg * (1.0 + 1e-9) || reach_y < ly - 0.5 * a_cg * (1.0 + 1e-9))
            throw ShapeError(key, fmt::format("{}: height map of {} x {} values at "
                                              "{}.shape_file_spacing_um = {} spans {:.6g} x "
                                              "{:.6g} um, less than the {} face's {:.6g} x {:.6g} "
                                              "um (to its last cell centre); "
                                              "allowed: a map that covers the face",
                                              p.file, r.ny_, r.nx_, body, p.file_spacing_um,
                                              reach_x * 1e6, reach_y * 1e6, body,
                                              (lx - 0.5 * a_cg) * 1e6, (ly - 0.5 * a_cg) * 1e6));
        for (double& v : map.values) v *= 1e-6;
        r.values_ = below_top(std::move(map.values));
        r.kind_ = Kind::grid;
    }
    return r;
}

double Relief::at(double x, double y) const {
    switch (kind_) {
        case Kind::sphere: {
            const double r2 = (x - cx_) * (x - cx_) + (y - cy_) * (y - cy_);
            return r2 < radius_ * radius_ ? std::sqrt(radius_ * radius_ - r2) - radius_ : -radius_;
        }
        case Kind::sinusoid:
            return amplitude_ * (std::cos(kx_ * x) * std::cos(ky_ * y) - 1.0);
        case Kind::grid: {
            // Bilinear between the grid's points; periodic, or clamped to the map's edge.
            const auto cell = [&](double v, double d, std::size_t n, std::size_t& lo,
                                  std::size_t& hi) {
                double u = v / d;
                if (periodic_) {
                    u -= std::floor(u / static_cast<double>(n)) * static_cast<double>(n);
                    lo = std::min(static_cast<std::size_t>(u), n - 1), hi = (lo + 1) % n;
                } else {
                    u = std::clamp(u, 0.0, static_cast<double>(n - 1));
                    lo = std::min(static_cast<std::size_t>(u), n - 2), hi = lo + 1;
                }
                return u - static_cast<double>(lo);
            };
            std::size_t i0, i1, j0, j1;
            const double fx = cell(x, dx_, nx_, i0, i1), fy = cell(y, dy_, ny_, j0, j1);
            const auto v = [&](std::size_t i, std::size_t j) { return values_[j * nx_ + i]; };
            return (1 - fy) * ((1 - fx) * v(i0, j0) + fx * v(i1, j0)) +
                   fy * ((1 - fx) * v(i0, j1) + fx * v(i1, j1));
        }
        default:
            return 0.0;
    }
}

}  // namespace tribosph::model
