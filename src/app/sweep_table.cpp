#include "app/sweep_table.hpp"

#include <algorithm>
#include <set>

namespace tribosph::app {
namespace {

/// A CSV field, quoted if it holds a comma, a quote or a line break.
std::string field(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string out = "\"";
    for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

/// Whether a summary value has a column: a number, boolean, string or null (an empty cell).
bool is_scalar(const nlohmann::json& v) {
    return v.is_number() || v.is_boolean() || v.is_string() || v.is_null();
}

/// The cell of `key` in `summary`: a string unquoted, a number or boolean as in the JSON, else
/// empty.
std::string cell(const nlohmann::json& summary, const std::string& key) {
    if (!summary.is_object() || !summary.contains(key)) return "";
    const auto& v = summary[key];
    if (v.is_string()) return v.get<std::string>();
    return v.is_null() || !is_scalar(v) ? "" : v.dump();
}

void append_row(std::string& out, const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i > 0) out += ',';
        out += field(cells[i]);
    }
    out += '\n';
}

/// The headline friction measures (summary.json's first fields), the columns after the swept
/// keys; the other measures follow in name order.
constexpr const char* kHeadline[] = {
    "ratio_of_means_cof", "ratio_of_means_cof_ci95", "drive_cof", "drive_cof_ci95", "blocks",
    "F_nor_near_zero"};

}  // namespace

std::string sweep_table_csv(const SweepSpec& spec, const std::vector<nlohmann::json>& summaries) {
    std::set<std::string> measures;
    for (const auto& summary : summaries)
        if (summary.is_object())
            for (const auto& [key, value] : summary.items())
                if (is_scalar(value)) measures.insert(key);

    std::vector<std::string> columns;
    for (const char* key : kHeadline)
        if (measures.erase(key) > 0) columns.emplace_back(key);
    columns.insert(columns.end(), measures.begin(), measures.end());

    std::vector<std::string> header = {"case", "dir"};
    header.insert(header.end(), spec.swept_keys.begin(), spec.swept_keys.end());
    header.insert(header.end(), columns.begin(), columns.end());
    std::string out;
    append_row(out, header);
    for (std::size_t k = 0; k < spec.cases.size(); ++k) {
        const SweepCase& c = spec.cases[k];
        std::vector<std::string> row = {std::to_string(c.index), c.name};
        for (const auto& key : spec.swept_keys) {
            const auto it = std::find_if(c.values.begin(), c.values.end(),
                                         [&](const auto& v) { return v.key == key; });
            row.push_back(it == c.values.end() ? "" : it->label);
        }
        for (const auto& key : columns)
            row.push_back(k < summaries.size() ? cell(summaries[k], key) : "");
        append_row(out, row);
    }
    return out;
}

}  // namespace tribosph::app
