// libFuzzer target for the configuration loader (docs/development.md):
// any bytes given to config::parse_config must either load or raise config::ConfigError, never
// crash, hang, leak or trip AddressSanitizer/UndefinedBehaviorSanitizer. Any other exception
// escapes and is reported by libFuzzer as a crash. Built and run by scripts/fuzz-config.sh.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "config/config_error.hpp"
#include "config/config_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    // An input whose first line starts with "--set " also exercises the override path: that
    // line (without the prefix) is the override, the rest the file.
    std::vector<std::string> overrides;
    std::string_view text = bytes;
    if (bytes.starts_with("--set ")) {
        const std::size_t end = bytes.find('\n');
        overrides.emplace_back(bytes.substr(6, end == std::string_view::npos ? end : end - 6));
        text = end == std::string_view::npos ? std::string_view() : bytes.substr(end + 1);
    }
    try {
        (void)tribosph::config::parse_config(text, "fuzz.toml", overrides);
    } catch (const tribosph::config::ConfigError&) {
    }
    return 0;
}
