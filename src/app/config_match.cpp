#include "app/config_match.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <utility>

namespace tribosph::app {
namespace {

/// Collects "section.key" → value text for every key (values exact: shortest round-trip form).
class KeyValues {
  public:
    KeyValues(std::vector<std::pair<std::string, std::string>>& out, std::string section)
        : out_(out), section_(std::move(section)) {}

    void number(const char* key, double v, config::Range, const char*, const char*) {
        add(key, fmt::format("{}", v));
    }
    void integer(const char* key, long v, long, const char*, const char*) {
        add(key, fmt::format("{}", v));
    }
    void vector3(const char* key, const std::array<double, 3>& v, config::Range, const char*,
                 const char*) {
        add(key, fmt::format("[{}, {}, {}]", v[0], v[1], v[2]));
    }
    void boolean(const char* key, bool v, const char*) { add(key, v ? "true" : "false"); }
    void choice(const char* key, const std::string& v, std::initializer_list<const char*>,
                const char*) {
        add(key, "\"" + v + "\"");
    }
    void auto_or_number(const char* key, const config::AutoOrNumber& v, const char*, const char*) {
        add(key, v ? fmt::format("{}", *v) : std::string("\"auto\""));
    }
    void text(const char* key, const std::string& v, const char*) { add(key, "\"" + v + "\""); }
    void material(const char* key, const model::MaterialChoice& v, const char*) {
        add(key, v.own ? model::material_toml(*v.own) : "\"" + v.name + "\"");
    }

  private:
    void add(const char* key, std::string value) {
        out_.emplace_back(section_ + "." + key, std::move(value));
    }
    std::vector<std::pair<std::string, std::string>>& out_;
    std::string section_;
};

std::vector<std::pair<std::string, std::string>> key_values(config::Config c) {
    std::vector<std::pair<std::string, std::string>> out;
    c.visit_sections([&](const char* section, auto& params) {
        KeyValues v(out, section);
        params.visit(v);
    });
    return out;
}

}  // namespace

std::vector<std::string> restart_config_differences(const config::Config& saved,
                                                    const config::Config& now) {
    const auto a = key_values(saved), b = key_values(now);
    std::vector<std::string> diffs;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        const bool may_change =
            std::find(std::begin(kRestartMayChange), std::end(kRestartMayChange), a[i].first) !=
            std::end(kRestartMayChange);
        if (!may_change && a[i].second != b[i].second)
            diffs.push_back(
                fmt::format("{} = {} (checkpoint) vs {}", a[i].first, a[i].second, b[i].second));
    }
    return diffs;
}

}  // namespace tribosph::app
