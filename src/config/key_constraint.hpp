#pragma once

namespace tribosph::config {

/// What a numeric configuration value may be; checked where the value is read.
enum class Range {
    any_finite,    ///< any finite number
    positive,      ///< > 0
    non_negative,  ///< >= 0
};

/// Human-readable statement of a range, used in error messages and the reference.
constexpr const char* describe(Range r) {
    switch (r) {
        case Range::any_finite:
            return "a finite number";
        case Range::positive:
            return "a number > 0";
        case Range::non_negative:
            return "a number >= 0";
    }
    return "";
}

}  // namespace tribosph::config
