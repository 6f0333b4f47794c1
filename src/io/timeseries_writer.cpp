#include "io/timeseries_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <string>

namespace tribosph::io {

const char* TimeseriesWriter::header() {
    return "step,time_s,sliding_m,F_fri_N,F_nor_N,CoF,F_fri_spring_N,F_fri_interface_N,"
           "F_nor_spring_N,F_nor_interface_N,bottom_vx_m_s,contacts,E_kin_J,E_int_J,E_spring_J,"
           "W_drive_J,W_dissipation_J,W_load_J,W_interface_J,Q_viscosity_J,contact_particles,"
           "contact_area_m2,contact_pressure_Pa";
}

namespace {

/// The columns of a series' header line.
std::size_t columns_of(const std::string& header) {
    return static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
}

}  // namespace

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& file, bool append, double cell_area,
                                   double load)
    : file_(file, append ? OutputFile::Mode::append : OutputFile::Mode::truncate),
      cell_area_(cell_area),
      load_(load),
      columns_(columns_of(header())) {
    if (!append) {
        file_.write(fmt::format("{}\n", header()), "write the header");
        return;
    }
    // An earlier tribosph's series (io::timeseries_prefix accepts its first columns): its rows
    // go on in its own columns.
    std::ifstream in(file);
    std::string first;
    if (std::getline(in, first) && !first.empty()) columns_ = std::min(columns_, columns_of(first));
}

void TimeseriesWriter::write(long step, double time, double sliding, const analysis::Observables& o,
                             const analysis::EnergyLedger& e, std::size_t contacts) {
    const double area = o.contact_particles * cell_area_;  // A_r
    std::string row = fmt::format(
        "{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},"
        "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g},{:.17g}",
        step, time, sliding, o.F_fri, o.F_nor, o.cof, o.F_fri_spring, o.F_fri_interface,
        o.F_nor_spring, o.F_nor_interface, o.bottom_vx, contacts, o.kinetic, o.internal, o.spring,
        e.work_drive(), e.work_dissipation(), e.work_load(), e.work_interface(), e.heat_viscosity(),
        static_cast<long>(o.contact_particles), area, load_ / area);
    // Cut after the series' last column (a restarted series of an earlier tribosph).
    std::size_t cut = 0;
    for (std::size_t c = 0; c < columns_ && cut != std::string::npos; ++c)
        cut = row.find(',', c == 0 ? 0 : cut + 1);
    if (cut != std::string::npos) row.resize(cut);
    file_.write(row + "\n", fmt::format("write the row of step {}", step));
}

}  // namespace tribosph::io
