#include "config/config_loader.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "config/config_error.hpp"
#include "config/material_table.hpp"
#include "config/toml_node_text.hpp"
#include "model/cg_model.hpp"

namespace tribosph::config {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1 : 0)});
            diag = up;
        }
    }
    return row[b.size()];
}

std::string nearest(std::string_view name, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t best_d = std::string::npos;
    for (const auto& c : candidates) {
        const std::size_t d = edit_distance(name, c);
        if (d < best_d) best_d = d, best = c;
    }
    return best;
}

/// Reads one section's keys into its params struct, checking type and range of each.
class SectionReader {
  public:
    SectionReader(const toml::table* table, std::string section)
        : table_(table), section_(std::move(section)) {}

    void number(const char* key, double& value, Range range, const char*, const char*) {
        const toml::node* node = find(key);
        if (!node) return;
        if (!node->is_number()) fail(*node, key, "must be a number");
        value = number_value(*node);
        check_range(*node, key, value, range);
    }

    void integer(const char* key, long& value, long min, const char*, const char*) {
        const toml::node* node = find(key);
        if (!node) return;
        if (!node->is_integer()) fail(*node, key, "must be an integer");
        const long v = static_cast<long>(node->value<int64_t>().value());
        if (v < min) fail(*node, key, fmt::format("must be an integer >= {}", min));
        value = v;
    }

    void vector3(const char* key, std::array<double, 3>& value, Range range, const char*,
                 const char*) {
        const toml::node* node = find(key);
        if (!node) return;
        const toml::array* arr = node->as_array();
        if (!arr || arr->size() != 3 ||
            !std::all_of(arr->begin(), arr->end(),
                         [](const toml::node& n) { return n.is_number(); }))
            fail(*node, key, "must be an array of 3 numbers [x, y, z]");
        for (std::size_t k = 0; k < 3; ++k) {
            value[k] = number_value((*arr)[k]);
            check_range(*node, key, value[k], range);
        }
    }

    void boolean(const char* key, bool& value, const char*) {
        const toml::node* node = find(key);
        if (!node) return;
        if (!node->is_boolean()) fail(*node, key, "must be true or false");
        value = node->value<bool>().value();
    }

    void choice(const char* key, std::string& value, std::initializer_list<const char*> allowed,
                const char*) {
        const toml::node* node = find(key);
        if (!node) return;
        std::string options;
        for (const char* a : allowed)
            options += fmt::format("{}\"{}\"", options.empty() ? "" : ", ", a);
        if (!node->is_string()) fail(*node, key, "must be one of " + options);
        const std::string v = node->value<std::string>().value();
        if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return v == a; }))
            fail(*node, key, "must be one of " + options);
        value = v;
    }

    void auto_or_number(const char* key, AutoOrNumber& value, const char*, const char*) {
        const toml::node* node = find(key);
        if (!node) return;
        if (node->is_string() && node->value<std::string>().value() == "auto") {
            value.reset();
            return;
        }
        if (!node->is_number()) fail(*node, key, "must be \"auto\" or a number > 0");
        const double v = number_value(*node);
        if (!(std::isfinite(v) && v > 0)) fail(*node, key, "must be \"auto\" or a number > 0");
        value = v;
    }

    void text(const char* key, std::string& value, const char*) {
        const toml::node* node = find(key);
        if (!node) return;
        if (!node->is_string()) fail(*node, key, "must be a string");
        value = node->value<std::string>().value();
    }

    void material(const char* key, model::MaterialChoice& value, const char*) {
        const toml::node* node = find(key);
        if (!node) return;
        if (const toml::table* table = node->as_table()) {
            value = {"", material_from_table(*table, section_ + "." + key)};
            return;
        }
        if (!node->is_string())
            fail(*node, key, "must be a material's name or a table of its keys");
        const std::string name = node->value<std::string>().value();
        if (!name.empty() && !model::find_material(name))
            fail(*node, key,
                 fmt::format("unknown material; known: {} (configs/materials.toml), \"\" for the "
                             "[material] section, or a table of the keys lattice, a_angstrom, "
                             "atomic_mass_g_mol, density_g_cm3, shear_modulus_GPa, "
                             "bulk_modulus_GPa",
                             model::material_names()));
        value = {name, std::nullopt};
    }

    /// Rejects keys of the section that no parameter claimed.
    void reject_unknown() const {
        if (!table_) return;
        for (const auto& [k, node] : *table_) {
            const std::string name(k.str());
            if (std::find(known_.begin(), known_.end(), name) == known_.end())
                throw ConfigError(fmt::format("{}: unknown key '{}.{}' = {}; did you mean '{}.{}'?",
                                              where(node), section_, name, show(node), section_,
                                              nearest(name, known_)));
        }
    }

  private:
    const toml::node* find(const char* key) {
        known_.emplace_back(key);
        return table_ ? table_->get(key) : nullptr;
    }

    void check_range(const toml::node& node, const char* key, double v, Range range) const {
        bool ok = std::isfinite(v);
        if (range == Range::positive) ok = ok && v > 0;
        if (range == Range::non_negative) ok = ok && v >= 0;
        if (!ok) fail(node, key, std::string("must be ") + describe(range));
    }

    [[noreturn]] void fail(const toml::node& node, const char* key, const std::string& what) const {
        throw ConfigError(
            fmt::format("{}: {}.{} = {}: {}", where(node), section_, key, show(node), what));
    }

    const toml::table* table_;
    std::string section_;
    std::vector<std::string> known_;
};

