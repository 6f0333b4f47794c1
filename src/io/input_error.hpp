#pragma once

#include "config/config_error.hpp"

namespace tribosph::io {

/// A file given as input cannot be used: unreadable, damaged, or of another model (a checkpoint
/// or the time series of a run to restart). The message names the file. Bad input: exit
/// status 2, and nothing existing has been touched when it is thrown.
class InputError : public config::ConfigError {
  public:
    using config::ConfigError::ConfigError;
};

}  // namespace tribosph::io
