#!/usr/bin/env python3
"""Writes the comparison table of docs/lammps.md: LAMMPS's built-in
`pair_style granular hertz/material ... damping tsuji` (with and without
`limit_damping`) against `pair_style demcontact`, requested e against achieved
e and the peak attractive normal force.

Two equal spheres (R = 5 mm, rho = 2500 kg/m^3, E = 5e6 Pa, nu = 0.45,
friction 0.5), head-on at 1 m/s, dt = t_c/1300 (t_c: elastic Hertz contact
time), in the real LAMMPS (tests/lammps/two_spheres.in) through the
demcontact-lammps launcher (LAMMPS's own styles are unchanged in it).

    python3 tests/lammps/comparison_table.py [path/to/demcontact-lammps]

Default launcher: target/release/demcontact-lammps (cargo build --release
-p demcontact-lammps). The table replaces the text between the markers
<!-- comparison-table:begin --> and <!-- comparison-table:end --> in
docs/lammps.md.
"""
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DECK = os.path.join(ROOT, "tests", "lammps", "two_spheres.in")
REGISTERED = os.path.join(ROOT, "tests", "lammps", "registered.in")
DOC = os.path.join(ROOT, "docs", "lammps.md")
BEGIN, END = "<!-- comparison-table:begin -->", "<!-- comparison-table:end -->"

R, RHO, YOUNG, NU, MU, V = 0.005, 2500.0, 5e6, 0.45, 0.5, 1.0
REQUESTS = [0.1, 0.3, 0.5, 0.7, 0.9]


def granular(e, limit):
    # hertz/material E e nu; the tangential Mindlin spring with G from E and nu
    c = f"hertz/material {YOUNG!r} {e!r} {NU!r} damping tsuji tangential mindlin NULL 0.0 {MU!r}"
    return ("granular", c + (" limit_damping" if limit else ""))


def ours(law, sep):
    extra = " reference_speed 1" if law == "hertz" else ""
    return lambda e: (f"demcontact law {law} separation {sep} tangential mindlin{extra}", None)


MODELS = [
    ("LAMMPS `granular hertz/material ... damping tsuji`", lambda e: granular(e, False)),
    ("LAMMPS `granular ... damping tsuji limit_damping`", lambda e: granular(e, True)),
    ("demcontact `law tsuji separation force`", ours("tsuji", "force")),
    ("demcontact `law hertz separation force`", ours("hertz", "force")),
    ("demcontact `law tsuji separation overlap`", ours("tsuji", "overlap")),
]


def contact_time():
    m = RHO * 4.0 / 3.0 * math.pi * R**3
    mstar, rstar = m / 2, R / 2
    estar = 1.0 / (2 * (1 - NU * NU) / YOUNG)
    k = 4.0 / 3.0 * estar * math.sqrt(rstar)
    return 3.21807 * (mstar * V * V / k) ** 0.4 / V


def run(launcher, style, coeff, e, dt, gap, steps, workdir):
    args = [launcher, "-in", DECK, "-echo", "none", "-log", "none"]
    values = dict(register=REGISTERED, style=style, px=1, r1=R, r2=R, rho1=RHO, rho2=RHO, young=YOUNG,
                  poisson=NU, e=e, mu=MU, v=V, gap=gap, dt=dt, steps=steps, out="cmp")
    if coeff:
        values["builtin"] = 1
        values["coeff"] = coeff
    for k, v in values.items():
        args += ["-var", k, repr(v) if isinstance(v, float) else str(v)]
    out = subprocess.run(args, cwd=workdir, capture_output=True, text=True)
    text = out.stdout + out.stderr
    if out.returncode != 0 or "ERROR" in text:
        sys.exit(f"LAMMPS failed for {style} {coeff} e={e}:\n{text}")
    line = next(l for l in text.splitlines() if l.startswith("RESULT "))
    w = line.split()[1:]
    r = {w[i]: float(w[i + 1]) for i in range(0, len(w), 2)}
    # one line per step after the fix's "#" title line
    forces = [-float(l) for l in open(os.path.join(workdir, "cmp.forces")) if l.strip() and not l.startswith("#")]
    return (r["w2"] - r["w1"]) / (r["u1"] - r["u2"]), min(0.0, min(forces))


def main():
    launcher = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "target", "release", "demcontact-lammps")
    tc = contact_time()
    dt = tc / 1300
    gap = 0.37 * V * dt
    steps = int(3 * tc / dt) + 20
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for name, model in MODELS:
            cells = []
            for e in REQUESTS:
                style, coeff = model(e)
                achieved, pull = run(launcher, style, coeff, e, dt, gap, steps, d)
                cells.append(f"{achieved:.3f} / {pull:.2g} N" if pull < 0 else f"{achieved:.3f}")
            rows.append(f"| {name} | " + " | ".join(cells) + " |")
    head = "| pair style (achieved e / peak attraction) | " + " | ".join(f"e = {e}" for e in REQUESTS) + " |"
    table = "\n".join([head, "|---" * (len(REQUESTS) + 1) + "|"] + rows)
    table += f"\n\nTwo equal spheres, R = {R} m, rho = {RHO} kg/m^3, E = {YOUNG:g} Pa, nu = {NU}, head-on at {V} m/s, dt = t_c/1300."
    doc = open(DOC).read()
    if BEGIN in doc and END in doc:
        a, b = doc.index(BEGIN) + len(BEGIN), doc.index(END)
        open(DOC, "w").write(doc[:a] + "\n" + table + "\n" + doc[b:])
    print(table)


if __name__ == "__main__":
    main()
