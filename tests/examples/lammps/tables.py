"""The Markdown tables of tests/examples/lammps/run.py: results and, per
deck, what the conversion did with every word of LAMMPS's law."""
import math


def num(x):
    if isinstance(x, float) and x.is_integer() and abs(x) < 1e6:
        return str(int(x))
    return f"{x:.4g}"


def results_table(results, controls):
    lines = ["| deck (shortened) | observable | LAMMPS's law, " + str(controls) + " runs: mean ± sd | "
             "reference (LAMMPS's law as demcontact gives it: what it lacks dropped, its dashpot form) | demcontact | bound 3 sd √(1+1/N) | atoms: "
             "LAMMPS / demcontact | result | CPU s LAMMPS / demcontact |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        head = f"`{r['deck']}` ({r['shortened']})"
        if not r.get("checks"):
            lines.append(f"| {head} | | | | | | | **failed**: {r['failures'][0].splitlines()[0]} | |")
            continue
        atoms_c = sorted(set(r["atoms"]["control"]))
        atoms = (f"{'/'.join(num(a) for a in atoms_c)} / {num(r['atoms']['demcontact'])}"
                 + (" (lost)" if r["lost"]["demcontact"] else ""))
        for k, c in enumerate(r["checks"]):
            ctrl = c["controls"]
            cm = sum(ctrl) / len(ctrl)
            csd = math.sqrt(sum((x - cm) ** 2 for x in ctrl) / (len(ctrl) - 1))
            ref = f"{num(c['mean'])} ± {num(c['sd'])}" if c["against"] == "reference" else "(the LAMMPS runs)"
            failed = [f for f in r["failures"] if f.startswith(c["key"] + ":")]
            other = [f for f in r["failures"] if not any(f.startswith(x["key"] + ":") for x in r["checks"])]
            verdict = "ok" if not failed else "**outside**"
            if k == 0 and other:
                verdict += "; **" + "; ".join(o.splitlines()[0] for o in other) + "**"
            cpu = f"{r['cpu']['control']:.0f} / {r['cpu']['demcontact']:.0f}" if k == 0 else ""
            lines.append(
                f"| {head if k == 0 else ''} | {c['what']} | {num(cm)} ± {num(csd)} | {ref} | {num(c['demcontact'])} "
                f"| {num(c['bound'])} | {atoms if k == 0 else ''} | {verdict} | {cpu} |")
    why = [f"- `{r['deck']}`: {r['why']}" for r in results if r.get("why")]
    if why:
        lines += ["", "Where the failing decks' demcontact runs differ from LAMMPS's (measured):", ""] + why
    return "\n".join(lines)


def conversion_tables(results):
    out = []
    for r in results:
        conv = r.get("conversion")
        if not conv:
            continue
        out.append(f"**`{r['deck']}`**\n")
        out.append("| LAMMPS's words (variables substituted) | became |")
        out.append("|---|---|")
        for c in conv["commands"]:
            target = c["demcontact"] or "(kept: LAMMPS's law)"
            out.append(f"| `{c['lammps']}` | `{target}`".replace("\n", "` `") + " |")
            for kind, words, text in c["words"]:
                if kind == "names" and "demcontact" not in text:
                    continue
                out.append(f"| &nbsp;&nbsp;`{words}` | {kind}: {text} |")
            for words, why in c["added"]:
                out.append(f"| &nbsp;&nbsp;(none) | added `{words}`: {why} |")
            if c["ablated"]:
                # one command per type pair: lines in one cell
                ref = "<br>".join(f"`{line}`" for line in c['ablated'].split("\n"))
                out.append(f"| &nbsp;&nbsp;reference runs | {ref} |")
        if conv["notes"]:
            out.append("")
            out += [f"- {n}" for n in conv["notes"]]
        out.append("")
    return "\n".join(out)


def write(path, results, wall, controls, jobs, begin, end):
    body = [results_table(results, controls), "",
            f"Full run: {len(results)} decks, {controls} LAMMPS runs each (and {controls} reference runs where "
            f"an ingredient is dropped or the dashpot form differs), wall time {wall / 60:.1f} min with {jobs} parallel runs on this "
            "machine (2 cores, shared). Written by `tests/examples/lammps/run.py` (`bash scripts/host-examples.sh "
            "lammps --table docs/lammps.md`).", "", "What the conversion did with each deck's law commands:", "",
            conversion_tables(results)]
    doc = open(path).read()
    a, b = doc.index(begin) + len(begin), doc.index(end)
    open(path, "w").write(doc[:a] + "\n" + "\n".join(body) + "\n" + doc[b:])
