// The energy ledger's drift measure (what the energy guard checks): the residual's change since
// a reference step, over the largest budget term seen so far.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/energy_ledger.hpp"

namespace tribosph::analysis {
namespace {

/// An observation with kinetic energy `kinetic` [J] and interface power `power` [W].
Observables state(double kinetic, double power) {
    Observables o;
    o.kinetic = kinetic;
    o.power_interface = power;
    return o;
}

TEST(EnergyLedger, DriftLeavesOutTheOffsetBeforeTheReference) {
    EnergyLedger ledger;
    ledger.start(state(0.0, 0.0));
    // One step of 1 s: the power jumps from 0 to 2 W, the trapezoid credits 1 J, the kinetic
    // energy gained 2 J: a residual of 1 J that stays.
    ledger.advance(state(2.0, 2.0), 1.0);
    EXPECT_DOUBLE_EQ(ledger.balance().residual, 1.0);
    ledger.mark_reference();
    // Then 2 W for 8 s, the kinetic energy rising with it: no residual added.
    ledger.advance(state(18.0, 2.0), 8.0);
    EXPECT_DOUBLE_EQ(ledger.balance().residual, 1.0);
    EXPECT_NEAR(ledger.balance().error(), 1.0 / 18.0, 1e-15);
    const EnergyBalance drift = ledger.drift_since_reference();
    EXPECT_DOUBLE_EQ(drift.residual, 0.0);
    EXPECT_DOUBLE_EQ(drift.scale, 18.0);
    // A second mark keeps the first reference.
    ledger.mark_reference();
    ledger.advance(state(20.5, 2.0), 1.0);  // 0.5 J from nowhere
    EXPECT_DOUBLE_EQ(ledger.drift_since_reference().residual, 0.5);
}

TEST(EnergyLedger, DriftScaleDoesNotPassThroughZeroWhenEnergySwingsBack) {
    EnergyLedger ledger;
    ledger.start(state(0.0, 0.0));
    ledger.mark_reference();
    ledger.advance(state(4.0, 8.0), 1.0);     // the interface gives 4 J
    ledger.advance(state(0.01, -16.0), 1.0);  // and takes them back, 0.01 J left over
    const EnergyBalance whole = ledger.balance();
    EXPECT_NEAR(whole.residual, 0.01, 1e-15);
    EXPECT_NEAR(whole.scale, 0.01, 1e-15);  // every term is back near zero
    EXPECT_NEAR(whole.error(), 1.0, 1e-12);
    const EnergyBalance drift = ledger.drift_since_reference();
    EXPECT_DOUBLE_EQ(drift.scale, 4.0);  // the largest term so far
    EXPECT_NEAR(drift.error(), 0.0025, 1e-15);
}

TEST(EnergyLedger, SavedStateCarriesTheReferenceAndTheLargestTerm) {
    EnergyLedger a;
    a.start(state(0.0, 0.0));
    a.advance(state(2.0, 2.0), 1.0);
    a.mark_reference();
    a.advance(state(7.0, 0.0), 1.0);
    EnergyLedger b;
    b.restore(a.save());
    EXPECT_EQ(b.drift_since_reference().residual, a.drift_since_reference().residual);
    EXPECT_EQ(b.drift_since_reference().scale, a.drift_since_reference().scale);
    b.mark_reference();  // restored as marked: kept
    EXPECT_EQ(b.drift_since_reference().residual, a.drift_since_reference().residual);
}

TEST(EnergyLedger, ANonFiniteTermMakesTheDriftNaN) {
    EnergyLedger ledger;
    ledger.start(state(0.0, 0.0));
    ledger.mark_reference();
    ledger.advance(state(NAN, 1.0), 1.0);
    EXPECT_TRUE(std::isnan(ledger.drift_since_reference().error()));
}

}  // namespace
}  // namespace tribosph::analysis
