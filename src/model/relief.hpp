#pragma once

// A body's facing surface (slider.shape, substrate.shape; docs/geometry.md) as its relief
// s(x, y) <= 0: how far the body's face lies back from its block's face toward the other body,
// at (x, y) from the block's low corner. The lattice is carved by it (model::build_cg_model).

#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "model/model_params.hpp"

namespace tribosph::model {

/// A shape that cannot be: the configuration key at fault (e.g. "slider.shape_hurst") and why.
struct ShapeError : config::ConfigError {
    ShapeError(std::string key_at_fault, const std::string& what)
        : config::ConfigError(what), key(std::move(key_at_fault)) {}
    std::string key;
};

class Relief {
  public:
    /// Flat: s = 0 everywhere.
    Relief() = default;

    /// The relief `params` describes on an lx × ly face (`body`: "slider" or "substrate", for
    /// messages and keys), with the CG spacing `a_cg`; a self-affine surface is periodic over the
    /// face (over the track when the face is the track's). Throws ShapeError naming the key, the
    /// value and what is allowed, or the height map's file.
    static Relief make(const ShapeParams& params, const std::string& body, double lx, double ly,
                       double a_cg);

    bool flat() const { return kind_ == Kind::flat; }

    /// s(x, y) <= 0; the grid shapes (self_affine, file) interpolated bilinearly, periodic.
    double at(double x, double y) const;

  private:
    enum class Kind { flat, sphere, sinusoid, grid };
    Kind kind_ = Kind::flat;
    double cx_ = 0, cy_ = 0, radius_ = 0;     // sphere
    double amplitude_ = 0, kx_ = 0, ky_ = 0;  // sinusoid (wavenumbers)
    std::size_t nx_ = 0, ny_ = 0;             // grid: values at (i dx, j dy), [j][i]
    double dx_ = 0, dy_ = 0;
    bool periodic_ = false;  // the grid repeats (self_affine)
    std::vector<double> values_;
};

/// A random-phase self-affine surface (the spectral method, e.g. Tamaas, Persson 2005): heights
/// on an nx × ny periodic grid of spacings dx, dy with Fourier amplitudes ∝ |q|^-(1+H) (the
/// isotropic PSD C(q) ∝ q^-2(1+H)) between |q| = 2π/λ_max and 2π/λ_min, uniform random phases
/// from `seed`, the mean removed and the rms scaled to `rms` [m]; the inverse transform by FFTW3.
std::vector<double> self_affine_heights(std::size_t nx, std::size_t ny, double dx, double dy,
                                        double hurst, double rms, double wavelength_min,
                                        double wavelength_max, long seed);

}  // namespace tribosph::model
