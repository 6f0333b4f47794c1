#!/usr/bin/python3
"""Estimates of where the model of SPEC.md sticks and slips, derived from its force laws.

Usage: /usr/bin/python3 scripts/stick_slip_estimates.py [CONFIG.toml] [--kx K1,K2,...]
       (default configs/paper/reference-16k.toml and k_x/K = 0.2, 2, 20, 200, 2000)

The slider is treated as a rigid body: its lowest layer (N_f particles) is held by the SPH shear
stiffness mu a_CG = 4.5e4 N/m per particle, three to six orders above the interface springs of
this range. The corrugation it slides over is summed from the actual positions of the two
bodies' facing layers. Each body has its material and CG level (the keys `[slider]` and
`[substrate]`: `material` = "" for the [material] section, the paper's bcc Fe, a name of
configs/materials.toml, or an inline table of its six keys; `n_l`, 0 for model.n_l): n atoms
per cubic cell (sc 1, bcc 2, fcc 4), a_CG = N_l a, M_CG = n N_l^3 m, h0 = eta (M_CG/rho0)^(1/3);
its sizes (model.slider_um, model.substrate_um) must be whole numbers of its a_CG. The
substrate's top layer holds the particles at ((i+1/2) a_sub, (j+1/2) a_sub), j < L_sub,y/a_sub
(every j with model.periodic_y), in x a lattice without end (the periodic track's minimum image
over L_sub,x; on a finite track its ends are ignored, the reduced model slides on without end).
The slider's lowest layer lies g above it (at the start model.gap_a_cg (a_sl + a_sub)/2) at
((i+1/2) a_sl + x_offset, (j+1/2) a_sl), i < L_x/a_sl, j < L_y/a_sl; with
slider.lattice_angle_deg = theta != 0 the points of that lattice for all i, j are turned by theta
about the block's centre C = (L_x/2, L_y/2) and kept where they lie in the block (0 <= q_x < L_x,
0 <= q_y < L_y), then shifted by x_offset (model.slider_x_offset_um); N_f of them, N = N_f n_z
particles (n_z = L_z/a_sl), each on its drive spring K. At a rigid shift X of the slider along x
(X = 0: the configured start) and height g, eq. (12) over every pair within range h (h_ij =
(h0_sl + h0_sub)/2, interface.cutoff = "h", or a_sub, "a_cg"), dx = x_sl - x_sub, r =
sqrt(dx^2 + dy^2 + g^2) < h, gives the layer's totals
  F_x(X, g) = sum k_x (h - r) dx / r,  F_z(X, g) = sum k_z (h - r) g / r,
  U(X, g) = sum k_x (h - r)^2 / 2,  so that F_x = -dU/dX at fixed g,
periodic in X with the substrate's a_CG (tabulated over [0, a_sub)): the corrugation that the
lowest layer crosses once per a_sub (only k_x enters it; k_z sets the height). For aligned equal
lattices (theta = 0, a_sl = a_sub: every particle at the same phase) it is N_f times that of one
particle over a line of the substrate; turned or mismatched lattices add up at different phases
and cancel in part (structural lubricity). "a_CG" below is a_sub where it is a length of
sliding (a passage), the mean (a_sl + a_sub)/2 where it is a height.

1. Height: the slider's anchors hold it at the initial gap gap0 in z with N K (eq. 11); the
   interface pushes up and the load L down. The height where they balance,
     <F_z>_X (g) = N K (g - gap0) + L,
   averaged over one a_sub of sliding (the slider at V) or at the start X = 0 (at rest). At high
   k_x the initial gap is far below it: the slider is launched (SPEC-literal start), which
   `drive.slider_start_height = "equilibrium"` avoids.
2. Barrier vs kinetic energy: the barrier of the lowest layer is dU = max U - min U at the
   equilibrium height (barrier_layer_J; barrier_J is it per particle, dU/N_f); the kinetic energy
   that carries it over is that of the whole slider relative to the substrate, N M_CG V^2 / 2.
   They are equal at V_KE = sqrt(2 dU / (N M_CG)): below V_KE a slider at V is stopped within
   one a_sub unless the drive pushes it over.
3. Prandtl-Tomlinson parameter: eta = max(-U'') / K_eff, the largest negative curvature of the
   corrugation of the whole lowest layer over the stiffness that holds it: K_eff = the drive
   springs of all N particles (N K) in series with the shear coupling of the lowest layer to the
   layers above (a chain of n_z layers of N_f particles, each held by N_f K, coupled by
   N_f mu a_sl). eta > 1: the quasi-static drive has several equilibria per a_sub, the slider
   sticks and slips (the boundary k_x*). The same per particle (max(-U'')/N_f) held by K + its
   coupling mu a_sl: eta_1 (far below 1: the lowest layer cannot stick on its own). Below
   eta = 1 a quasi-statically driven slider follows its anchors smoothly, at the velocity
   V K_eff / (K_eff + U''): slowest, V / (1 + eta_plus), where U'' is largest
   (eta_plus = max U'' / K_eff), so below V/2 (counted as sticking) once eta_plus > 1.
4. Drive response: tau_PT = 2 pi sqrt(M_CG/K) (the same for the whole slider, N M_CG on N K)
   against the passage time a_sub/V; equal at V_resp = a_sub / tau_PT. Above V_resp the drive is
   too slow to follow the corrugation (inertial sliding); a slider started at rest needs about
   tau_PT/4 to reach V, i.e. a travel of about V tau_PT / 4 ... V tau_PT / 2 of its anchors,
   which on the 16k substrate (40 a_CG of free travel) fits only below V_fit = 2 L_free / tau_PT.

5. The reduced model (--reduced V1,V2,... [--gamma G1,...] [--passages N]): the rigid slider
   of 1.-3. integrated in time: its displacement X (all N particles together, mass N M_CG of the
   slider's particles) on its N drive springs K (eq. 11), damped relative to V by eq. (10)
   (gamma_dis N M_CG (v - V)), against the lowest layer's total corrugation force F_x(X) of
   eq. (12) at the balanced sliding height (tabulated on 4096 points of [0, a_sub), linear in
   between), started at V. Velocity Verlet with dt = min(tau_PT, a_sub/V)/64; 5/gamma_dis of
   transient, then a window of --passages passages of a_sub (default 400). Per case: the mean CoF
   of eqs. (13)-(15) evaluated on the rigid slider's lowest layer (F_fri = N_f K (V t - X) + F_x
   over F_nor = N_f K (gap0 - g) + F_z: the layer's own springs plus the interface's totals)
   with its 95 % interval from batch means of the passage means (the rule of summary.json:
   blocks of 1 + ceil(8 (tau - 1/2)) passages, null below 10 blocks; for a rigid slider it is
   -(1 - N_f/N) times the drive's: the lowest layer's own springs pull with N_f/N of the drive,
   the layers above push it through the solid, which eq. (13) does not count), the ratio of
   means <F_fri>/<F_nor> with summary.json's ratio-estimator interval over the same passages
   (blocks from the residual F_fri - R F_nor; the SPH runs' headline), the drive's mean force on
   the whole slider and drive_cof = that over the mean F_nor of eq. (14) on the lowest layer
   (the denominator of the SPH runs' drive CoF, W_drive / (a_CG <F_nor>), so that the two
   compare; the interface's own normal force <F_z> is interface_normal_N), the stick fraction
   (time with v < V/2) and the work split per a_sub: the drive's work, the damping's loss, and
   the interface's (0: at a fixed height eq. (12) is conservative in X; the SPH model's
   interface loss comes from the height changing as it slides, which this model freezes).
6. Structural lubricity (--lubricity ANGLES [--slider-n-l N1,N2,...] [--slider-um X,Y,Z[;...]]
   [--kx K] [--velocity V] [--gamma G] [--passages N]; default configuration
   configs/paper/periodic-16k.toml): per slider.lattice_angle_deg theta and slider level N_l
   (slider.n_l; --slider-um sets model.slider_um, one size for all levels or one per level,
   ';'-separated), the corrugation of 1.-3. and the reduced run of 5.: one Markdown row each of
   theta, a_CG(slider)/a_CG(substrate), N_f, the layer's barrier dU (J), the amplitude of F_x(X)
   (half its peak-to-peak, N), eta, and the reduced run's drive CoF, stick fraction and ratio of
   means with its interval. A slider size that is not a whole number of its a_CG is reported
   with the levels that fit, exit status 2.

With --json the numbers are printed as one JSON object (used by scripts/plot_figures.py).
"""
import argparse
import copy
import json
import math
import os
import sys
import tomllib

