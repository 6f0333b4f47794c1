#include "io/timeseries_resume.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"
#include "io/timeseries_writer.hpp"

namespace tribosph::io {

std::string timeseries_prefix(const std::filesystem::path& file, long last_step) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw InputError(fmt::format("{}: cannot read the time series of the run", file.string()));
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();

    // Today's header, or an earlier tribosph's: its first columns (the series then continues
    // in its own columns, TimeseriesWriter).
    const std::string first = text.substr(0, text.find('\n'));
    const std::string today = TimeseriesWriter::header();
    if (first.empty() || today.compare(0, first.size(), first) != 0 ||
        (first.size() < today.size() && today[first.size()] != ','))
        throw InputError(
            fmt::format("{}:1: not the header of a tribosph time series", file.string()));
    const std::string header = first + "\n";
    std::size_t keep = header.size(), pos = header.size();
    long previous = -1, line = 1;
    while (pos < text.size()) {
        ++line;
        const std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) break;  // a row cut short by a crash: dropped
        long step = 0;
        const auto [ptr, ec] = std::from_chars(text.data() + pos, text.data() + end, step);
        if (ec != std::errc() || ptr == text.data() + end || *ptr != ',' || step <= previous)
            throw InputError(
                fmt::format("{}:{}: not a row of increasing step number", file.string(), line));
        if (step > last_step) break;
        previous = step;
        pos = keep = end + 1;
    }
    if (keep == header.size() || text.compare(header.size(), 2, "0,") != 0)
        throw InputError(fmt::format("{}: no row of step 0 to continue from", file.string()));
    return text.substr(0, keep);
}

}  // namespace tribosph::io
