#include "analysis/energy_ledger.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tribosph::analysis {

double EnergyBalance::error() const {
    if (!std::isfinite(residual) || !std::isfinite(scale))
        return std::numeric_limits<double>::quiet_NaN();
    return std::abs(residual) / std::max(scale, std::numeric_limits<double>::min());
}

EnergyBalance energy_balance(double d_kinetic, double d_internal, double d_spring,
                             double work_drive, double work_dissipation, double work_load,
                             double work_interface) {
    const double terms[] = {d_kinetic,        d_internal, d_spring,      work_drive,
                            work_dissipation, work_load,  work_interface};
    double scale = 0.0;
    for (const double t : terms) scale = std::max(scale, std::abs(t));  // NaN propagates
    if (std::any_of(std::begin(terms), std::end(terms), [](double t) { return !std::isfinite(t); }))
        scale = std::numeric_limits<double>::quiet_NaN();
    const double stored = d_kinetic + d_internal + d_spring;
    const double work = work_drive + work_dissipation + work_load + work_interface;
    return {stored - work, scale};
}

void EnergyLedger::advance(const Observables& o, double dt) {
    const double half = 0.5 * dt;
    work_drive_ += half * (previous_.power_drive + o.power_drive);
    work_dissipation_ += half * (previous_.power_dissipation + o.power_dissipation);
    work_load_ += half * (previous_.power_load + o.power_load);
    work_interface_ += half * (previous_.power_interface + o.power_interface);
    heat_viscosity_ += half * (previous_.power_viscosity + o.power_viscosity);
    previous_ = o;
    scale_max_ = std::max(scale_max_, balance().scale);
}

void EnergyLedger::mark_reference() {
    if (has_reference_) return;
    reference_residual_ = balance().residual;
    has_reference_ = true;
}

EnergyBalance EnergyLedger::drift_since_reference() const {
    const EnergyBalance now = balance();
    const double scale = std::isfinite(now.scale) ? std::max(scale_max_, now.scale) : now.scale;
    return {now.residual - (has_reference_ ? reference_residual_ : 0.0), scale};
}

EnergyBalance EnergyLedger::balance() const {
    return energy_balance(previous_.kinetic - kinetic_start_, previous_.internal - internal_start_,
                          previous_.spring - spring_start_, work_drive_, work_dissipation_,
                          work_load_, work_interface_);
}

}  // namespace tribosph::analysis
