#!/usr/bin/env python3
"""Writes the comparison table of docs/liggghts.md: LIGGGHTS's built-in
`model hertz` (with and without `limitForce on`) against `model demcontact`,
requested e against achieved e and the peak attractive normal force.

Two equal spheres (R = 5 mm, rho = 2500 kg/m^3, E = 5e6 Pa, nu = 0.45,
friction 0.5), head-on at 1 m/s, dt = t_c/1300 (t_c: elastic Hertz contact
time), run in the real LIGGGHTS (tests/liggghts/two_spheres.in) through the
demcontact-liggghts launcher (the built-in models are unchanged in it).

    python3 tests/liggghts/comparison_table.py [path/to/demcontact-liggghts]

Default launcher: target/release/demcontact-liggghts (cargo build --release
-p demcontact-liggghts). The table replaces the text between the markers
<!-- comparison-table:begin --> and <!-- comparison-table:end --> in
docs/liggghts.md. The collision and the running of a deck are
tests/hosts/comparison.py's, shared with LAMMPS's table.
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "hosts"))
from comparison import (NU, R, RHO, ROOT, V, YOUNG, REQUESTS, contact_time, deck_values, forces, restitution, run,
                        write_table)

DECK = os.path.join(ROOT, "tests", "liggghts", "two_spheres.in")
DOC = os.path.join(ROOT, "docs", "liggghts.md")

MODELS = [
    ("LIGGGHTS `hertz`", "hertz tangential history"),
    ("LIGGGHTS `hertz limitForce on`", "hertz tangential history limitForce on"),
    ("demcontact `law tsuji separation force` (default)", "demcontact tangential history"),
    ("demcontact `law hertz separation force`", "demcontact tangential history law hertz reference_speed 1"),
    ("demcontact `law tsuji separation overlap`", "demcontact tangential history separation overlap"),
]


def main():
    launcher = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "target", "release", "demcontact-liggghts")
    tc = contact_time()
    dt = tc / 1300.0
    gap = 17.3 * V * dt
    steps = int((gap / V + 3 * tc) / dt) + 10
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for e in REQUESTS:
            cells = []
            for _, model in MODELS:
                values = dict(deck_values(e, dt, gap, steps), model=model)
                achieved = restitution(run(launcher, DECK, values, d, f"LIGGGHTS for {model} e={e}"))
                f = forces(d, 2)
                cells.append(f"{achieved:.4f} / {100 * max(0.0, -min(f)) / max(f):.1f} %")
            rows.append(f"| {e:.1f} | " + " | ".join(cells) + " |")
    header = "| requested e | " + " | ".join(name for name, _ in MODELS) + " |"
    sep = "|---|" + "---|" * len(MODELS)
    table = "\n".join([
        f"Achieved e / peak attractive normal force (percent of the peak repulsive force). "
        f"Two spheres R = {R * 1e3:g} mm, rho = {RHO:g} kg/m^3, E = {YOUNG:g} Pa, nu = {NU}, "
        f"head-on at {V:g} m/s, dt = t_c/1300 = {dt:.3g} s; written by "
        f"`tests/liggghts/comparison_table.py`.",
        "",
        header,
        sep,
        *rows,
    ])
    write_table(DOC, table)


if __name__ == "__main__":
    main()
