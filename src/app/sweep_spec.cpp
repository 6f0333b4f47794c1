#include "app/sweep_spec.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "config/config_writer.hpp"

namespace tribosph::app {
namespace {

namespace fs = std::filesystem;
using config::ConfigError;

/// Longest case directory name, well below the usual 255-byte limit of a file name.
constexpr std::size_t max_name_length = 200;

std::string where(const fs::path& file, const toml::source_region& src) {
    return fmt::format("{}:{}", file.string(), src.begin.line);
}

/// A value as TOML text on one line; floats in their shortest exact form (0.05, not toml++'s
/// 0.050000000000000003), so that names and tables show them as written.
std::string toml_text(const toml::node& node) {
    if (const auto* f = node.as_floating_point()) {
        std::string s = fmt::format("{}", f->get());
        if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
        return s;
    }
    if (const auto* array = node.as_array()) {
        std::string s = "[";
        for (std::size_t i = 0; i < array->size(); ++i) {
            if (i > 0) s += ", ";
            s += toml_text(*array->get(i));
        }
        return s + "]";
    }
    std::ostringstream os;
    // Basic "..." strings (no literal or multi-line ones), as users write them for --set.
    node.visit([&](const auto& n) {
        os << toml::toml_formatter{n, toml::format_flags::allow_unicode_strings};
    });
    return os.str();
}

SweepAssignment assignment(const fs::path& file, std::string key, const toml::node& node) {
    std::string text = toml_text(node);
    std::string label = node.is_string() ? *node.value<std::string>() : text;
    return {std::move(key), std::move(text), std::move(label), where(file, node.source())};
}

/// A key and its value node in a section of the sweep file.
struct Entry {
    std::string key;
    const toml::node* node;
    toml::source_region source;  ///< of the key
};

void collect(const toml::table& table, const std::string& prefix, std::vector<Entry>& out) {
    for (const auto& [k, node] : table) {
        const std::string key =
            prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (const toml::table* sub = node.as_table())
            collect(*sub, key, out);
        else
            out.push_back({key, &node, k.source()});
    }
}

/// The configuration keys of a section in file order, nested tables flattened; each checked
/// to be "section.key" and given once.
std::vector<Entry> entries(const fs::path& file, const toml::table& table,
                           std::string_view section) {
    std::vector<Entry> out;
    collect(table, "", out);
    std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) {
        return std::pair(a.source.begin.line, a.source.begin.column) <
               std::pair(b.source.begin.line, b.source.begin.column);
    });
    for (std::size_t i = 0; i < out.size(); ++i) {
        const std::string& key = out[i].key;
        const auto dot = key.find('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == key.size() ||
            key.find('.', dot + 1) != std::string::npos)
            throw ConfigError(
                fmt::format("{}: [{}] key '{}': expected a configuration key \"section.key\", e.g. "
                            "\"load.normal_load_uN\"",
                            where(file, out[i].source), section, key));
        for (std::size_t j = 0; j < i; ++j)
            if (out[j].key == key)
                throw ConfigError(fmt::format("{}: [{}] key '{}' is given twice (also line {})",
                                              where(file, out[i].source), section, key,
                                              out[j].source.begin.line));
    }
    return out;
}

const toml::table* section_table(const fs::path& file, const toml::table& root, const char* name) {
    const toml::node* node = root.get(name);
    if (!node) return nullptr;
    if (!node->is_table())
        throw ConfigError(
            fmt::format("{}: '{}' must be a table [{}]", where(file, node->source()), name, name));
    return node->as_table();
}

/// The values of every case, one vector per case, and the swept keys in file order.
struct Expansion {
    std::vector<std::vector<SweepAssignment>> cases;
    std::vector<std::string> keys;
};

/// [grid]: the Cartesian product, the first key varying slowest.
Expansion expand_grid(const fs::path& file, const toml::table& grid) {
    Expansion ex;
    ex.cases.emplace_back();
    for (const Entry& e : entries(file, grid, "grid")) {
        const toml::array* values = e.node->as_array();
        if (!values || values->empty())
            throw ConfigError(fmt::format("{}: [grid] {} = {}: must be a non-empty array of values",
                                          where(file, e.source), e.key, toml_text(*e.node)));
        std::vector<std::vector<SweepAssignment>> product;
        for (const auto& partial : ex.cases)
            for (const toml::node& v : *values) {
                product.push_back(partial);
                product.back().push_back(assignment(file, e.key, v));
            }
        ex.cases = std::move(product);
        ex.keys.push_back(e.key);
    }
    if (ex.keys.empty())
        throw ConfigError(fmt::format("{}:{}: [grid] is empty: nothing to sweep", file.string(),
                                      grid.source().begin.line));
    return ex;
}