import numpy as np

AVOGADRO = 6.02214076e23
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
MATERIALS = os.path.join(ROOT, "configs", "materials.toml")

# SPEC §7 defaults, overridden by the keys of the configuration file.
DEFAULTS = {
    "material": {"shear_modulus_GPa": 52.5, "density_g_cm3": 7.86, "a_bcc_angstrom": 2.85,
                 "atomic_mass_g_mol": 55.845},
    "model": {"n_l": 3000, "slider_um": [17.1, 17.1, 8.55], "substrate_um": [51.3, 17.1, 8.55],
              "gap_a_cg": 1.0, "slider_x_offset_um": 0.0, "periodic_x": False,
              "periodic_y": False},
    "slider": {"material": "", "n_l": 0, "lattice_angle_deg": 0.0},
    "substrate": {"material": "", "n_l": 0},
    "sph": {"eta": 1.2},
    "drive": {"velocity_m_s": 100.0, "K_N_m": 0.051, "gamma_dis_per_s": 1000.0},
    "interface": {"kx_over_K": 0.2, "ky_over_kx": 0.1, "kz_over_kx": 0.1, "cutoff": "h"},
    "load": {"normal_load_uN": 0.1},
}

KX_OVER_K = [0.2, 2.0, 20.0, 200.0, 2000.0]
ATOMS_PER_CELL = {"sc": 1, "bcc": 2, "fcc": 4}
MATERIAL_KEYS = ("lattice", "a_angstrom", "atomic_mass_g_mol", "density_g_cm3",
                 "shear_modulus_GPa", "bulk_modulus_GPa")
