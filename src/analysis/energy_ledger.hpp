#pragma once

#include "analysis/observables.hpp"

namespace tribosph::analysis {

/// The energy balance of SPEC §6 over seven terms: the changes of the kinetic, internal and
/// spring energies and the works of the drive, dissipation, load and interface springs.
struct EnergyBalance {
    double residual;  ///< ΔE_kin + ΔE_int + ΔE_spring − ΣW
    double scale;     ///< the largest |term|
    /// |residual| / scale: energy_balance_error; NaN if a term is not finite.
    double error() const;
};
EnergyBalance energy_balance(double d_kinetic, double d_internal, double d_spring,
                             double work_drive, double work_dissipation, double work_load,
                             double work_interface);

/// Cumulative work of each external force since t = 0, integrated from the powers of successive
/// observations with the trapezoidal rule (so the budget closes to O(dt²)), and the stored
/// energies at t = 0, so that the balance can be checked as the run goes. Read-only observer.
///
/// For a guard against a scheme that creates energy it also keeps the largest budget term seen
/// so far and, once marked, the residual at a reference step: the balance's drift since then
/// leaves out what the first steps' quadrature left behind (a power that rises from zero) and is
/// measured against a scale that does not pass through zero when energy swings back and forth.
class EnergyLedger {
  public:
    void start(const Observables& o) {
        previous_ = o;
        kinetic_start_ = o.kinetic, internal_start_ = o.internal, spring_start_ = o.spring;
    }
    /// Adds the work done over the step of length dt that ends at observation `o`.
    void advance(const Observables& o, double dt);

    double work_drive() const { return work_drive_; }
    double work_dissipation() const { return work_dissipation_; }
    double work_load() const { return work_load_; }
    double work_interface() const { return work_interface_; }
    double heat_viscosity() const { return heat_viscosity_; }
    /// The balance from t = 0 to the last observation.
    EnergyBalance balance() const;
    /// E_int(last observation) − E_int(t = 0).
    double internal_change() const { return previous_.internal - internal_start_; }

    /// Takes the present residual as the reference of drift_since_reference (once; later calls
    /// keep the first).
    void mark_reference();
    /// The residual's change since the reference step, with the largest |term| of the balance
    /// over every observation so far as its scale (the residual alone before a reference).
    EnergyBalance drift_since_reference() const;

    /// The running sums, the stored energies at t = 0 and the previous observation: all a
    /// checkpoint needs to continue the ledger exactly.
    struct Saved {
        Observables previous;
        double work_drive = 0, work_dissipation = 0, work_load = 0, work_interface = 0;
        double heat_viscosity = 0;
        double kinetic_start = 0, internal_start = 0, spring_start = 0;
        double scale_max = 0, reference_residual = 0;
        bool has_reference = false;
    };
    Saved save() const {
        return {previous_,       work_drive_,     work_dissipation_,   work_load_,
                work_interface_, heat_viscosity_, kinetic_start_,      internal_start_,
                spring_start_,   scale_max_,      reference_residual_, has_reference_};
    }
    void restore(const Saved& s) {
        previous_ = s.previous;
        work_drive_ = s.work_drive;
        work_dissipation_ = s.work_dissipation;
        work_load_ = s.work_load;
        work_interface_ = s.work_interface;
        heat_viscosity_ = s.heat_viscosity;
        kinetic_start_ = s.kinetic_start;
        internal_start_ = s.internal_start;
        spring_start_ = s.spring_start;
        scale_max_ = s.scale_max;
        reference_residual_ = s.reference_residual;
        has_reference_ = s.has_reference;
    }

  private:
    Observables previous_;
    double work_drive_ = 0, work_dissipation_ = 0, work_load_ = 0, work_interface_ = 0;
    double heat_viscosity_ = 0;
    double kinetic_start_ = 0, internal_start_ = 0, spring_start_ = 0;
    double scale_max_ = 0, reference_residual_ = 0;
    bool has_reference_ = false;
};

}  // namespace tribosph::analysis