/// [[case]]: one case per table; the swept keys are their union in order of appearance.
Expansion expand_list(const fs::path& file, const toml::node& list) {
    const toml::array* tables = list.as_array();
    if (!tables || !tables->is_array_of_tables() || tables->empty())
        throw ConfigError(fmt::format("{}: 'case' must be a list of tables [[case]]",
                                      where(file, list.source())));
    Expansion ex;
    for (const toml::node& table : *tables) {
        auto& values = ex.cases.emplace_back();
        for (const Entry& e : entries(file, *table.as_table(), "case")) {
            values.push_back(assignment(file, e.key, *e.node));
            if (std::find(ex.keys.begin(), ex.keys.end(), e.key) == ex.keys.end())
                ex.keys.push_back(e.key);
        }
    }
    return ex;
}

/// [[case]] and [grid] together: every listed case with every grid point, the list varying
/// slowest; a key may be in only one of them.
Expansion cross(const Expansion& list, const Expansion& grid) {
    for (const auto& v : grid.cases.front())
        if (std::find(list.keys.begin(), list.keys.end(), v.key) != list.keys.end())
            throw ConfigError(
                fmt::format("{}: [grid] {} is also set by a [[case]]", v.where, v.key));
    Expansion ex;
    for (const auto& c : list.cases)
        for (const auto& g : grid.cases) {
            auto& values = ex.cases.emplace_back(c);
            values.insert(values.end(), g.begin(), g.end());
        }
    ex.keys = list.keys;
    ex.keys.insert(ex.keys.end(), grid.keys.begin(), grid.keys.end());
    return ex;
}

/// Adds the [tie] values to every case (after the swept ones) and the tied keys to `keys`.
void apply_ties(const fs::path& file, const toml::table& ties,
                const std::vector<SweepAssignment>& set, Expansion& ex) {
    const std::vector<std::string> swept = ex.keys;
    const auto contains = [](const std::vector<std::string>& keys, const std::string& key) {
        return std::find(keys.begin(), keys.end(), key) != keys.end();
    };
    for (const Entry& e : entries(file, ties, "tie")) {
        const std::string at = where(file, e.source);
        const auto target = e.node->value<std::string>();
        if (!target || !contains(swept, *target))
            throw ConfigError(fmt::format("{}: [tie] {} = {}: must name a swept key ({})", at,
                                          e.key, toml_text(*e.node), fmt::join(swept, ", ")));
        if (contains(ex.keys, e.key) ||
            std::any_of(set.begin(), set.end(), [&](const auto& s) { return s.key == e.key; }))
            throw ConfigError(
                fmt::format("{}: [tie] {} is also swept, tied or in [set]", at, e.key));
        for (std::size_t c = 0; c < ex.cases.size(); ++c) {
            auto& values = ex.cases[c];
            const auto it = std::find_if(values.begin(), values.end(),
                                         [&](const auto& v) { return v.key == *target; });
            if (it == values.end())
                throw ConfigError(fmt::format("{}: [tie] {} = \"{}\": case {} does not set {}", at,
                                              e.key, *target, c + 1, *target));
            values.push_back({e.key, it->value, it->label, at});
        }
        ex.keys.push_back(e.key);
    }
}

/// The sweep file's text with the `base = ...` line(s) replaced by the absolute path.
std::string resolve_base(std::string_view text, const toml::table& root, const fs::path& base) {
    const auto it = root.find("base");
    const auto first = it->first.source().begin.line;
    const auto last = it->second.source().end.line;
    std::ostringstream line;
    line << "base = " << toml::toml_formatter{toml::value<std::string>(base.string())}
         << "  # resolved by tribosph sweep";
    std::string out;
    std::size_t pos = 0;
    for (toml::source_index n = 1; pos < text.size(); ++n) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        if (n == first) out += line.str() + "\n";
        if (n < first || n > last) out += std::string(text.substr(pos, end - pos)) + "\n";
        pos = end + 1;
    }
    return out;
}

/// load_config for one case; a ConfigError raised by one of `values` is re-anchored at that
/// value's line in the sweep file, any other names the case (`what`).
config::Config load_case(const SweepSpec& spec, const std::vector<SweepAssignment>& values,
                         const std::string& what) {
    std::vector<std::string> overrides;
    for (const auto& v : values) overrides.push_back(v.override_arg());
    try {
        return config::load_config(spec.base, overrides);
    } catch (const ConfigError& e) {
        const std::string message = e.what();
        for (const auto& v : values) {
            const std::string prefix = "--set " + v.override_arg() + ":";
            if (message.rfind(prefix, 0) != 0) continue;
            std::string rest = message.substr(prefix.size());
            if (rest.rfind("1:", 0) == 0) rest.erase(0, 2);  // the --set text's own line number
            throw ConfigError(fmt::format("{}:{} ({})", v.where, rest, what));
        }
        throw ConfigError(fmt::format("{}: {}: {}", spec.base_where, what, message));
    }
}

}  // namespace

