"""Analysis of bench/liggghts/time_to_solution.sh (plain python3, no numpy).

  tts.py errors DUMP CPU RADIUS E   one run: prints "cpu_s ticks_s worst mean e_1 e_mid"
      (e_1, e_mid: pairs 1 and n/2) from the final snapshot (id x vx; pair p =
      atoms 2p-1, 2p, which approached at u1 - u2 = SPEED: e = (w2 - w1)/SPEED)
      and the CPU marks of cpu_mark.sh; fails if a pair has not separated
      (surfaces not apart, or not receding).
  tts.py summary TABLE [COUNTS]     markdown tables, and what each mode needs for
      worst |e - E| <= 1e-3 and 1e-4: steps per contact N, CPU time, and (with the
      count phase's COUNTS) instructions (log-log interpolation).
  tts.py plot TABLE SVG             gnuplot script: worst |e - E| against CPU time.
"""
import math
import sys

SPEED = 1.0  # approach speed of every pair [m/s] (time_to_solution.sh)
TARGETS = (1e-3, 1e-4)


def errors(dump, cpu, radius, e_req):
    radius, e_req = float(radius), float(e_req)
    rows, started = [], False
    with open(dump) as f:
        for line in f:
            if line.startswith("ITEM: ATOMS"):
                started = True
                continue
            if started:
                w = line.split()
                rows.append((int(w[0]), float(w[1]), float(w[2])))
    rows.sort()
    if len(rows) % 2 or any(r[0] != k + 1 for k, r in enumerate(rows)):
        sys.exit(f"{dump}: atom ids are not 1..2n")
    es = []
    for p in range(len(rows) // 2):
        (_, x1, w1), (_, x2, w2) = rows[2 * p], rows[2 * p + 1]
        if not (x2 - x1 > 2 * radius and w2 - w1 > 0):
            sys.exit(f"{dump}: pair {p + 1} has not separated (gap {x2 - x1 - 2 * radius:e} m, w2 - w1 {w2 - w1:e})")
        es.append((w2 - w1) / SPEED)
    err = [abs(x - e_req) for x in es]
    marks = {}
    with open(cpu) as f:
        for line in f:
            w = line.split()
            marks[w[0]] = (float(w[1]), float(w[2]))
    cpu_s = marks["end"][0] - marks["start"][0]
    ticks_s = marks["end"][1] - marks["start"][1]
    print(f"{cpu_s:.6f} {ticks_s:.2f} {max(err):.6e} {sum(err) / len(err):.6e} "
          f"{es[0]:.17g} {es[len(es) // 2 - 1]:.17g}")


def read_table(path):
    """The runs of TABLE, one per law, mode and N: the least CPU and loop wall
    time over the repeats, the largest CPU time (spread), the errors (which
    must be the same in every repeat: the runs are deterministic)."""
    runs = {}
    for line in open(path):
        if line.startswith("#"):
            continue
        w = line.split()
        key = (w[0], w[1], int(w[2]))
        rep = dict(law=w[0], mode=w[1], n=int(w[2]), dt=float(w[3]), steps=int(w[4]),
                   cpu=float(w[6]), ticks=float(w[7]), wall=float(w[8]),
                   worst=float(w[9]), mean=float(w[10]), e1=w[11], emid=w[12], tc=float(w[13]), load=float(w[14]))
        r = runs.get(key)
        if r is None:
            rep["cpu_max"], rep["repeats"] = rep["cpu"], 1
            runs[key] = rep
            continue
        if (r["worst"], r["mean"], r["e1"], r["emid"]) != (rep["worst"], rep["mean"], rep["e1"], rep["emid"]):
            sys.exit(f"{path}: {key}: the errors differ between repeats")
        r["cpu_max"] = max(r["cpu_max"], rep["cpu"])
        r["cpu"] = min(r["cpu"], rep["cpu"])
        r["wall"] = min(r["wall"], rep["wall"])
        r["load"] = max(r["load"], rep["load"])
        r["repeats"] += 1
    return list(runs.values())


def reach(points, target):
    """Where worst |e - E| reaches `target` for good: points (x, worst) sorted by
    x (CPU time, or steps per contact N); the cheapest point from which on every
    dearer one is within the target, interpolated log-log with the point before
    it. None if no point reaches it; (x, False) if already the cheapest is within."""
    pts = sorted(points)
    k = len(pts)
    while k > 0 and pts[k - 1][1] <= target:
        k -= 1
    if k == len(pts):
        return None
    if k == 0:
        return (pts[0][0], False)
    (c0, w0), (c1, w1) = pts[k - 1], pts[k]
    s = (math.log(target) - math.log(w0)) / (math.log(w1) - math.log(w0))
    return (math.exp(math.log(c0) + s * (math.log(c1) - math.log(c0))), True)


def read_counts(path):
    """{(law, mode): [(N, steps, instructions)]} of the count phase."""
    counts = {}
    try:
        lines = open(path).readlines()
    except OSError:
        return counts
    for line in lines:
        if line.startswith("#"):
            continue
        w = line.split()
        counts.setdefault((w[0], w[1]), []).append((int(w[2]), int(w[3]), float(w[4])))
    for v in counts.values():
        v.sort()
    return counts


def instructions_at(points, n):
    """Instructions of the loop at N steps per contact: log-log interpolation of
    the counted (N, steps, instructions), extrapolated from the nearest two counts
    outside them (the loop's cost grows about linearly with N)."""
    if len(points) < 2:
        return None
    k = 1
    while k < len(points) - 1 and points[k][0] < n:
        k += 1
    (n0, _, i0), (n1, _, i1) = points[k - 1], points[k]
    s = (math.log(n) - math.log(n0)) / (math.log(n1) - math.log(n0))
    return math.exp(math.log(i0) + s * (math.log(i1) - math.log(i0)))


def describe(c, unit, fmt):
    if c is None:
        return "not reached in the sweep"
    v = f"{c[0]:{fmt}}{unit}"
    return v if c[1] else f"<= {v} (the cheapest run already)"


def summary(path, counts_path=None):
    runs = read_table(path)
    counts = read_counts(counts_path) if counts_path else {}
    laws = list(dict.fromkeys(r["law"] for r in runs))
    modes = ("point", "step_average")
    for law in laws:
        rs = [r for r in runs if r["law"] == law]
        reps = min(r["repeats"] for r in rs)
        print(f"\n{law}, force criterion, e = 0.5; t_c = {rs[0]['tc']:.6e} s; CPU s = least of {reps} runs (largest)\n")
        print("| dt | steps | point: CPU s (max) | loop wall s | worst abs(de) | mean abs(de) "
              "| step_average: CPU s (max) | loop wall s | worst abs(de) | mean abs(de) | CPU ratio |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        for n in sorted({r["n"] for r in rs}):
            p = next(r for r in rs if r["n"] == n and r["mode"] == "point")
            s = next(r for r in rs if r["n"] == n and r["mode"] == "step_average")
            print(f"| t_c/{n} | {p['steps']} | {p['cpu']:.4g} ({p['cpu_max']:.4g}) | {p['wall']:.4g} | {p['worst']:.2e} | {p['mean']:.2e} "
                  f"| {s['cpu']:.4g} ({s['cpu_max']:.4g}) | {s['wall']:.4g} | {s['worst']:.2e} | {s['mean']:.2e} | {s['cpu'] / p['cpu']:.2f} |")
        cs = {m: counts.get((law, m), []) for m in modes}
        if cs["point"] and cs["step_average"]:
            print("\n| N (counted) | steps | point: instructions | per step | step_average: instructions | per step | ratio |")
            print("|---|---|---|---|---|---|---|")
            for (n, st, ip), (n2, _, isa) in zip(cs["point"], cs["step_average"]):
                if n == n2:
                    print(f"| {n} | {st} | {ip / 1e6:.1f} M | {ip / st / 1e3:.0f} k | {isa / 1e6:.1f} M | {isa / st / 1e3:.0f} k | {isa / ip:.3f} |")
        print()
        for t in TARGETS:
            got = {}
            for m in modes:
                mr = [r for r in rs if r["mode"] == m]
                n_need = reach([(r["n"], r["worst"]) for r in mr], t)
                cpu_need = reach([(r["cpu"], r["worst"]) for r in mr], t)
                ir_need = None
                if n_need and cs[m]:
                    ir = instructions_at(cs[m], n_need[0])
                    ir_need = (ir, n_need[1]) if ir else None
                got[m] = (n_need, cpu_need, ir_need)
            words = []
            for m in modes:
                n_need, cpu_need, ir_need = got[m]
                w = f"{m}: N {describe(n_need, '', '.0f')}, CPU {describe(cpu_need, ' s', '.4g')}"
                if ir_need:
                    w += f", {describe((ir_need[0] / 1e6, ir_need[1]), ' M instructions', '.0f')}"
                words.append(w)
            ratios = []
            for k, what in ((1, "CPU"), (2, "instructions")):
                p, s = got["point"][k], got["step_average"][k]
                if p and s:
                    bound = "" if (p[1] and s[1]) else " (a bound)"
                    ratios.append(f"{what} point / step_average = {p[0] / s[0]:.1f}{bound}")
            print(f"- worst abs(de) <= {t:.0e}: " + "; ".join(words) + (". " + ", ".join(ratios) if ratios else ""))


def plot(path, svg):
    runs = read_table(path)
    npairs = next((line.split()[4] for line in open(path) if line.startswith("# ") and "pairs (" in line), "?")
    laws = list(dict.fromkeys(r["law"] for r in runs))
    data = path + ".plot"
    with open(data, "w") as f:
        blocks = []
        for law in laws:
            for mode in ("point", "step_average"):
                rs = sorted((r for r in runs if r["law"] == law and r["mode"] == mode), key=lambda r: r["cpu"])
                f.write(f"# {law} {mode}\n")
                for r in rs:
                    f.write(f"{r['cpu']:.6f} {r['worst']:.6e} {r['mean']:.6e} {r['n']}\n")
                f.write("\n\n")
                blocks.append((law, mode))
    colours = {"tsuji": "#1f77b4", "linear": "#2ca02c", "hertz": "#d62728"}
    curves = []
    for k, (law, mode) in enumerate(blocks):
        dash = 1 if mode == "point" else 2
        pt = 7 if mode == "step_average" else 6
        curves.append(f"'{data}' index {k} using 1:2 with linespoints dt {dash} pt {pt} ps 0.6 "
                      f"lc rgb '{colours.get(law, 'black')}' title '{law}, {mode}'")
    print(f"""set terminal svg size 720,480 dynamic font 'sans,12'
set output '{svg}'
set logscale xy
set format y '10^{{%L}}'
set xlabel 'CPU time of the timed loop [s] (LIGGGHTS, {npairs} pairs, one core)'
set ylabel 'worst |e - 0.5| over the pairs'
set grid
set key top right
set arrow from graph 0, first 1e-3 to graph 1, first 1e-3 nohead dt 3 lc rgb 'gray'
set arrow from graph 0, first 1e-4 to graph 1, first 1e-4 nohead dt 3 lc rgb 'gray'
plot {", ".join(curves)}""")


if __name__ == "__main__":
    cmd = sys.argv[1] if len(sys.argv) > 1 else ""
    if cmd == "errors" and len(sys.argv) == 6:
        errors(*sys.argv[2:])
    elif cmd == "summary" and len(sys.argv) in (3, 4):
        summary(*sys.argv[2:])
    elif cmd == "plot" and len(sys.argv) == 4:
        plot(*sys.argv[2:])
    else:
        sys.exit(__doc__)
