#!/usr/bin/env python3
"""Writes the comparison table of docs/lammps.md: LAMMPS's built-in
`pair_style granular hertz/material ... damping tsuji` (with and without
`limit_damping`) and `pair_style gran/hertz/history` against `pair_style
demcontact`, requested e against achieved e and the peak attractive normal
force.

Two equal spheres (R = 5 mm, rho = 2500 kg/m^3, E = 5e6 Pa, nu = 0.45,
friction 0.5), head-on at 1 m/s, dt = t_c/1300 (t_c: elastic Hertz contact
time), in the real LAMMPS (tests/lammps/two_spheres.in) through the
demcontact-lammps launcher (LAMMPS's own styles are unchanged in it).

`gran/hertz/history` takes a damping coefficient gamma_n, not an e. Its
normal force, sqrt(R* delta) (k_n delta - m* gamma_n v_n), is the
viscoelastic Hertz law F = k delta^(3/2) + c delta^(1/2) delta' (Kuwabara &
Kono; the core's `law viscoelastic`, docs/physics.md) with k_n = 4/3 E* and
c = m* gamma_n sqrt(R*). gamma_n for a requested e at the impact speed V is
therefore taken from the core's calibration of that law (dc_calibrate: the
normalised d = c t0 sqrt(delta0) / m*, t0 = delta0 / V, delta0 =
(m* V^2 / k)^(2/5), k = 4/3 E* sqrt(R*)), i.e. gamma_n = d k t0 /
(m* sqrt(R*)): the overlap criterion without `limit_damping`, the force
criterion (F_n = max(0, F_s + F_d)) with it.

    python3 tests/lammps/comparison_table.py [path/to/demcontact-lammps]

Default launcher: target/release/demcontact-lammps (cargo build --release
-p demcontact-lammps); dc_calibrate is called in libdemcontact_lammps.so next
to it. The table replaces the text between the markers
<!-- comparison-table:begin --> and <!-- comparison-table:end --> in
docs/lammps.md. The collision and the running of a deck are
tests/hosts/comparison.py's, shared with LIGGGHTS's table.
"""
import ctypes

# a dc_error buffer: at least sizeof(dc_error) (include/demcontact.h: the
# message and the error as data), with room for the structure to grow
DC_ERROR_BYTES = 4096
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "hosts"))
from comparison import (MU, NU, R, RHO, ROOT, V, YOUNG, REQUESTS, contact_time, deck_values, effective, forces,
                        restitution, run, write_table)

DECK = os.path.join(ROOT, "tests", "lammps", "two_spheres.in")
REGISTERED = os.path.join(ROOT, "tests", "lammps", "registered.in")
DOC = os.path.join(ROOT, "docs", "lammps.md")


def granular(e, limit):
    # hertz/material E e nu; the tangential Mindlin spring with G from E and nu
    c = f"hertz/material {YOUNG!r} {e!r} {NU!r} damping tsuji tangential mindlin NULL 0.0 {MU!r}"
    return dict(style="granular", builtin=1, coeff=c + (" limit_damping" if limit else ""))


def hertz_history(core, limit):
    """gran/hertz/history with gamma_n from the core's viscoelastic
    calibration (module docs)."""
    def model(e):
        err = ctypes.create_string_buffer(DC_ERROR_BYTES)
        law, sep, d = ctypes.c_int32(), ctypes.c_int32(), ctypes.c_double()
        for status in (core.dc_normal_model_from_name(b"viscoelastic", ctypes.byref(law), err),
                       core.dc_separation_from_name(b"force" if limit else b"overlap", ctypes.byref(sep), err),
                       core.dc_calibrate(law, sep, ctypes.c_double(e), ctypes.byref(d), err)):
            if status != 0:
                sys.exit(f"dc_calibrate: {err.value.decode()}")
        mstar, rstar, estar = effective()
        kn = 4.0 / 3.0 * estar
        k = kn * math.sqrt(rstar)
        delta0 = (mstar * V * V / k) ** 0.4
        gamma_n = d.value * k * (delta0 / V) / (mstar * math.sqrt(rstar))
        style = f"gran/hertz/history {kn!r} NULL {gamma_n!r} NULL {MU!r} 1" + (" limit_damping" if limit else "")
        return dict(style=style, builtin=2)
    return model


def ours(law, sep):
    extra = " reference_speed 1" if law == "hertz" else ""
    return lambda e: dict(style=f"demcontact law {law} separation {sep} tangential mindlin{extra}")


def main():
    launcher = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "target", "release", "demcontact-lammps")
    core = ctypes.CDLL(os.path.join(os.path.dirname(os.path.abspath(launcher)), "libdemcontact_lammps.so"))
    models = [
        ("LAMMPS `granular hertz/material ... damping tsuji`", lambda e: granular(e, False)),
        ("LAMMPS `granular ... damping tsuji limit_damping`", lambda e: granular(e, True)),
        ("LAMMPS `gran/hertz/history`, gamma_n from the core's `law viscoelastic separation overlap`",
         hertz_history(core, False)),
        ("LAMMPS `gran/hertz/history ... limit_damping`, gamma_n from `law viscoelastic separation force`",
         hertz_history(core, True)),
        ("demcontact `law tsuji separation force`", ours("tsuji", "force")),
        ("demcontact `law hertz separation force`", ours("hertz", "force")),
        ("demcontact `law tsuji separation overlap`", ours("tsuji", "overlap")),
    ]
    tc = contact_time()
    dt = tc / 1300
    gap = 0.37 * V * dt
    steps = int(3 * tc / dt) + 20
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for name, model in models:
            cells = []
            for e in REQUESTS:
                values = dict(deck_values(e, dt, gap, steps), register=REGISTERED, **model(e))
                achieved = restitution(run(launcher, DECK, values, d, f"LAMMPS for {values['style']} e={e}"))
                pull = min(0.0, min(forces(d, 0)))
                cells.append(f"{achieved:.3f} / {pull:.2g} N" if pull < 0 else f"{achieved:.3f}")
            rows.append(f"| {name} | " + " | ".join(cells) + " |")
    head = "| pair style (achieved e / peak attraction) | " + " | ".join(f"e = {e}" for e in REQUESTS) + " |"
    table = "\n".join([head, "|---" * (len(REQUESTS) + 1) + "|"] + rows)
    table += f"\n\nTwo equal spheres, R = {R} m, rho = {RHO} kg/m^3, E = {YOUNG:g} Pa, nu = {NU}, head-on at {V} m/s, dt = t_c/1300."
    write_table(DOC, table)


if __name__ == "__main__":
    main()
