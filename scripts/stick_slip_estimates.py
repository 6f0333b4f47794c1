#!/usr/bin/python3
"""Estimates of where the model of SPEC.md sticks and slips, derived from its force laws.

Usage: /usr/bin/python3 scripts/stick_slip_estimates.py [CONFIG.toml] [--kx K1,K2,...]
       (default configs/paper/reference-16k.toml and k_x/K = 0.2, 2, 20, 200, 2000)

The slider is treated as a rigid body: its lowest layer (N_f particles) is held by the SPH shear
stiffness mu a_CG = 4.5e4 N/m per particle, three to six orders above the interface springs of
this range, and the two lattices are commensurate (same a_CG), so every particle of the lowest
layer sees the substrate at the same phase X and the interface forces of eq. (12) add up
coherently. Per particle of the lowest layer, at height g above the substrate's top layer and
phase X, eq. (12) against the substrate particles at dx = X + i a_CG (dy = 0; those at dy = a_CG
are out of range for g > 0.68 a_CG) gives
  f_x = k_x (h - r) dx / r,  f_z = k_z (h - r) g / r,  r = sqrt(dx^2 + g^2) < h,
and at fixed g, f_x = -dU/dX with U(X) = sum_i k_x (h - r_i)^2 / 2: the corrugation that the
lowest layer crosses once per a_CG (only k_x enters it; k_z sets the height).

1. Height: the slider's anchors hold it at the initial gap a_CG in z with N K (eq. 11); the
   interface pushes up and the load L down. The height where they balance,
     N_f <f_z>_X (g) = N K (g - a_CG) + L,
   averaged over one a_CG of sliding (the slider at V) or at the starting phase X0 (at rest;
   model.slider_x_offset_um modulo a_CG: 0 over the substrate's particles, a_CG/2 over its
   hollows). At high k_x the
   initial gap a_CG is far below it: the slider is launched (SPEC-literal start), which
   `model.start_height = "equilibrium"` avoids.
2. Barrier vs kinetic energy: the barrier per particle of the lowest layer is
   dU = max U - min U at the equilibrium height; the kinetic energy that carries it over is that
   of the whole slider relative to the substrate, (N/N_f) M_CG V^2 / 2 per particle of the lowest
   layer. They are equal at V_KE = sqrt(2 N_f dU / (N M_CG)): below V_KE a slider at V is
   stopped within one a_CG unless the drive pushes it over.
3. Prandtl-Tomlinson parameter: eta = N_f max(-U'') / K_eff, the largest negative curvature of
   the corrugation of the whole lowest layer over the stiffness that holds it: K_eff = the drive
   springs of all N particles (N K) in series with the shear coupling of the lowest layer to the
   layers above (a chain of n_z layers of N_f particles, each held by N_f K, coupled by
   N_f mu a_CG). eta > 1: the quasi-static drive has several equilibria per a_CG, the slider
   sticks and slips (the boundary k_x*). The same for one particle alone, held by K + its
   coupling mu a_CG: eta_1 (far below 1: the lowest layer cannot stick on its own). Below
   eta = 1 a quasi-statically driven slider follows its anchors smoothly, at the velocity
   V K_eff / (K_eff + N_f U''): slowest, V / (1 + eta_plus), where U'' is largest
   (eta_plus = N_f max U'' / K_eff), so below V/2 (counted as sticking) once eta_plus > 1.
4. Drive response: tau_PT = 2 pi sqrt(M_CG/K) (the same for the whole slider, N M_CG on N K)
   against the passage time a_CG/V; equal at V_resp = a_CG / tau_PT. Above V_resp the drive is
   too slow to follow the corrugation (inertial sliding); a slider started at rest needs about
   tau_PT/4 to reach V, i.e. a travel of about V tau_PT / 4 ... V tau_PT / 2 of its anchors,
   which on the 16k substrate (40 a_CG of free travel) fits only below V_fit = 2 L_free / tau_PT.

5. The reduced model (--reduced V1,V2,... [--gamma G1,...] [--passages N]): the rigid slider
   of 1.-3. integrated in time: its displacement X (all N particles together, mass N M_CG) on
   its N drive springs K (eq. 11), damped relative to V by eq. (10) (gamma_dis N M_CG (v - V)),
   against the corrugation force N_f f_x(X) of eq. (12) at the balanced sliding height, started
   at V. Velocity Verlet with dt = min(tau_PT, a_CG/V)/64; 5/gamma_dis of transient, then a
   window of --passages passages of a_CG (default 400). Per case: the mean CoF of eqs. (13)-(15)
   evaluated on the rigid slider's lowest layer (N_f [K (V t - X) + f_x] over N_f [K (gap0 - g)
   + f_z]) with its 95 % interval from batch means of the passage means (the rule of
   summary.json: blocks of 1 + ceil(8 (tau - 1/2)) passages, null below 10 blocks; for a rigid
   slider it is -(1 - N_f/N) times the drive's: the lowest layer's own springs pull with N_f/N
   of the drive, the layers above push it through the solid, which eq. (13) does not count),
   the ratio of means <F_fri>/<F_nor> with summary.json's ratio-estimator interval over the
   same passages (blocks from the residual F_fri - R F_nor; the SPH runs' headline),
   the drive's mean force on the whole slider and drive_cof = that over the mean F_nor of eq.
   (14) on the lowest layer (the denominator of the SPH runs' drive CoF, W_drive / (a_CG
   <F_nor>), so that the two compare; the interface's own normal force N_f <f_z> is
   interface_normal_N), the stick fraction (time with v < V/2) and the work split per
   a_CG: the drive's work, the damping's loss, and the interface's (0: at a fixed height eq. (12)
   is conservative in X; the SPH model's interface loss comes from the height changing as it
   slides, which this model freezes).

With --json the numbers are printed as one JSON object (used by scripts/plot_figures.py).
"""
import argparse
import json
import math
import os
import sys
import tomllib

