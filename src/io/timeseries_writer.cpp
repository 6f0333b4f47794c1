#include "io/timeseries_writer.hpp"

#include <fmt/format.h>

namespace tribosph::io {

const char* TimeseriesWriter::header() {
    return "step,time_s,sliding_m,F_fri_N,F_nor_N,CoF,F_fri_spring_N,F_fri_interface_N,"
           "F_nor_spring_N,F_nor_interface_N,bottom_vx_m_s,contacts,E_kin_J,E_int_J,E_spring_J,"
           "W_drive_J,W_dissipation_J,W_load_J,W_interface_J,Q_viscosity_J";
}

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& file, bool append)
    : file_(file, append ? OutputFile::Mode::append : OutputFile::Mode::truncate) {
    if (!append) file_.write(fmt::format("{}\n", header()), "write the header");
}

void TimeseriesWriter::write(long step, double time, double sliding, const analysis::Observables& o,
                             const analysis::EnergyLedger& e, std::size_t contacts) {
    const std::string row = fmt::format(
        "{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},"
        "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
        step, time, sliding, o.F_fri, o.F_nor, o.cof, o.F_fri_spring, o.F_fri_interface,
        o.F_nor_spring, o.F_nor_interface, o.bottom_vx, contacts, o.kinetic, o.internal, o.spring,
        e.work_drive(), e.work_dissipation(), e.work_load(), e.work_interface(),
        e.heat_viscosity());
    file_.write(row, fmt::format("write the row of step {}", step));
}

}  // namespace tribosph::io
