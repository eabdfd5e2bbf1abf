"""Analysis of bench/liggghts/time_to_solution.sh (plain python3, no numpy).

  tts.py errors DUMP CPU RADIUS E   one run: prints "cpu_s ticks_s worst mean e_1 e_mid"
      (e_1, e_mid: pairs 1 and n/2) from the final snapshot (id x vx; pair p =
      atoms 2p-1, 2p, which approached at u1 - u2 = SPEED: e = (w2 - w1)/SPEED)
      and the CPU marks of cpu_mark.sh; fails if a pair has not separated
      (surfaces not apart, or not receding).
  tts.py summary TABLE              markdown table and the CPU time each mode needs
      for worst |e - E| <= 1e-3 and 1e-4 (log-log interpolation).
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


def cpu_for(points, target):
    """CPU time at which worst |e - E| reaches `target` for good: points (cpu,
    worst) sorted by cpu; the cheapest run from which on every dearer run is
    within the target, interpolated log-log with the run before it. None if no
    run reaches it; (cpu, False) if already the cheapest run is within it."""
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


def summary(path):
    runs = read_table(path)
    laws = list(dict.fromkeys(r["law"] for r in runs))
    for law in laws:
        rs = [r for r in runs if r["law"] == law]
        print(f"\n{law}, force criterion, e = 0.5; t_c = {rs[0]['tc']:.6e} s\n")
        print("| dt | steps | point: CPU s (max) | loop wall s | worst abs(de) | mean abs(de) "
              "| step_average: CPU s (max) | loop wall s | worst abs(de) | mean abs(de) | CPU ratio |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        for n in sorted({r["n"] for r in rs}):
            p = next(r for r in rs if r["n"] == n and r["mode"] == "point")
            s = next(r for r in rs if r["n"] == n and r["mode"] == "step_average")
            print(f"| t_c/{n} | {p['steps']} | {p['cpu']:.4g} ({p['cpu_max']:.4g}) | {p['wall']:.4g} | {p['worst']:.2e} | {p['mean']:.2e} "
                  f"| {s['cpu']:.4g} ({s['cpu_max']:.4g}) | {s['wall']:.4g} | {s['worst']:.2e} | {s['mean']:.2e} | {s['cpu'] / p['cpu']:.2f} |")
        print()
        need = {}
        for mode in ("point", "step_average"):
            pts = [(r["cpu"], r["worst"]) for r in rs if r["mode"] == mode]
            need[mode] = {t: cpu_for(pts, t) for t in TARGETS}
        for t in TARGETS:
            words = []
            for mode in ("point", "step_average"):
                c = need[mode][t]
                if c is None:
                    words.append(f"{mode}: not reached in the sweep")
                elif not c[1]:
                    words.append(f"{mode}: <= {c[0]:.4g} s (the cheapest run already)")
                else:
                    words.append(f"{mode}: {c[0]:.4g} s")
            p, s = need["point"][t], need["step_average"][t]
            ratio = ""
            if p and s:
                bound = "" if (p[1] and s[1]) else " (bound)"
                ratio = f"; point / step_average = {p[0] / s[0]:.1f}{bound}"
            print(f"- worst abs(de) <= {t:.0e}: " + ", ".join(words) + ratio)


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
    elif cmd == "summary" and len(sys.argv) == 3:
        summary(sys.argv[2])
    elif cmd == "plot" and len(sys.argv) == 4:
        plot(*sys.argv[2:])
    else:
        sys.exit(__doc__)
