#!/usr/bin/env python3
"""LIGGGHTS half of the hosts' own examples as a regression suite
(scripts/host-examples.sh liggghts).

Each case is one of the tutorials Debian's liggghts-doc installs
(/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public), generated at run
time from the installed deck (nothing of it is copied into the repository):
dumps and restart files dropped, the runs shortened, an observable printed at
the end. It runs three times in the demcontact launcher (the same LIGGGHTS,
built-in models included):

  hertz         the shortened deck as shipped (model hertz, or the deck's own)
  hertz, seed2  the same with the insertion seeds replaced by other primes:
                the run-to-run scatter of the observable for the built-in law
  demcontact    the shortened deck with the one-line change
                `model hertz` -> `model demcontact` (every pair_style and
                wall/gran line; cohesion and other keywords kept)

and passes if demcontact's observable is within the tolerance of hertz's:
max(3 |hertz - hertz seed2|, floor), floor a stated fraction of the value
(per case, below). A dense granular run is chaotic: two laws meeting the same
restitution and friction cannot give the same trajectories, only the same
macroscopic state within its scatter, and that scatter is what the second
seed measures; the floor covers a second seed that happens to land close.

Usage: examples.py [--launcher PATH] [--only a,b] [--table FILE] [--scratch DIR] [--floors-only]
Exit status 0 if every case passes, 1 otherwise; prints a Markdown table.
"""
import argparse
import os
import re
import resource
import shutil
import subprocess
import sys

TUTORIALS = "/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

# name: (tutorial dir, deck, {run count in the deck -> shortened}, observables
# {name: relative floor}, what the shortening keeps)
CASES = {
    "packing": (
        "packing", "in.packing",
        # grow over 10,000 steps instead of 50,000 (the grow rate follows
        # growts), relax 10,000 instead of 20,000
        [(r"variable\s+growts equal 50000", "variable growts equal 10000"),
         (r"variable\s+relaxts equal 20000", "variable relaxts equal 10000")],
        {"atoms": 0.0, "zcm": 0.01},
        "insertion once, growth to the same volume fraction 0.67 in 1/5 of the steps, relax",
    ),
    "cohesion": (
        "cohesion", "in.cohesion",
        [(r"^run\s+50000 upto", "run 30000 upto")],
        {"atoms": 0.0, "zcm": 0.02},
        "cohesion sjkr: inserts 4 batches, then settles to step 30,000 (shipped: 50,000)",
    ),
    "conveyor": (
        "conveyor", "in.conveyor",
        [(r"^run\s+140000 upto", "run 40000 upto")],
        {"atoms": 0.03, "ke": 0.05},
        "stream onto the moving belt and off its end, 0.4 s of the shipped 1.4 s",
    ),
    "chute_wear": (
        "chute_wear", "in.chute_wear",
        [(r"^run\s+100000 upto", "run 30000 upto")],
        {"atoms": 0.0, "ke": 0.05},
        "stream down the chute, 0.3 s of the shipped 1 s",
    ),
    "insert_stream": (
        "insert_stream", "in.insert_stream",
        [(r"^run\s+100000", "run 80000")],
        {"atoms": 0.0, "zcm": 0.01},
        "stream from 2.85 m onto the floor (first impacts after 0.6 s), 0.8 s of the shipped 1 s",
    ),
}

# the insertion seeds of the tutorials, and the primes of the second seed
SEED2 = {"32452867": "49979687", "32452843": "49979693", "15485863": "86028121", "15485867": "86028157"}

OBSERVE = """
variable dc_atoms equal atoms
variable dc_ke equal ke
variable dc_zcm equal xcm(all,z)
print "RESULT atoms ${dc_atoms} ke ${dc_ke} zcm ${dc_zcm}"
"""


def generate(case, law, seed2):
    folder, deck, shorten, _, _ = CASES[case]
    text = open(os.path.join(TUTORIALS, folder, deck)).read()
    lines = []
    for line in text.splitlines():
        word = line.split()[0] if line.split() else ""
        if word in ("dump", "undump", "write_restart") or line.strip().startswith("dump"):
            continue
        lines.append(line)
    text = "\n".join(lines) + "\n"
    for pattern, repl in shorten:
        text, n = re.subn(pattern, repl, text, flags=re.M)
        if n != 1:
            raise SystemExit(f"{case}: the installed {deck} no longer has '{pattern}'")
    if law == "demcontact":
        text, n = re.subn(r"model hertz\b", "model demcontact", text)
        if n == 0:
            raise SystemExit(f"{case}: no 'model hertz' in the installed {deck}")
    if seed2:
        for a, b in SEED2.items():
            text = re.sub(r"\b%s\b" % a, b, text)
    return text + OBSERVE


