#include "io/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <stdexcept>

namespace tribosph::io {

namespace {

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t\r");
    return s.substr(first, last - first + 1);
}

/// The comma-separated fields of `line`, each trimmed.
std::vector<std::string_view> split(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t begin = 0;
    while (true) {
        const std::size_t comma = line.find(',', begin);
        fields.push_back(trim(line.substr(begin, comma - begin)));
        if (comma == std::string_view::npos) return fields;
        begin = comma + 1;
    }
}

/// The whole of `field` as a double, or false. A leading '+' is accepted.
bool parse_number(std::string_view field, double& value) {
    if (field.size() > 1 && field.front() == '+' && field[1] != '-') field.remove_prefix(1);
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, value);
    return !field.empty() && ec == std::errc() && ptr == end;
}

std::runtime_error line_error(const std::filesystem::path& path, std::size_t line_no,
                              const std::string& what) {
    return std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": " + what);
}

}  // namespace

const std::vector<double>& CsvTable::column(std::string_view name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
        throw std::runtime_error(source.string() + ": no column '" + std::string(name) + "'");
    }
    return columns[static_cast<std::size_t>(it - names.begin())];
}

bool CsvTable::has(std::string_view name) const {
    return std::find(names.begin(), names.end(), name) != names.end();
}

CsvTable read_csv_table(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path.string() + ": cannot open file");

    CsvTable table;
    table.source = path;
    bool have_header = false;
    std::string line;
    for (std::size_t line_no = 1; std::getline(in, line); ++line_no) {
        const std::string_view content = trim(line);
        if (content.empty() || content.front() == '#') continue;
        const std::vector<std::string_view> fields = split(content);

        if (!have_header) {
            for (const std::string_view name : fields) {
                if (name.empty()) throw line_error(path, line_no, "empty column name in header");
                if (table.has(name)) {
                    throw line_error(path, line_no,
                                     "column '" + std::string(name) + "' appears twice");
                }
                table.names.emplace_back(name);
            }
            table.columns.resize(table.names.size());
            have_header = true;
            continue;
        }

        if (fields.size() != table.names.size()) {
            throw line_error(path, line_no,
                             "expected " + std::to_string(table.names.size()) + " fields, found " +
                                 std::to_string(fields.size()));
        }
        for (std::size_t c = 0; c < fields.size(); ++c) {
            double value = 0.0;
            if (!parse_number(fields[c], value)) {
                throw line_error(path, line_no,
                                 "column '" + table.names[c] + "': '" + std::string(fields[c]) +
                                     "' is not a number");
            }
            table.columns[c].push_back(value);
        }
    }
    if (in.bad()) throw std::runtime_error(path.string() + ": read error");
    if (!have_header) throw std::runtime_error(path.string() + ": no header line");
    return table;
}

}  // namespace tribosph::io