import numpy as np

AVOGADRO = 6.02214076e23

# SPEC §7 defaults, overridden by the keys of the configuration file.
DEFAULTS = {
    "material": {"shear_modulus_GPa": 52.5, "density_g_cm3": 7.86, "a_bcc_angstrom": 2.85,
                 "atomic_mass_g_mol": 55.845},
    "model": {"n_l": 3000, "slider_um": [17.1, 17.1, 8.55], "substrate_um": [51.3, 17.1, 8.55],
              "gap_a_cg": 1.0, "slider_x_offset_um": 0.0},
    "sph": {"eta": 1.2},
    "drive": {"velocity_m_s": 100.0, "K_N_m": 0.051, "gamma_dis_per_s": 1000.0},
    "interface": {"kx_over_K": 0.2, "ky_over_kx": 0.1, "kz_over_kx": 0.1},
    "load": {"normal_load_uN": 0.1},
}

KX_OVER_K = [0.2, 2.0, 20.0, 200.0, 2000.0]


class Model:
    """The CG numbers of SPEC §1-2 and the constants of eqs. (10)-(12) of one configuration."""

    def __init__(self, config):
        c = {s: dict(v) for s, v in DEFAULTS.items()}
        for section, values in config.items():
            if section in c:
                c[section].update(values)
        mat, mod = c["material"], c["model"]
        self.n_l = mod["n_l"]
        self.a = self.n_l * mat["a_bcc_angstrom"] * 1e-10
        self.M = 2 * self.n_l ** 3 * mat["atomic_mass_g_mol"] * 1e-3 / AVOGADRO
        rho0 = mat["density_g_cm3"] * 1e3
        self.h = c["sph"]["eta"] * (self.M / rho0) ** (1 / 3)
        self.mu = mat["shear_modulus_GPa"] * 1e9
        cells = [round(x * 1e-6 / self.a) for x in mod["slider_um"]]
        self.n_f = cells[0] * cells[1]
        self.n_z = cells[2]
        self.n = self.n_f * self.n_z
        self.free_travel = (mod["substrate_um"][0] - mod["slider_um"][0]
                            - mod["slider_x_offset_um"]) * 1e-6
        self.gap0 = mod["gap_a_cg"] * self.a
        self.phase0 = (mod["slider_x_offset_um"] * 1e-6) % self.a  # X of the start
        d = c["drive"]
        self.K = d["K_N_m"]
        self.gamma = d["gamma_dis_per_s"]
        self.V = d["velocity_m_s"]
        i = c["interface"]
        self.kx_over_K = i["kx_over_K"]
        self.ky_over_kx = i["ky_over_kx"]
        self.kz_over_kx = i["kz_over_kx"]
        self.load = c["load"]["normal_load_uN"] * 1e-6

    def k(self, kx_over_K):
        kx = kx_over_K * self.K
        return kx, self.kz_over_kx * kx

    # --- eq. (12) summed over the substrate line below one particle of the lowest layer ---
    def _pairs(self, X, g):
        dx = np.asarray(X)[..., None] + self.a * np.arange(-3, 4)
        r = np.sqrt(dx * dx + g * g)
        overlap = np.where(r < self.h, self.h - r, 0.0)
        return dx, r, overlap

    def f_z(self, kx_over_K, X, g):
        _, kz = self.k(kx_over_K)
        _, r, o = self._pairs(X, g)
        return (kz * o * g / r).sum(axis=-1)

    def u_x(self, kx_over_K, X, g):
        kx, _ = self.k(kx_over_K)
        _, _, o = self._pairs(X, g)
        return (0.5 * kx * o * o).sum(axis=-1)

    def phases(self, n=2001):
        return np.linspace(0.0, self.a, n)

    def equilibrium_gap(self, kx_over_K, sliding=True):
        """Height g where N_f <f_z> = N K (g - gap0) + L (bisection): averaged over one a_CG, or
        at the starting phase."""
        X = self.phases(257)[:-1] if sliding else np.full(1, self.phase0)

        def net(g):
            return self.n_f * self.f_z(kx_over_K, X, g).mean() - self.n * self.K * (g - self.gap0) - self.load

        lo, hi = 0.5 * self.a, self.h + self.load / (self.n * self.K) + self.a
        if net(lo) < 0:
            return lo
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if net(mid) > 0 else (lo, mid)
        return 0.5 * (lo + hi)

    def barrier(self, kx_over_K, g):
        U = self.u_x(kx_over_K, self.phases(), g)
        return U.max() - U.min()

    def curvature_range(self, kx_over_K, g):
        """Largest negative and largest positive curvature of U over one a_CG."""
        X = self.phases(4001)
        U = self.u_x(kx_over_K, X, g)
        d2 = np.gradient(np.gradient(U, X), X)
        return max(0.0, -d2.min()), max(0.0, d2.max())

    def stiffness_at_bottom(self):
        """Stiffness of the whole slider against a rigid x-displacement of its lowest layer: a
        chain of n_z layers, each held by its N_f drive springs (N_f K), neighbouring layers
        coupled by the shear stiffness N_f mu a_CG (mu a_CG^2 / a_CG per particle)."""
        layer = self.n_f * self.K
        shear = self.n_f * self.mu * self.a
        # Eliminate the layers from the top down: the top layer is held by `layer` alone.
        k = layer
        for _ in range(self.n_z - 1):
            k = layer + 1.0 / (1.0 / k + 1.0 / shear)
        return k

    def pt_period(self):
        return 2 * math.pi * math.sqrt(self.M / self.K)

    def estimates(self, kx_over_K):
        g_static = self.equilibrium_gap(kx_over_K, sliding=False)
        g = self.equilibrium_gap(kx_over_K, sliding=True)
        dU = self.barrier(kx_over_K, g)
        curvature, positive = self.curvature_range(kx_over_K, g)
        k_eff = self.stiffness_at_bottom()
        launch = self.n_f * self.f_z(kx_over_K, np.full(1, self.phase0), self.gap0)[0]
        return {
            "kx_over_K": kx_over_K,
            "launch_force_N": launch,
            "gap_static_a_cg": g_static / self.a,
            "gap_sliding_a_cg": g / self.a,
            "overlap_sliding_a_cg": (self.h - g) / self.a,
            "barrier_J": dU,
            "v_ke_m_s": math.sqrt(2 * self.n_f * dU / (self.n * self.M)),
            "v_ke_one_particle_m_s": math.sqrt(2 * dU / self.M),
            "eta": self.n_f * curvature / k_eff,
            "eta_plus": self.n_f * positive / k_eff,
            "eta_one_particle": curvature / (self.K + self.mu * self.a),
        }

    def boundary_k(self, lo=0.01, hi=1e7):
        """k_x/K where eta = 1 (bisection in log k), None if eta < 1 over [lo, hi]."""
        f = lambda k: self.estimates(k)["eta"] - 1.0
        if f(hi) < 0:
            return None
        if f(lo) > 0:
            return lo
        for _ in range(60):
            mid = math.sqrt(lo * hi)
            lo, hi = (mid, hi) if f(mid) < 0 else (lo, mid)
        return math.sqrt(lo * hi)

    def summary(self, ks):
        tau = self.pt_period()
        return {
            "n_l": self.n_l, "a_cg_m": self.a, "M_cg_kg": self.M, "h0_m": self.h,
            "h0_over_a_cg": self.h / self.a, "n_f": self.n_f, "n": self.n, "K_N_m": self.K,
            "load_N": self.load,
            "slider_stiffness_N_m": self.stiffness_at_bottom(),
            "drive_stiffness_N_m": self.n * self.K,
            "pt_period_s": tau,
            "v_resp_m_s": self.a / tau,
            "free_travel_m": self.free_travel,
            "v_fit_m_s": 2 * self.free_travel / tau,
            "damping_time_s": 2.0 / self.gamma if self.gamma > 0 else math.inf,
            "eta_boundary_kx_over_K": self.boundary_k(),
            "cases": [self.estimates(k) for k in ks],
        }