toml::table parse_toml(std::string_view text, const std::string& source) {
    try {
        return toml::parse(text, source);
    } catch (const toml::parse_error& e) {
        const auto& src = e.source();
        throw ConfigError(fmt::format("{}:{}: malformed TOML: {}", src.path ? *src.path : source,
                                      src.begin.line, e.description()));
    }
}

void apply_override(toml::table& root, const std::string& assignment,
                    const std::vector<std::string>& sections) {
    const std::string source = "--set " + assignment;
    const auto eq = assignment.find('=');
    const std::string path = assignment.substr(0, eq);
    const auto dot = path.find('.');
    if (eq == std::string::npos || dot == std::string::npos ||
        path.find('.', dot + 1) != std::string::npos)
        throw ConfigError(fmt::format("{}: expected section.key=value", source));
    const std::string section = path.substr(0, dot);
    const std::string key = path.substr(dot + 1);
    if (std::find(sections.begin(), sections.end(), section) == sections.end())
        throw ConfigError(fmt::format("{}: unknown section '{}'; did you mean '{}'?", source,
                                      section, nearest(section, sections)));
    toml::table snippet = parse_toml("value = " + assignment.substr(eq + 1), source);
    if (!root.contains(section)) root.insert(section, toml::table{});
    toml::table* target = root.get(section)->as_table();
    if (!target) throw ConfigError(fmt::format("{}: '{}' is not a section", source, section));
    target->insert_or_assign(key, std::move(*snippet.get("value")));
}

}  // namespace

Config parse_config(std::string_view toml_text, const std::string& source_name,
                    const std::vector<std::string>& overrides) {
    toml::table root = parse_toml(toml_text, source_name);
    Config config;
    std::vector<std::string> sections;
    config.visit_sections([&](const char* name, auto&) { sections.emplace_back(name); });
    for (const auto& o : overrides) apply_override(root, o, sections);

    config.visit_sections([&](const char* name, auto& params) {
        const toml::node* node = root.get(name);
        if (node && !node->is_table())
            throw ConfigError(
                fmt::format("{}: '{}' must be a table [{}]", where(*node), name, name));
        SectionReader reader(node ? node->as_table() : nullptr, name);
        params.visit(reader);
        reader.reject_unknown();
    });
    for (const auto& [k, node] : root) {
        const std::string name(k.str());
        if (std::find(sections.begin(), sections.end(), name) == sections.end())
            throw ConfigError(fmt::format("{}: unknown section '{}'; did you mean '{}'?",
                                          where(node), name, nearest(name, sections)));
    }
    if (config.sph.cutoff_h > sph::SphParams::max_cutoff_h) {
        const toml::node* at = root.at_path("sph.cutoff_h").node();
        throw ConfigError(fmt::format(
            "{}: sph.cutoff_h = {}: must be at most {} (the kernel beyond is below 1e-290 of its "
            "value at r = 0, and the pair loop's exponential is valid to q^2 = 708)",
            at ? where(*at) : source_name, config.sph.cutoff_h, sph::SphParams::max_cutoff_h));
    }
    if (auto err = model::geometry_error(config)) {
        // Point at the key named by the error, else at whichever geometry key the user set.
        const toml::node* at = root.at_path(err->key).node();
        for (const char* key :
             {"model.n_l", "slider.n_l", "substrate.n_l", "slider.material", "substrate.material",
              "model.slider_um", "model.substrate_um", "model.periodic_x"})
            if (!at) at = root.at_path(key).node();
        const std::string location = at ? where(*at) : source_name;
        throw ConfigError(fmt::format("{}: {}: {}", location, err->key, err->message));
    }
    return config;
}

Config load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
    std::ifstream in(file, std::ios::binary);
    if (!in || !std::filesystem::is_regular_file(file))
        throw ConfigError(fmt::format("{}: cannot read configuration file", file.string()));
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parse_config(buffer.str(), file.string(), overrides);
}

}  // namespace tribosph::config
