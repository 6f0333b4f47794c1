#include "config/config_writer.hpp"

#include <fmt/format.h>

#include <string>

namespace tribosph::config {
namespace {

std::string toml_float(double v) {
    std::string s = fmt::format("{}", v);
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

std::string quoted(const std::string& s) {
    return "\"" + s + "\"";
}

/// A string as a TOML basic string, its quotes, backslashes and control characters escaped.
std::string toml_string(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\')
            out += '\\', out += c;
        else if (static_cast<unsigned char>(c) < 0x20)
            out += fmt::format("\\u{:04x}", static_cast<int>(c));
        else
            out += c;
    }
    return out + "\"";
}

/// A body's material as a TOML value: its name, or its own table.
std::string material_value(const model::MaterialChoice& m) {
    return m.own ? model::material_toml(*m.own) : quoted(m.name);
}

/// Emits `key = value  # [unit] meaning` lines.
class TomlWriter {
  public:
    explicit TomlWriter(std::string& out) : out_(out) {}

    void number(const char* key, double v, Range, const char* unit, const char* doc) {
        line(key, toml_float(v), unit, doc);
    }
    void integer(const char* key, long v, long, const char* unit, const char* doc) {
        line(key, fmt::format("{}", v), unit, doc);
    }
    void vector3(const char* key, const std::array<double, 3>& v, Range, const char* unit,
                 const char* doc) {
        line(key, fmt::format("[{}, {}, {}]", toml_float(v[0]), toml_float(v[1]), toml_float(v[2])),
             unit, doc);
    }
    void boolean(const char* key, bool v, const char* doc) {
        line(key, v ? "true" : "false", "", doc);
    }
    void choice(const char* key, const std::string& v, std::initializer_list<const char*>,
                const char* doc) {
        line(key, quoted(v), "", doc);
    }
    void auto_or_number(const char* key, const AutoOrNumber& v, const char* unit, const char* doc) {
        line(key, v ? toml_float(*v) : quoted("auto"), unit, doc);
    }
    void material(const char* key, const model::MaterialChoice& v, const char* doc) {
        line(key, material_value(v), "", doc);
    }
    void text(const char* key, const std::string& v, const char* doc) {
        line(key, toml_string(v), "", doc);
    }

  private:
    void line(const char* key, const std::string& value, const char* unit, const char* doc) {
        const std::string u =
            (unit && *unit && std::string(unit) != "1") ? fmt::format("[{}] ", unit) : "";
        out_ += fmt::format("{:<25} = {:<22} # {}{}\n", key, value, u, doc);
    }
    std::string& out_;
};

/// Emits Markdown table rows `| section | key | unit | default | meaning |`.
class ReferenceWriter {
  public:
    ReferenceWriter(std::string& out, const char* section) : out_(out), section_(section) {}

    void number(const char* key, double v, Range r, const char* unit, const char* doc) {
        row(key, unit, toml_float(v), fmt::format("{} ({})", doc, describe(r)));
    }
    void integer(const char* key, long v, long min, const char* unit, const char* doc) {
        row(key, unit, fmt::format("{}", v), fmt::format("{} (integer >= {})", doc, min));
    }
    void vector3(const char* key, const std::array<double, 3>& v, Range, const char* unit,
                 const char* doc) {
        row(key, unit,
            fmt::format("[{}, {}, {}]", toml_float(v[0]), toml_float(v[1]), toml_float(v[2])), doc);
    }
    void boolean(const char* key, bool v, const char* doc) {
        row(key, "", v ? "true" : "false", doc);
    }
    void choice(const char* key, const std::string& v, std::initializer_list<const char*>,
                const char* doc) {
        row(key, "", quoted(v), doc);
    }
    void auto_or_number(const char* key, const AutoOrNumber& v, const char* unit, const char* doc) {
        row(key, unit, v ? toml_float(*v) : quoted("auto"), doc);
    }
    void material(const char* key, const model::MaterialChoice& v, const char* doc) {
        row(key, "", material_value(v), doc);
    }
    void text(const char* key, const std::string& v, const char* doc) {
        row(key, "", toml_string(v), doc);
    }

  private:
    void row(const char* key, const char* unit, const std::string& def, const std::string& doc) {
        std::string d = doc;
        for (auto pos = d.find('|'); pos != std::string::npos; pos = d.find('|', pos + 2))
            d.replace(pos, 1, "\\|");
        out_ += fmt::format("| `{}.{}` | {} | `{}` | {} |\n", section_, key, unit, def, d);
    }
    std::string& out_;
    const char* section_;
};

}  // namespace

std::string to_toml(const Config& config) {
    std::string out = "# tribosph effective configuration (every key, with its unit)\n";
    Config copy = config;
    copy.visit_sections([&](const char* name, auto& params) {
        out += fmt::format("\n[{}]\n", name);
        TomlWriter writer(out);
        params.visit(writer);
    });
    return out;
}

std::string reference_markdown() {
    std::string out = "| key | unit | default | meaning |\n|---|---|---|---|\n";
    Config defaults;
    defaults.visit_sections([&](const char* name, auto& params) {
        ReferenceWriter writer(out, name);
        params.visit(writer);
    });
    return out;
}

}  // namespace tribosph::config