def run(launcher, case, law, seed2, scratch):
    folder = CASES[case][0]
    tag = f"{case}-{law}{'-seed2' if seed2 else ''}"
    work = os.path.join(scratch, tag)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    meshes = os.path.join(TUTORIALS, folder, "meshes")
    if os.path.isdir(meshes):
        os.symlink(meshes, os.path.join(work, "meshes"))
    with open(os.path.join(work, "in.deck"), "w") as f:
        f.write(generate(case, law, seed2))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run([launcher, "-in", "in.deck", "-echo", "none", "-log", "log.txt"],
                       cwd=work, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    # CPU time of the run (user + system): wall time depends on the machine's load
    seconds = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    out = p.stdout + p.stderr
    result = [l for l in out.splitlines() if l.startswith("RESULT ")]
    if p.returncode != 0 or "ERROR" in out or not result:
        tail = "\n".join(out.splitlines()[-15:])
        raise SystemExit(f"{tag} failed (exit {p.returncode}) in {work}:\n{tail}")
    w = result[0].split()[1:]
    values = {w[k]: float(w[k + 1]) for k in range(0, len(w), 2)}
    return values, seconds


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--launcher", default=os.environ.get(
        "DEMCONTACT_LIGGGHTS", os.path.join(ROOT, "target/release/demcontact-liggghts")))
    ap.add_argument("--only", default=",".join(CASES))
    ap.add_argument("--table", help="write the Markdown table to this file too")
    ap.add_argument("--floors-only", action="store_true",
                    help="skip the second-seed run: the tolerance is the floor alone (never "
                         "wider than with the scatter; the test suite's short subset)")
    ap.add_argument("--scratch", default=os.path.join(ROOT, "target/host-examples/liggghts"))
    a = ap.parse_args()
    a.launcher = os.path.abspath(a.launcher)
    if not os.path.isdir(TUTORIALS):
        raise SystemExit(f"{TUTORIALS} not found: apt-get install liggghts-doc (scripts/install-deps.sh)")
    if not os.access(a.launcher, os.X_OK):
        raise SystemExit(f"{a.launcher} not found: cargo build --release -p demcontact-liggghts")
    cases = [c for c in a.only.split(",") if c]
    for c in cases:
        if c not in CASES:
            raise SystemExit(f"unknown case '{c}' (have: {', '.join(CASES)})")
    rows, failed = [], 0
    for c in cases:
        hz, t_hz = run(a.launcher, c, "hertz", False, a.scratch)
        hz2 = hz if a.floors_only else run(a.launcher, c, "hertz", True, a.scratch)[0]
        dc, t_dc = run(a.launcher, c, "demcontact", False, a.scratch)
        for obs, floor in CASES[c][3].items():
            tol = max(3 * abs(hz[obs] - hz2[obs]), floor * abs(hz[obs]))
            diff = dc[obs] - hz[obs]
            ok = abs(diff) <= tol
            failed += not ok
            rows.append((c, obs, hz[obs], hz2[obs], dc[obs], diff, tol, floor, ok, t_hz, t_dc))
            print(f"{c:14s} {obs:6s} hertz {hz[obs]:.6g} (seed2 {hz2[obs]:.6g}) demcontact {dc[obs]:.6g} "
                  f"diff {diff:+.3g} tol {tol:.3g} {'ok' if ok else 'FAIL'}", flush=True)
    table = ["| tutorial (shortened) | observable | `model hertz` | `model hertz`, 2nd seed | "
             "`model demcontact` | difference | tolerance | result | CPU time hertz / demcontact |",
             "|---|---|---|---|---|---|---|---|---|"]
    for c, obs, h, h2, d, diff, tol, floor, ok, t1, t2 in rows:
        table.append(f"| {c} | {obs} | {h:.6g} | {h2:.6g} | {d:.6g} | {diff:+.3g} | {tol:.3g} "
                     f"(floor {floor:g}) | {'ok' if ok else 'FAIL'} | {t1:.1f} s / {t2:.1f} s |")
    text = "\n".join(table) + "\n"
    print(text)
    if a.table:
        with open(a.table, "w") as f:
            f.write(text)
    print(f"{len(rows) - failed} passed, {failed} failed")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
