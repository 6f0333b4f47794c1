#pragma once

#include <stdexcept>
#include <string>

namespace tribosph::config {

/// Bad user input (configuration or command line). The message names the source (file or
/// --set argument), the line, the key, the value and what is allowed. Exit status 2.
class ConfigError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace tribosph::config
