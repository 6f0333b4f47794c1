#pragma once

#include <optional>

namespace tribosph::config {

/// A key that is either the string "auto" (empty optional) or a positive number.
using AutoOrNumber = std::optional<double>;

}  // namespace tribosph::config