def _t975(dof):
    """0.975 quantile of Student's t: tabulated to 8, Cornish-Fisher beyond (as in C++)."""
    small = [math.nan, 12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836,
             2.446911851, 2.364624252, 2.306004135]
    if dof < len(small):
        return small[dof]
    z, v = 1.959963984540054, float(dof)
    return (z + (z ** 3 + z) / (4 * v) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * v * v)
            + (3 * z ** 7 + 19 * z ** 5 + 17 * z ** 3 - 15 * z) / (384 * v ** 3)
            + (79 * z ** 9 + 776 * z ** 7 + 1482 * z ** 5 - 1920 * z ** 3 - 945 * z) / (92160 * v ** 4))


def _block_length(y, k=8.0, scale=None):
    """Units per block by summary.json's rule: 1 + ceil(k (tau - 1/2)), tau the integrated
    autocorrelation time of y (Sokal's window; 1/2 for a series constant to rounding of `scale`,
    by default its largest magnitude; None when no window up to n/4 closes)."""
    n = len(y)
    tau = 0.5
    scale = np.abs(y).max() if scale is None else scale
    if n >= 4 and np.ptp(y) > 1e-12 * scale:
        c = y - y.mean()
        c0 = float(c @ c)
        for lag in range(1, n // 4 + 1):
            tau += float(c[:-lag] @ c[lag:]) / c0
            if lag >= 5.0 * tau:
                break
        else:
            return None
    return 1 + math.ceil(k * max(0.0, tau - 0.5) - 1e-9)


def _blocks(y, block):
    """The means of consecutive blocks of `block` units (an incomplete last one dropped)."""
    blocks = len(y) // block if block else 0
    return y[: blocks * block].reshape(blocks, block).mean(axis=1) if blocks else y[:0]


def batch_interval(units, min_blocks=10, k=8.0):
    """(mean, 95 % half-width or None, blocks) of a series of unit means, by summary.json's rule."""
    y = np.asarray(units, dtype=float)
    means = _blocks(y, _block_length(y, k) or len(y))
    blocks = len(means)
    mean = float(means.mean()) if blocks else math.nan
    if blocks < max(min_blocks, 2):
        return mean, None, blocks
    return mean, _t975(blocks - 1) * float(means.std(ddof=1)) / math.sqrt(blocks), blocks


def ratio_interval(y_units, x_units, min_blocks=10, k=8.0):
    """(ratio of means, 95 % half-width or None, blocks) of y over x by summary.json's ratio
    estimator: R = sum y / sum x, blocks from the correlation of the residual y - R x, the
    half-width t s_d / (sqrt(B) |mean x_b|) of the block residuals d_b = y_b - R x_b; None below
    min_blocks blocks or where the denominator's own interval holds zero."""
    y, x = np.asarray(y_units, dtype=float), np.asarray(x_units, dtype=float)
    ratio = float(y.sum() / x.sum())
    scale = max(np.abs(y).max(), np.abs(ratio * x).max())
    block = _block_length(y - ratio * x, k, scale) or len(y)
    yb, xb = _blocks(y, block), _blocks(x, block)
    blocks = len(xb)
    if blocks < max(min_blocks, 2):
        return ratio, None, blocks
    t = _t975(blocks - 1)
    if abs(xb.mean()) <= t * float(xb.std(ddof=1)) / math.sqrt(blocks):
        return ratio, None, blocks
    r = float(yb.sum() / xb.sum())
    return ratio, t * float((yb - r * xb).std(ddof=1)) / (math.sqrt(blocks) * abs(xb.mean())), blocks


def reduced_run(model, kx_over_K, V, gamma, passages=400):
    """The rigid-slider Prandtl-Tomlinson model (see the module's point 5) for one case."""
    a, M, K, n, n_f = model.a, model.M, model.K, model.n, model.n_f
    g = model.equilibrium_gap(kx_over_K, sliding=True)
    table = 4096
    X_tab = np.arange(table) * a / table
    kx, kz = model.k(kx_over_K)
    dx, r, o = model._pairs(X_tab + model.phase0, g)
    fx_tab = (kx * o * dx / r).sum(axis=-1)
    fz_tab = (kz * o * g / r).sum(axis=-1)
    tau_pt = model.pt_period()
    dt = min(tau_pt, a / V) / 64.0
    per_passage = max(1, round(a / V / dt))
    dt = a / V / per_passage  # whole steps per passage
    transient = 5.0 / gamma if gamma > 0 else 10 * tau_pt
    n_transient = int(math.ceil(transient / (a / V))) * per_passage
    total = n_transient + passages * per_passage
    mass = n * M

    def fx(X):
        u = (X % a) / a * table
        i = int(u)
        w = u - i
        return fx_tab[i] * (1 - w) + fx_tab[(i + 1) % table] * w, fz_tab[i] * (1 - w) + fz_tab[(i + 1) % table] * w

    X, v, t = 0.0, V, 0.0
    f_int, f_n = fx(X)
    acc = (n * K * (V * t - X) - gamma * mass * (v - V) + n_f * f_int) / mass
    fri_units, nor_units, drive_units = [], [], []
    fri_sum = nor_sum = drive_sum = damp = 0.0
    stick = 0
    for step in range(1, total + 1):
        # Velocity Verlet; the damping's velocity term taken at the half step.
        v_half = v + 0.5 * dt * acc
        X += dt * v_half
        t += dt
        f_int, f_n = fx(X)
        force = n * K * (V * t - X) + n_f * f_int
        v = (v_half + 0.5 * dt * (force / mass + gamma * V)) / (1.0 + 0.5 * dt * gamma)
        acc = (force - gamma * mass * (v - V)) / mass
        if step > n_transient:
            fri_sum += n_f * (K * (V * t - X) + f_int)
            nor_sum += n_f * (K * (model.gap0 - g) + f_n)
            drive_sum += n * K * (V * t - X)
            damp += gamma * mass * (v - V) ** 2 * dt
            stick += v < 0.5 * V
            if (step - n_transient) % per_passage == 0:
                fri_units.append(fri_sum / per_passage)
                nor_units.append(nor_sum / per_passage)
                drive_units.append(drive_sum / per_passage)
                fri_sum = nor_sum = drive_sum = 0.0
    fri, nor = np.array(fri_units), np.array(nor_units)
    mean_cof, ci, blocks = batch_interval(fri / nor)
    ratio, ratio_ci, ratio_blocks = ratio_interval(fri, nor)
    drive = float(np.mean(drive_units))
    # The interface's mean normal force N_f <f_z> (the load and the z springs balance it).
    interface_normal = float(np.mean(nor)) - n_f * K * (model.gap0 - g)
    return {"kx_over_K": kx_over_K, "V_m_s": V, "gamma_dis_per_s": gamma,
            "gap_a_cg": g / a, "dt_s": dt, "transient_s": n_transient * dt,
            "passages": passages, "mean_cof": mean_cof, "mean_cof_ci95": ci, "blocks": blocks,
            "ratio_of_means_cof": ratio, "ratio_of_means_cof_ci95": ratio_ci,
            "ratio_blocks": ratio_blocks,
            "drive_force_N": drive, "drive_cof": drive / float(nor.mean()),
            "interface_normal_N": interface_normal,
            "mean_F_fri_N": float(fri.mean()), "mean_F_nor_N": float(nor.mean()),
            "stick_fraction": stick / (passages * per_passage),
            "drive_work_per_a_cg_J": drive * a, "damping_loss_per_a_cg_J": damp / passages,
            "interface_loss_per_a_cg_J": 0.0}


def print_reduced(rows):
    print("| k_x/K | V (m/s) | gamma_dis (1/s) | gap (a_CG) | mean CoF (13)-(15) | 95 % | blocks | "
          "drive force (N) | drive CoF | stick fraction | drive work / a_CG (J) | damping / a_CG (J) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        ci = "null" if r["mean_cof_ci95"] is None else f"{r['mean_cof_ci95']:.2g}"
        print(f"| {r['kx_over_K']:g} | {r['V_m_s']:g} | {r['gamma_dis_per_s']:g} | {r['gap_a_cg']:.4f} | "
              f"{r['mean_cof']:.4g} | {ci} | {r['blocks']} | {r['drive_force_N']:.3e} | "
              f"{r['drive_cof']:.4g} | "
              f"{r['stick_fraction']:.3f} | {r['drive_work_per_a_cg_J']:.3e} | "
              f"{r['damping_loss_per_a_cg_J']:.3e} |")


def load(path):
    with open(path, "rb") as f:
        return Model(tomllib.load(f))


def print_table(s):
    print(f"N_l = {s['n_l']}: a_CG = {s['a_cg_m'] * 1e6:.4g} um, M_CG = {s['M_cg_kg']:.5g} kg, "
          f"h0 = {s['h0_m'] * 1e6:.5g} um = {s['h0_over_a_cg']:.5f} a_CG, N_f = {s['n_f']}, N = {s['n']}")
    print(f"drive: N K = {s['drive_stiffness_N_m']:.4g} N/m; with the shear coupling of the lowest "
          f"layer K_eff = {s['slider_stiffness_N_m']:.4g} N/m")
    print(f"tau_PT = 2 pi sqrt(M_CG/K) = {s['pt_period_s'] * 1e6:.5g} us; V_resp = a_CG/tau_PT = "
          f"{s['v_resp_m_s']:.4g} m/s; damping time 2/gamma_dis = {s['damping_time_s'] * 1e3:.3g} ms")
    print(f"free travel on the substrate {s['free_travel_m'] * 1e6:.4g} um: a start from rest "
          f"(anchor travel ~ V tau_PT/2) fits below V_fit = {s['v_fit_m_s']:.4g} m/s")
    kb = s["eta_boundary_kx_over_K"]
    print(f"PT parameter eta = 1 at k_x = {kb:.4g} K" if kb else "eta < 1 over the whole range")
    print()
    print("| k_x/K | launch force at gap a_CG (N) | gap at rest (a_CG) | gap sliding (a_CG) | "
          "overlap h-g (a_CG) | barrier dU (J) | V_KE (m/s) | V_KE one particle (m/s) | eta | eta_plus | "
          "eta one particle |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for c in s["cases"]:
        print(f"| {c['kx_over_K']:g} | {c['launch_force_N']:.3e} | {c['gap_static_a_cg']:.5f} | "
              f"{c['gap_sliding_a_cg']:.5f} | {c['overlap_sliding_a_cg']:.5f} | {c['barrier_J']:.3e} | "
              f"{c['v_ke_m_s']:.3g} | {c['v_ke_one_particle_m_s']:.3g} | {c['eta']:.3g} | "
              f"{c['eta_plus']:.3g} | {c['eta_one_particle']:.2e} |")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    p.add_argument("config", nargs="?", default=os.path.join(root, "configs/paper/reference-16k.toml"))
    p.add_argument("--kx", default=",".join(f"{k:g}" for k in KX_OVER_K),
                   help="comma-separated k_x/K values")
    p.add_argument("--json", action="store_true")
    p.add_argument("--reduced", help="comma-separated velocities V (m/s): run the reduced model")
    p.add_argument("--gamma", help="comma-separated gamma_dis (1/s) for --reduced (default: the config's)")
    p.add_argument("--passages", type=int, default=400, help="window of --reduced, in passages of a_CG")
    args = p.parse_args()
    model = load(args.config)
    ks = [float(k) for k in args.kx.split(",")]
    if args.reduced:
        gammas = [float(g) for g in args.gamma.split(",")] if args.gamma else [model.gamma]
        rows = [reduced_run(model, k, float(v), gm, args.passages)
                for k in ks for gm in gammas for v in args.reduced.split(",")]
        if args.json:
            print(json.dumps(rows, indent=1))
        else:
            print_reduced(rows)
        return 0
    s = model.summary(ks)
    if args.json:
        print(json.dumps(s, indent=1))
    else:
        print_table(s)
    return 0


if __name__ == "__main__":
    sys.exit(main())
