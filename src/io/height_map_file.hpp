#pragma once

// A height map on a regular grid (slider.shape = "file", docs/geometry.md).

#include <cstddef>
#include <string>
#include <vector>

namespace tribosph::io {

/// Heights [um] in rows along y: values[j * nx + i] at (i dx, j dy).
struct HeightMap {
    std::size_t nx = 0, ny = 0;
    std::vector<double> values;
};

/// Reads a height map by its extension: .csv (numbers separated by commas or blanks, one row
/// along x a line, rows along y; '#' starts a comment), .npy (a 2-D little-endian float64 array
/// in C order, [y][x]) or .h5/.hdf5 (a 2-D dataset "height_um", [y][x]). Every row as long, at
/// least 2 × 2 values, all finite. Throws config::ConfigError naming the file and what is wrong.
HeightMap read_height_map(const std::string& path);

}  // namespace tribosph::io
