#include "config/toml_node_text.hpp"

#include <fmt/format.h>

#include <sstream>

namespace tribosph::config {

std::string where(const toml::node& node) {
    const auto& src = node.source();
    const std::string path = src.path ? *src.path : std::string("<config>");
    return fmt::format("{}:{}", path, src.begin.line);
}

double number_value(const toml::node& node) {
    if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
    return node.as_floating_point()->get();
}

std::string show(const toml::node& node) {
    if (const auto* arr = node.as_array()) {
        std::string s = "[";
        for (std::size_t k = 0; k < arr->size(); ++k) s += (k ? ", " : "") + show((*arr)[k]);
        return s + "]";
    }
    if (const auto* table = node.as_table()) {
        std::string s = "{";
        bool first = true;
        for (const auto& [key, value] : *table) {
            s += fmt::format("{}{} = {}", first ? " " : ", ", key.str(), show(value));
            first = false;
        }
        return s + (first ? "}" : " }");
    }
    std::ostringstream os;
    node.visit([&](const auto& n) { os << toml::toml_formatter{n}; });
    return os.str();
}

}  // namespace tribosph::config