WHOLE_TOLERANCE = 1e-9  # as src/model/cg_model.cpp


class GeometryError(ValueError):
    """A configuration this model cannot build (a size that is not whole cells, a material)."""


def load_materials(path=MATERIALS):
    with open(path, "rb") as f:
        return tomllib.load(f)


def whole_cells(length, a):
    """Cells of size a in length, or None if not whole (the C++ rule: 1e-9 relative)."""
    n = length / a
    rounded = round(n)
    if rounded < 1 or abs(n - rounded) > WHOLE_TOLERANCE * n:
        return None
    return rounded


def fitting_levels(size_um, a_angstrom, n_l, count=4):
    """The CG levels nearest n_l at which every size is a whole number of a_CG (the divisors of
    the gcd of the sizes' cubic-cell counts), nearest first; [] if a size is not whole cells."""
    cells = [whole_cells(x * 1e-6, a_angstrom * 1e-10) for x in size_um]
    if None in cells:
        return []
    g = 0
    for c in cells:
        g = math.gcd(g, c)
    divisors = set()
    k = 1
    while k * k <= g:
        if g % k == 0:
            divisors.update((k, g // k))
        k += 1
    return sorted(divisors, key=lambda d: (abs(d - n_l), d))[:count]


class Body:
    """One body's CG lattice: material, level, a_CG, M_CG, h0 and its cells."""

    def __init__(self, name, choice, section, n_l, size_um, eta, materials):
        if choice in ("", None):
            mat = {"lattice": "bcc", "a_angstrom": section["a_bcc_angstrom"],
                   "atomic_mass_g_mol": section["atomic_mass_g_mol"],
                   "density_g_cm3": section["density_g_cm3"],
                   "shear_modulus_GPa": section["shear_modulus_GPa"]}
            self.material = "[material]"
        elif isinstance(choice, str):
            if materials is None:
                materials = load_materials()
            if choice not in materials:
                raise GeometryError(f"{name}.material = \"{choice}\": no such material in "
                                    f"configs/materials.toml ({', '.join(materials)})")
            mat = materials[choice]
            self.material = choice
        elif isinstance(choice, dict):
            missing = [k for k in MATERIAL_KEYS if k not in choice]
            if missing:
                raise GeometryError(f"{name}.material: the inline table lacks {', '.join(missing)}")
            mat = choice
            self.material = "inline"
        else:
            raise GeometryError(f"{name}.material: a name or a table, not {choice!r}")
        if mat["lattice"] not in ATOMS_PER_CELL:
            raise GeometryError(f"{name}.material: lattice \"{mat['lattice']}\" is not sc, bcc or fcc")
        self.name = name
        self.lattice = mat["lattice"]
        self.atoms_per_cell = ATOMS_PER_CELL[self.lattice]
        self.a_angstrom = mat["a_angstrom"]
        self.n_l = n_l
        self.a = n_l * mat["a_angstrom"] * 1e-10
        self.m_atom = mat["atomic_mass_g_mol"] * 1e-3 / AVOGADRO
        self.M = self.atoms_per_cell * n_l ** 3 * self.m_atom
        self.rho0 = mat["density_g_cm3"] * 1e3
        self.h0 = eta * (self.M / self.rho0) ** (1 / 3)
        self.mu = mat["shear_modulus_GPa"] * 1e9
        self.size_um = list(size_um)
        self.size = [x * 1e-6 for x in size_um]
        self.cells = []
        for axis, length in zip("xyz", self.size):
            c = whole_cells(length, self.a)
            if c is None:
                levels = fitting_levels(size_um, self.a_angstrom, n_l)
                hint = (f"; levels that fit its size {size_um} um: {', '.join(map(str, levels))}"
                        if levels else "")
                raise GeometryError(
                    f"the {name} {axis} size {length * 1e6:g} um is {length / self.a:.6g} CG cells "
                    f"of a_CG = {self.a * 1e6:.6g} um ({name}.n_l = {n_l}, {self.lattice} "
                    f"a = {self.a_angstrom} angstrom), not a whole number{hint}")
            self.cells.append(c)


class Model:
    """The CG numbers of SPEC §1-2, the constants of eqs. (10)-(12) of one configuration and the
    corrugation of the slider's lowest layer over the substrate's top layer (module docstring)."""

    def __init__(self, config, materials=None):
        c = {s: dict(v) for s, v in DEFAULTS.items()}
        for section, values in config.items():
            if section in c:
                c[section].update(values)
        mat, mod = c["material"], c["model"]
        self.n_l = mod["n_l"]
        eta = c["sph"]["eta"]
        self.slider = Body("slider", c["slider"]["material"], mat, c["slider"]["n_l"] or self.n_l,
                           mod["slider_um"], eta, materials)
        self.substrate = Body("substrate", c["substrate"]["material"], mat,
                              c["substrate"]["n_l"] or self.n_l, mod["substrate_um"], eta, materials)
        sl, sub = self.slider, self.substrate
        self.periodic_x, self.periodic_y = bool(mod["periodic_x"]), bool(mod["periodic_y"])
        self.a_sl, self.a_sub = sl.a, sub.a
        self.a = sub.a                      # the corrugation's period: one passage
        self.a_gap = 0.5 * (sl.a + sub.a)   # the unit of heights (model.gap_a_cg)
        self.M = sl.M                       # the driven particles' mass
        self.mu = sl.mu
        cutoff = c["interface"]["cutoff"]
        if cutoff == "h":
            self.h = 0.5 * (sl.h0 + sub.h0)
        elif cutoff == "a_cg":
            self.h = sub.a
        else:
            raise GeometryError(f"interface.cutoff = {cutoff!r}: \"h\" or \"a_cg\"")
        self.theta_deg = float(c["slider"]["lattice_angle_deg"])
        self.x_offset = mod["slider_x_offset_um"] * 1e-6
        self.layer_x, self.layer_y = self._lowest_layer()
        self.n_f = len(self.layer_x)
        self.n_z = sl.cells[2]
        self.n = self.n_f * self.n_z
        self.free_travel = (mod["substrate_um"][0] - mod["slider_um"][0]
                            - mod["slider_x_offset_um"]) * 1e-6
        self.gap0 = mod["gap_a_cg"] * self.a_gap
        self.phase0 = self.x_offset % self.a  # the start's phase over the substrate
        d = c["drive"]
        self.K = d["K_N_m"]
        self.gamma = d["gamma_dis_per_s"]
        self.V = d["velocity_m_s"]
        i = c["interface"]
        self.kx_over_K = i["kx_over_K"]
        self.ky_over_kx = i["ky_over_kx"]
        self.kz_over_kx = i["kz_over_kx"]
        self.load = c["load"]["normal_load_uN"] * 1e-6
        self._pair_list = None
        self._gaps = {}

    def k(self, kx_over_K):
        kx = kx_over_K * self.K
        return kx, self.kz_over_kx * kx

    # --- the geometry of the two facing layers ---
    def _lowest_layer(self):
        """x, y of the slider's lowest layer at X = 0 (flat arrays)."""
        a = self.a_sl
        nx, ny = self.slider.cells[0], self.slider.cells[1]
        if self.theta_deg == 0.0:
            i, j = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
            return ((i + 0.5) * a + self.x_offset).ravel(), ((j + 0.5) * a).ravel()
        lx, ly = self.slider.size[0], self.slider.size[1]
        cx, cy = 0.5 * lx, 0.5 * ly
        reach = int(math.ceil(math.hypot(nx, ny) / 2)) + 2
        i0, j0 = nx // 2, ny // 2
        i, j = np.meshgrid(np.arange(i0 - reach, i0 + reach + 1),
                           np.arange(j0 - reach, j0 + reach + 1), indexing="ij")
        ux, uy = (i + 0.5) * a - cx, (j + 0.5) * a - cy
        t = math.radians(self.theta_deg)
        cs, sn = math.cos(t), math.sin(t)
        qx, qy = cx + cs * ux - sn * uy, cy + sn * ux + cs * uy
        keep = (qx >= 0) & (qx < lx) & (qy >= 0) & (qy < ly)
        return qx[keep] + self.x_offset, qy[keep]

    def _pairs(self):
        """The slider-substrate pairs that come within range h for some X in [0, a_sub]: their
        dx at X = 0 (dx = dx0 + X), dy, and how many pairs share them (equal pairs counted once,
        to 1e-12 a_sub), found from each point's neighbouring lattice rows and columns."""
        if self._pair_list is not None:
            return self._pair_list
        a, h = self.a_sub, self.h
        qx, qy = self.layer_x, self.layer_y
        # columns: x_sub = (i + 1/2) a in [qx - h, qx + h + a]; rows: y_sub in [qy - h, qy + h]
        ncol = int(math.floor((2 * h + a) / a)) + 2
        nrow = int(math.floor(2 * h / a)) + 2
        cols = np.ceil((qx - h) / a - 0.5)[:, None] + np.arange(ncol)
        rows = np.ceil((qy - h) / a - 0.5)[:, None] + np.arange(nrow)
        dx0 = qx[:, None] - (cols + 0.5) * a
        dy = qy[:, None] - (rows + 0.5) * a
        okx = (dx0 > -h - a - 1e-9 * a) & (dx0 < h + 1e-9 * a)
        oky = np.abs(dy) < h
        if not self.periodic_y:
            oky &= (rows >= 0) & (rows < self.substrate.cells[1])
        ok = okx[:, :, None] & oky[:, None, :]
        DX = np.broadcast_to(dx0[:, :, None], ok.shape)[ok]
        DY = np.broadcast_to(dy[:, None, :], ok.shape)[ok]
        quantum = 1e-12 * a
        keys = np.rint(np.stack([DX, DY], axis=1) / quantum).astype(np.int64)
        _, first, counts = np.unique(keys, axis=0, return_index=True, return_counts=True)
        self._pair_list = (DX[first], DY[first], counts.astype(float))
        return self._pair_list

    # --- eq. (12) summed over the pairs: the lowest layer's totals ---
    def corrugation(self, kx_over_K, X, g):
        """(U, F_x, F_z) of the whole lowest layer at the rigid shifts X (array) and height g:
        eq. (12) over every pair within range (module docstring)."""
        kx, kz = self.k(kx_over_K)
        X = np.asarray(X, dtype=float)
        shape = X.shape
        X = X.ravel()
        X = np.where((X >= 0) & (X <= self.a), X, np.mod(X, self.a))
        dx0, dy, w = self._pairs()
        c = dy * dy + g * g
        rho = np.sqrt(np.maximum(self.h * self.h - c, 0.0))  # the reach in x at this height
        near = (c < self.h * self.h) & (dx0 < rho) & (dx0 > -rho - self.a)
        dx0, c, w = dx0[near], c[near], w[near]
        U, Fx, Fz = (np.zeros(len(X)) for _ in range(3))
        step = max(1, 2 ** 20 // max(1, len(dx0)))
        for s in range(0, len(X), step):
            dx = X[s:s + step, None] + dx0
            r = np.sqrt(dx * dx + c)
            o = np.where(r < self.h, self.h - r, 0.0)
            U[s:s + step] = (0.5 * kx) * ((o * o) @ w)
            Fx[s:s + step] = kx * ((o * dx / r) @ w)
            Fz[s:s + step] = (kz * g) * ((o / r) @ w)
        return U.reshape(shape), Fx.reshape(shape), Fz.reshape(shape)

    def f_z(self, kx_over_K, X, g):
        """F_z per particle of the lowest layer (the total over N_f)."""
        return self.corrugation(kx_over_K, X, g)[2] / self.n_f

    def u_x(self, kx_over_K, X, g):
        """U per particle of the lowest layer (the total over N_f)."""
        return self.corrugation(kx_over_K, X, g)[0] / self.n_f

    def phases(self, n=2001):
        return np.linspace(0.0, self.a, n)

    def equilibrium_gap(self, kx_over_K, sliding=True):
        """Height g where <F_z> = N K (g - gap0) + L (bisection): averaged over one a_sub, or at
        the start X = 0."""
        key = (kx_over_K, sliding)
        if key in self._gaps:
            return self._gaps[key]
        X = self.phases(257)[:-1] if sliding else np.zeros(1)

        def net(g):
            return (self.corrugation(kx_over_K, X, g)[2].mean()
                    - self.n * self.K * (g - self.gap0) - self.load)

        lo, hi = 0.5 * self.a_gap, self.h + self.load / (self.n * self.K) + self.a_gap
        f_lo, f_hi = net(lo), net(hi)
        if f_lo < 0:
            self._gaps[key] = lo
            return lo
        # Bisection to 1e-6 of the bracket, then the Illinois variant of false position down to
        # a few ulps (each net(g) sums every pair at 256 phases: ~25 of them, not ~55).
        while hi - lo > 1e-6 * self.a_gap:
            mid = 0.5 * (lo + hi)
            f_mid = net(mid)
            if f_mid > 0:
                lo, f_lo = mid, f_mid
            else:
                hi, f_hi = mid, f_mid
        side = 0
        for _ in range(100):
            if hi - lo <= 1e-15 * hi:
                break
            mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo) if f_hi != f_lo else 0.5 * (lo + hi)
            if not lo < mid < hi:
                mid = 0.5 * (lo + hi)
                if not lo < mid < hi:  # adjacent doubles
                    break
            f_mid = net(mid)
            if f_mid > 0:
                lo, f_lo = mid, f_mid
                if side > 0:
                    f_hi *= 0.5
                side = 1
            elif f_mid < 0:
                hi, f_hi = mid, f_mid
                if side < 0:
                    f_lo *= 0.5
                side = -1
            else:
                lo = hi = mid
        self._gaps[key] = 0.5 * (lo + hi)
        return self._gaps[key]

    def barrier(self, kx_over_K, g):
        """max U - min U of the whole lowest layer over one a_sub."""
        U = self.corrugation(kx_over_K, self.phases(), g)[0]
        return U.max() - U.min()

    def fx_amplitude(self, kx_over_K, g):
        """Half the peak-to-peak of the lowest layer's F_x(X) over one a_sub."""
        Fx = self.corrugation(kx_over_K, self.phases(), g)[1]
        return 0.5 * (Fx.max() - Fx.min())

    def curvature_range(self, kx_over_K, g):
        """Largest negative and largest positive curvature of the whole layer's U over one a_sub."""
        X = self.phases(4001)
        U = self.corrugation(kx_over_K, X, g)[0]
        d2 = np.gradient(np.gradient(U, X), X)
        return max(0.0, -d2.min()), max(0.0, d2.max())

    def stiffness_at_bottom(self):
        """Stiffness of the whole slider against a rigid x-displacement of its lowest layer: a
        chain of n_z layers, each held by its N_f drive springs (N_f K), neighbouring layers
        coupled by the shear stiffness N_f mu a_sl (mu a_sl^2 / a_sl per particle)."""
        layer = self.n_f * self.K
        shear = self.n_f * self.mu * self.a_sl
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
        U, Fx, _ = self.corrugation(kx_over_K, self.phases(), g)
        dU = U.max() - U.min()
        curvature, positive = self.curvature_range(kx_over_K, g)
        k_eff = self.stiffness_at_bottom()
        launch = self.corrugation(kx_over_K, np.zeros(1), self.gap0)[2][0]
        return {
            "kx_over_K": kx_over_K,
            "launch_force_N": launch,
            "gap_static_a_cg": g_static / self.a_gap,
            "gap_sliding_a_cg": g / self.a_gap,
            "overlap_sliding_a_cg": (self.h - g) / self.a_gap,
            "barrier_J": dU / self.n_f,
            "barrier_layer_J": dU,
            "fx_amplitude_N": 0.5 * (Fx.max() - Fx.min()),
            "v_ke_m_s": math.sqrt(2 * dU / (self.n * self.M)),
            "v_ke_one_particle_m_s": math.sqrt(2 * dU / self.n_f / self.M),
            "eta": curvature / k_eff,
            "eta_plus": positive / k_eff,
            "eta_one_particle": curvature / self.n_f / (self.K + self.mu * self.a_sl),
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
        sl, sub = self.slider, self.substrate
        return {
            "n_l": self.n_l, "a_cg_m": self.a, "M_cg_kg": self.M, "h0_m": self.h,
            "h0_over_a_cg": self.h / self.a_gap, "n_f": self.n_f, "n": self.n, "K_N_m": self.K,
            "load_N": self.load,
            "slider": {"material": sl.material, "lattice": sl.lattice, "n_l": sl.n_l,
                       "a_cg_m": sl.a, "M_cg_kg": sl.M, "h0_m": sl.h0,
                       "lattice_angle_deg": self.theta_deg},
            "substrate": {"material": sub.material, "lattice": sub.lattice, "n_l": sub.n_l,
                          "a_cg_m": sub.a, "M_cg_kg": sub.M, "h0_m": sub.h0},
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
    _, fx_tab, fz_tab = model.corrugation(kx_over_K, X_tab, g)
    tau_pt = model.pt_period()
    dt = min(tau_pt, a / V) / 64.0
    per_passage = max(1, round(a / V / dt))
    dt = a / V / per_passage  # whole steps per passage
    transient = 5.0 / gamma if gamma > 0 else 10 * tau_pt
    n_transient = int(math.ceil(transient / (a / V))) * per_passage
    total = n_transient + passages * per_passage
    mass = n * M
    layer_z = n_f * K * (model.gap0 - g)  # the lowest layer's own z springs

    def fx(X):
        u = (X % a) / a * table
        i = int(u)
        w = u - i
        return fx_tab[i] * (1 - w) + fx_tab[(i + 1) % table] * w, fz_tab[i] * (1 - w) + fz_tab[(i + 1) % table] * w

    X, v, t = 0.0, V, 0.0
    f_int, f_n = fx(X)
    acc = (n * K * (V * t - X) - gamma * mass * (v - V) + f_int) / mass
    fri_units, nor_units, drive_units = [], [], []
    fri_sum = nor_sum = drive_sum = damp = 0.0
    stick = 0
    for step in range(1, total + 1):
        # Velocity Verlet; the damping's velocity term taken at the half step.
        v_half = v + 0.5 * dt * acc
        X += dt * v_half
        t += dt
        f_int, f_n = fx(X)
        force = n * K * (V * t - X) + f_int
        v = (v_half + 0.5 * dt * (force / mass + gamma * V)) / (1.0 + 0.5 * dt * gamma)
        acc = (force - gamma * mass * (v - V)) / mass
        if step > n_transient:
            fri_sum += n_f * K * (V * t - X) + f_int
            nor_sum += layer_z + f_n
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
    # The interface's mean normal force <F_z> (the load and the z springs balance it).
    interface_normal = float(np.mean(nor)) - layer_z
    return {"kx_over_K": kx_over_K, "V_m_s": V, "gamma_dis_per_s": gamma,
            "gap_a_cg": g / model.a_gap, "dt_s": dt, "transient_s": n_transient * dt,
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
    sl, sub = s["slider"], s["substrate"]
    if (sl["a_cg_m"], sl["M_cg_kg"], sl["lattice_angle_deg"]) != (sub["a_cg_m"], sub["M_cg_kg"], 0.0):
        print(f"slider {sl['material']} ({sl['lattice']}) N_l = {sl['n_l']}: a_CG = "
              f"{sl['a_cg_m'] * 1e6:.5g} um, M_CG = {sl['M_cg_kg']:.5g} kg, turned by "
              f"{sl['lattice_angle_deg']:g} deg; substrate {sub['material']} ({sub['lattice']}) "
              f"N_l = {sub['n_l']}: a_CG = {sub['a_cg_m'] * 1e6:.5g} um, M_CG = "
              f"{sub['M_cg_kg']:.5g} kg; h0 above: the interface's range h")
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


def _floats(text):
    return [float(x) for x in text.split(",")] if text else []


def lubricity_case(config, theta_deg, slider_n_l, slider_um, kx_over_K, V, gamma, passages,
                   materials=None):
    """One row of the structural-lubricity study (the module's point 6): the configuration with
    slider.lattice_angle_deg = theta_deg, slider.n_l = slider_n_l (None: as configured) and
    model.slider_um = slider_um (None: as configured)."""
    cfg = copy.deepcopy(config)
    cfg.setdefault("slider", {})["lattice_angle_deg"] = theta_deg
    if slider_n_l is not None:
        cfg["slider"]["n_l"] = slider_n_l
    if slider_um is not None:
        cfg.setdefault("model", {})["slider_um"] = list(slider_um)
    model = Model(cfg, materials)
    e = model.estimates(kx_over_K)
    r = reduced_run(model, kx_over_K, V, gamma, passages)
    return {"lattice_angle_deg": theta_deg, "slider_n_l": model.slider.n_l,
            "substrate_n_l": model.substrate.n_l, "a_cg_ratio": model.a_sl / model.a_sub,
            "n_f": model.n_f, "n": model.n, "kx_over_K": kx_over_K, "V_m_s": V,
            "gamma_dis_per_s": gamma, "passages": passages,
            "gap_sliding_a_cg": e["gap_sliding_a_cg"], "barrier_layer_J": e["barrier_layer_J"],
            "fx_amplitude_N": e["fx_amplitude_N"], "eta": e["eta"], "eta_plus": e["eta_plus"],
            "drive_cof": r["drive_cof"], "stick_fraction": r["stick_fraction"],
            "ratio_of_means_cof": r["ratio_of_means_cof"],
            "ratio_of_means_cof_ci95": r["ratio_of_means_cof_ci95"],
            "ratio_blocks": r["ratio_blocks"], "mean_F_nor_N": r["mean_F_nor_N"],
            "drive_force_N": r["drive_force_N"]}


def print_lubricity(rows):
    print("| theta (deg) | N_l slider | a_CG sl/sub | N_f | k_x/K | V (m/s) | gamma_dis (1/s) | "
          "barrier dU layer (J) | F_x amplitude (N) | eta | drive CoF | stick fraction | "
          "ratio of means | 95 % |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        ci = "null" if r["ratio_of_means_cof_ci95"] is None else f"{r['ratio_of_means_cof_ci95']:.2g}"
        print(f"| {r['lattice_angle_deg']:g} | {r['slider_n_l']} | {r['a_cg_ratio']:.4g} | "
              f"{r['n_f']} | {r['kx_over_K']:g} | {r['V_m_s']:g} | {r['gamma_dis_per_s']:g} | "
              f"{r['barrier_layer_J']:.3e} | {r['fx_amplitude_N']:.3e} | {r['eta']:.3g} | "
              f"{r['drive_cof']:.4g} | {r['stick_fraction']:.3f} | "
              f"{r['ratio_of_means_cof']:.4g} | {ci} |")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("config", nargs="?", help="configuration (default configs/paper/"
                   "reference-16k.toml; with --lubricity configs/paper/periodic-16k.toml)")
    p.add_argument("--kx", help="comma-separated k_x/K values (default "
                   + ",".join(f"{k:g}" for k in KX_OVER_K) + "; 200 with --lubricity)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--reduced", help="comma-separated velocities V (m/s): run the reduced model")
    p.add_argument("--velocity", help="comma-separated velocities V (m/s) for --reduced or "
                   "--lubricity (default: the config's drive.velocity_m_s)")
    p.add_argument("--gamma", help="comma-separated gamma_dis (1/s) for --reduced or --lubricity "
                   "(default: the config's)")
    p.add_argument("--passages", type=int, default=400, help="window of --reduced and "
                   "--lubricity, in passages of a_CG (of the substrate)")
    p.add_argument("--lubricity", help="comma-separated slider.lattice_angle_deg values: the "
                   "structural-lubricity study (point 6)")
    p.add_argument("--slider-n-l", help="comma-separated slider.n_l values for --lubricity")
    p.add_argument("--slider-um", help="model.slider_um X,Y,Z for --lubricity, one size for all "
                   "levels or one per --slider-n-l level, ';'-separated")
    args = p.parse_args()
    config_path = args.config or os.path.join(
        ROOT, "configs/paper", "periodic-16k.toml" if args.lubricity else "reference-16k.toml")
    with open(config_path, "rb") as f:
        config = tomllib.load(f)
    try:
        if args.lubricity:
            return lubricity_main(args, config)
        model = Model(config)
    except GeometryError as err:
        print(f"stick_slip_estimates.py: {config_path}: {err}", file=sys.stderr)
        return 2
    ks = _floats(args.kx) or KX_OVER_K
    if args.reduced or args.velocity:
        gammas = _floats(args.gamma) or [model.gamma]
        rows = [reduced_run(model, k, v, gm, args.passages)
                for k in ks for gm in gammas for v in _floats(args.reduced or args.velocity)]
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


def lubricity_main(args, config):
    base = Model(config)
    angles = _floats(args.lubricity)
    levels = [int(x) for x in args.slider_n_l.split(",")] if args.slider_n_l else [None]
    sizes = [None]
    if args.slider_um:
        sizes = [[float(x) for x in s.split(",")] for s in args.slider_um.split(";")]
        if any(len(s) != 3 for s in sizes):
            raise GeometryError(f"--slider-um {args.slider_um}: X,Y,Z (um) per size")
        if len(sizes) not in (1, len(levels)):
            raise GeometryError(f"--slider-um: {len(sizes)} sizes for {len(levels)} levels; give "
                                "one size or one per level")
    if len(sizes) == 1:
        sizes = sizes * len(levels)
    ks = _floats(args.kx) or [200.0]
    velocities = _floats(args.velocity or args.reduced) or [base.V]
    gammas = _floats(args.gamma) or [base.gamma]
    materials = load_materials()
    # Every case's geometry first, so that a size that does not fit stops before any run.
    for level, size in zip(levels, sizes):
        for theta in angles:
            cfg = copy.deepcopy(config)
            cfg.setdefault("slider", {})["lattice_angle_deg"] = theta
            if level is not None:
                cfg["slider"]["n_l"] = level
            if size is not None:
                cfg.setdefault("model", {})["slider_um"] = size
            try:
                Model(cfg, materials)
            except GeometryError as err:
                raise GeometryError(f"{err} (--slider-n-l picks the level, --slider-um X,Y,Z the "
                                    "slider's size)") from None
    rows = []
    for level, size in zip(levels, sizes):
        for theta in angles:
            for k in ks:
                for gm in gammas:
                    for v in velocities:
                        rows.append(lubricity_case(config, theta, level, size, k, v, gm,
                                                   args.passages, materials))
    if args.json:
        print(json.dumps(rows, indent=1))
    else:
        print_lubricity(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
