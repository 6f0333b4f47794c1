#pragma once

#include "analysis/observables.hpp"

namespace tribosph::analysis {

/// Cumulative work of each external force since t = 0, integrated from the powers of successive
/// observations with the trapezoidal rule (so the budget closes to O(dt²)). Read-only observer.
class EnergyLedger {
  public:
    void start(const Observables& o) { previous_ = o; }
    /// Adds the work done over the step of length dt that ends at observation `o`.
    void advance(const Observables& o, double dt);

    double work_drive() const { return work_drive_; }
    double work_dissipation() const { return work_dissipation_; }
    double work_load() const { return work_load_; }
    double work_interface() const { return work_interface_; }
    double heat_viscosity() const { return heat_viscosity_; }

    /// The running sums and the previous observation: all a checkpoint needs to continue the
    /// ledger exactly.
    struct Saved {
        Observables previous;
        double work_drive = 0, work_dissipation = 0, work_load = 0, work_interface = 0;
        double heat_viscosity = 0;
    };
    Saved save() const {
        return {previous_,  work_drive_,     work_dissipation_,
                work_load_, work_interface_, heat_viscosity_};
    }
    void restore(const Saved& s) {
        previous_ = s.previous;
        work_drive_ = s.work_drive;
        work_dissipation_ = s.work_dissipation;
        work_load_ = s.work_load;
        work_interface_ = s.work_interface;
        heat_viscosity_ = s.heat_viscosity;
    }

  private:
    Observables previous_;
    double work_drive_ = 0, work_dissipation_ = 0, work_load_ = 0, work_interface_ = 0;
    double heat_viscosity_ = 0;
};

}  // namespace tribosph::analysis
