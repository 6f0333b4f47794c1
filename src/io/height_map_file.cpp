#include "io/height_map_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/config_error.hpp"
#include "io/hdf5_file.hpp"

namespace tribosph::io {
namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) {
    throw config::ConfigError(fmt::format("{}: height map: {}", path, what));
}

HeightMap read_csv(const std::string& path, std::ifstream& in) {
    HeightMap m;
    std::string line;
    long number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        for (char& c : line)
            if (c == ',' || c == ';' || c == '\t') c = ' ';
        std::istringstream fields(line);
        std::vector<double> row;
        std::string field;
        while (fields >> field) {
            char* end = nullptr;
            const double v = std::strtod(field.c_str(), &end);
            if (end == field.c_str() || *end != '\0')
                bad(path, fmt::format("line {}: '{}' is not a number", number, field));
            row.push_back(v);
        }
        if (row.empty()) continue;
        if (m.nx == 0) m.nx = row.size();
        if (row.size() != m.nx)
            bad(path, fmt::format("line {} holds {} values where the first row held {}", number,
                                  row.size(), m.nx));
        m.values.insert(m.values.end(), row.begin(), row.end());
        ++m.ny;
    }
    return m;
}

HeightMap read_npy(const std::string& path, std::ifstream& in) {
    char magic[8];
    if (!in.read(magic, 8) || std::memcmp(magic, "\x93NUMPY", 6) != 0)
        bad(path, "not an NPY file (no \\x93NUMPY header)");
    std::uint32_t header_length = 0;
    if (magic[6] == 1) {
        std::uint16_t n = 0;
        in.read(reinterpret_cast<char*>(&n), 2);
        header_length = n;
    } else {
        in.read(reinterpret_cast<char*>(&header_length), 4);
    }
    std::string header(header_length, ' ');
    if (!in.read(header.data(), header_length)) bad(path, "its header is cut short");
    if (header.find("'descr': '<f8'") == std::string::npos)
        bad(path, "only little-endian float64 arrays ('<f8') are read");
    if (header.find("'fortran_order': False") == std::string::npos)
        bad(path, "only C-ordered arrays are read (fortran_order must be False)");
    const auto open = header.find("'shape': (");
    unsigned long ny = 0, nx = 0;
    if (open == std::string::npos ||
        std::sscanf(header.c_str() + open + 10, "%lu, %lu)", &ny, &nx) != 2)
        bad(path, "the array must be 2-D ('shape': (ny, nx))");
    HeightMap m{nx, ny, std::vector<double>(nx * ny)};
    if (!in.read(reinterpret_cast<char*>(m.values.data()),
                 static_cast<std::streamsize>(m.values.size() * sizeof(double))))
        bad(path, fmt::format("its data are cut short ({} x {} values announced)", ny, nx));
    return m;
}

HeightMap read_hdf5(const std::string& path) {
    try {
        const Hdf5File h5 = Hdf5File::open_read_only(path);
        const auto shape = h5.dataset_shape("/height_um");
        if (shape.size() != 2) bad(path, "the dataset height_um must be 2-D ([y][x])");
        return {shape[1], shape[0], h5.read_dataset<double>("/height_um")};
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const config::ConfigError*>(&e)) throw;
        bad(path, fmt::format("cannot read the dataset height_um: {}", e.what()));
    }
}

}  // namespace

HeightMap read_height_map(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    std::ifstream in(path, std::ios::binary);
    if (!in || !std::filesystem::is_regular_file(path)) bad(path, "cannot read the file");
    HeightMap m;
    if (ext == ".csv" || ext == ".txt")
        m = read_csv(path, in);
    else if (ext == ".npy")
        m = read_npy(path, in);
    else if (ext == ".h5" || ext == ".hdf5")
        m = read_hdf5(path);
    else
        bad(path, fmt::format("unknown extension '{}'; allowed: .csv, .npy, .h5", ext));
    if (m.nx < 2 || m.ny < 2)
        bad(path, fmt::format("{} x {} values: a map needs at least 2 x 2", m.ny, m.nx));
    for (const double v : m.values)
        if (!std::isfinite(v)) bad(path, "holds a value that is not finite");
    return m;
}

}  // namespace tribosph::io
