#include "analysis/energy_ledger.hpp"

namespace tribosph::analysis {

void EnergyLedger::advance(const Observables& o, double dt) {
    const double half = 0.5 * dt;
    work_drive_ += half * (previous_.power_drive + o.power_drive);
    work_dissipation_ += half * (previous_.power_dissipation + o.power_dissipation);
    work_load_ += half * (previous_.power_load + o.power_load);
    work_interface_ += half * (previous_.power_interface + o.power_interface);
    heat_viscosity_ += half * (previous_.power_viscosity + o.power_viscosity);
    previous_ = o;
}

}  // namespace tribosph::analysis
