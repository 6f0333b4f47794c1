#include "io/write_fault.hpp"

#include <cerrno>
#include <cstdlib>
#include <string>

namespace tribosph::io {
namespace {

/// The operation TRIBOSPH_FAIL_WRITE names and which of its occurrences fails (read once).
struct Planned {
    std::string label;  ///< "NAME:OPERATION"; empty: none
    long occurrence = 1;
    long seen = 0;
};

Planned read_plan() {
    Planned p;
    const char* value = std::getenv("TRIBOSPH_FAIL_WRITE");
    if (!value) return p;
    p.label = value;
    const auto hash = p.label.rfind('#');
    if (hash != std::string::npos) {
        p.occurrence = std::atol(p.label.c_str() + hash + 1);
        p.label.resize(hash);
    }
    return p;
}

}  // namespace

int injected_write_fault(const std::filesystem::path& file, std::string_view operation) {
    static Planned plan = read_plan();
    if (plan.label.empty()) return 0;
    const std::string label = file.filename().string() + ":" + std::string(operation);
    if (label != plan.label) return 0;
    return ++plan.seen == plan.occurrence ? ENOSPC : 0;
}

}  // namespace tribosph::io
