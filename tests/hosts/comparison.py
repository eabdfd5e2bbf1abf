"""What the comparison-table scripts of the hosts share
(tests/liggghts/comparison_table.py, tests/lammps/comparison_table.py): the
collision (two equal spheres, R = 5 mm, rho = 2500 kg/m^3, E = 5 MPa,
nu = 0.45, friction 0.5, head-on at 1 m/s), its elastic contact time, running
a host's two-sphere deck with `-var` values and reading its RESULT line and
per-step force file, and writing a table between two markers of a doc.
"""
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BEGIN, END = "<!-- comparison-table:begin -->", "<!-- comparison-table:end -->"

R, RHO, YOUNG, NU, MU, V = 0.005, 2500.0, 5e6, 0.45, 0.5, 1.0
REQUESTS = [0.1, 0.3, 0.5, 0.7, 0.9]


def effective():
    """m*, R*, E* of the two spheres."""
    m = RHO * 4.0 / 3.0 * math.pi * R**3
    return m / 2, R / 2, 1.0 / (2 * (1 - NU * NU) / YOUNG)


def contact_time():
    """Elastic Hertz contact time 3.21807 t0 at V."""
    mstar, rstar, estar = effective()
    k = 4.0 / 3.0 * estar * math.sqrt(rstar)
    return 3.21807 * (mstar * V * V / k) ** 0.4 / V


def deck_values(e, dt, gap, steps):
    """The `-var` values both hosts' two_spheres.in take."""
    return dict(px=1, r1=R, r2=R, rho1=RHO, rho2=RHO, young=YOUNG, poisson=NU, e=e, mu=MU, v=V, gap=gap, dt=dt,
                steps=steps, out="cmp")


def run(launcher, deck, values, workdir, what):
    """Runs `launcher -in deck` with `values` as -var pairs in `workdir`;
    returns the RESULT line's values and the per-step force on sphere 1
    (column `column` of cmp.forces, sign flipped: repulsive > 0)."""
    args = [os.path.abspath(launcher), "-in", deck, "-echo", "none", "-log", "none"]
    for k, v in values.items():
        args += ["-var", k, repr(v) if isinstance(v, float) else str(v)]
    out = subprocess.run(args, cwd=workdir, capture_output=True, text=True)
    text = out.stdout + out.stderr
    if out.returncode != 0 or "ERROR" in text:
        sys.exit(f"{what} failed:\n{text}")
    w = next(l for l in text.splitlines() if l.startswith("RESULT ")).split()[1:]
    return {w[i]: float(w[i + 1]) for i in range(0, len(w), 2)}


def forces(workdir, column):
    """Force on sphere 1 (left; repulsive = -fx) of every step, from
    column `column` of the deck's cmp.forces (lines starting with # skipped)."""
    return [-float(l.split()[column]) for l in open(os.path.join(workdir, "cmp.forces"))
            if l.strip() and not l.startswith("#")]


def restitution(r):
    return (r["w2"] - r["w1"]) / (r["u1"] - r["u2"])


def write_table(doc_path, table):
    """Replaces the text between BEGIN and END of `doc_path` by `table`."""
    doc = open(doc_path).read()
    a, b = doc.index(BEGIN) + len(BEGIN), doc.index(END)
    open(doc_path, "w").write(doc[:a] + "\n" + table + "\n" + doc[b:])
    print(table)
