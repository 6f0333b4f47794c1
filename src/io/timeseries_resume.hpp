#pragma once

#include <filesystem>
#include <string>

namespace tribosph::io {

/// The text of a run's timeseries.csv cut after the last row of a step <= `last_step`: what a
/// restart from a checkpoint of that step keeps before it appends (rows written after the
/// checkpoint are dropped, to be written again). Throws io::InputError naming the file if it
/// cannot be read, does not start with TimeseriesWriter's header, has a row whose step is not a
/// number or steps that do not increase, or has no row of step 0.
std::string timeseries_prefix(const std::filesystem::path& file, long last_step);

}  // namespace tribosph::io