std::vector<std::string> SweepSpec::overrides(const SweepCase& c) const {
    std::vector<std::string> out;
    for (const auto& a : set) out.push_back(a.override_arg());
    for (const auto& a : c.values) out.push_back(a.override_arg());
    return out;
}

std::string case_dir_name(std::size_t index, std::size_t count,
                          const std::vector<SweepAssignment>& values) {
    const std::size_t width = std::max<std::size_t>(3, fmt::format("{}", count).size());
    std::string raw = fmt::format("case-{:0{}}", index, width);
    for (const auto& v : values)
        raw += fmt::format("_{}={}", v.key.substr(v.key.rfind('.') + 1), v.label);
    std::string name;
    for (const char c : raw) {
        const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                        (c >= '0' && c <= '9') ||
                        std::string_view("._=+-").find(c) != std::string_view::npos;
        if (ok)
            name += c;
        else if (name.back() != '_')
            name += '_';
    }
    return name.substr(0, max_name_length);
}

SweepSpec parse_sweep(std::string_view text, const fs::path& file) {
    toml::table root;
    try {
        root = toml::parse(text, file.string());
    } catch (const toml::parse_error& e) {
        throw ConfigError(fmt::format("{}:{}: malformed TOML: {}", file.string(),
                                      e.source().begin.line, e.description()));
    }
    for (const auto& [k, node] : root) {
        static constexpr std::string_view known[] = {"base", "set", "grid", "tie", "case"};
        if (std::find(std::begin(known), std::end(known), k.str()) == std::end(known))
            throw ConfigError(
                fmt::format("{}: unknown key '{}' in a sweep file (allowed: base, "
                            "[set], [grid], [tie], [[case]])",
                            where(file, k.source()), k.str()));
    }
    const toml::node* base = root.get("base");
    if (!base || !base->is_string())
        throw ConfigError(
            fmt::format("{}: needs base = \"CONFIG.toml\" (a string: the case "
                        "configuration, relative to the sweep file)",
                        base ? where(file, base->source()) : file.string()));

    SweepSpec spec;
    spec.file = file;
    spec.base = fs::absolute(file.parent_path() / *base->value<std::string>()).lexically_normal();
    spec.base_where = where(file, base->source());
    spec.resolved_toml = resolve_base(text, root, spec.base);
    if (const toml::table* set = section_table(file, root, "set"))
        for (const Entry& e : entries(file, *set, "set"))
            spec.set.push_back(assignment(file, e.key, *e.node));

    const toml::table* grid = section_table(file, root, "grid");
    const toml::node* list = root.get("case");
    if (!grid && !list)
        throw ConfigError(
            fmt::format("{}: nothing to sweep: add [grid] or [[case]]", file.string()));
    Expansion ex = grid && list ? cross(expand_list(file, *list), expand_grid(file, *grid))
                   : grid       ? expand_grid(file, *grid)
                                : expand_list(file, *list);
    for (const auto& s : spec.set)
        if (std::find(ex.keys.begin(), ex.keys.end(), s.key) != ex.keys.end())
            throw ConfigError(fmt::format("{}: [set] {} is also swept", s.where, s.key));
    const std::size_t swept = ex.keys.size();
    if (const toml::table* ties = section_table(file, root, "tie"))
        apply_ties(file, *ties, spec.set, ex);
    const auto tied = static_cast<long>(ex.keys.size() - swept);

    spec.swept_keys = ex.keys;
    for (std::size_t c = 0; c < ex.cases.size(); ++c) {
        auto& values = ex.cases[c];  // its swept values, then the tied ones (not in the name)
        const std::string name =
            case_dir_name(c + 1, ex.cases.size(), {values.begin(), values.end() - tied});
        spec.cases.push_back({c + 1, name, std::move(values)});
    }
    return spec;
}

SweepSpec load_sweep(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in || !fs::is_regular_file(file))
        throw ConfigError(fmt::format("{}: cannot read sweep file", file.string()));
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parse_sweep(buffer.str(), file);
}

std::vector<std::string> validate_sweep(const SweepSpec& spec) {
    load_case(spec, spec.set, "base configuration with [set]");
    std::vector<std::string> configs;
    for (const auto& c : spec.cases) {
        std::vector<SweepAssignment> values = spec.set;
        values.insert(values.end(), c.values.begin(), c.values.end());
        const auto what = fmt::format("case {} of {}, {}", c.index, spec.cases.size(), c.name);
        configs.push_back(config::to_toml(load_case(spec, values, what)));
    }
    return configs;
}

}  // namespace tribosph::app
