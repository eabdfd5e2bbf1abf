#!/usr/bin/env python3
"""The YADE examples that Debian's yade ships, as a regression suite of the
demcontact law (`scripts/host-examples.sh yade` runs it; the examples and
their checks are in examples.py).

For each example the installed script (/usr/share/doc/yade/examples/...) is
read and written, at run time, to a scratch directory:
  - builtin: the script with its own law, shortened (fewer steps or a
    shorter simulated time, fewer particles where it makes them) and made
    headless (no qt; no plot or VTK files inside the loop);
  - demcontact: the same, with the smallest change a user makes, the two
    functors of the InteractionLoop (examples.SWAP: the Ip2 ->
    Ip2_FrictMat_FrictMat_DemContactPhys, keeping its MatchMaker arguments;
    the Law2 -> Law2_ScGeom_DemContactPhys_DemContact).
probe.py is inserted into both (the loop timed, O.dt and the contacts
sampled, the record written as JSON). Every edit must match the installed
file as expected, else the example fails (a changed example is noticed, not
silently run unmodified).

Runs per example: both laws with -j 1 (the compared pair), both with -j 2
(wall time; the built-in one is also a scatter sample: another order of the
contacts), and --scatter N more runs of the built-in law with a perturbed
start (probe.py: another seed of the script's random packing, or every body
moved by 1e-4 of the mean radius). The scatter of an observable is the
largest distance of those runs from the compared built-in run.

Checks of every example (`generic_checks`), besides its own observables:
  - the demcontact run ran all its steps without an error of the law;
  - forces: every kind of contact (sphere-sphere, sphere-facet, -wall,
    -box) that carries force in the built-in run carries force in the
    demcontact run, as many within a factor COUNT_RATIO (mean over the
    samples);
  - interactions: the demcontact run keeps as many interactions as the
    built-in one within COUNT_RATIO;
  - where the example names a documented stiffness difference (examples.py:
    `stiffness`, a softer demcontact spring under the same loads), the upper
    bound of these two counts is COUNT_RATIO times the overlap ratio it
    predicts (examples.overlap_ratio: at most that many times the contacts);
  - a run sampled once after its start (a script that runs in one O.run)
    gets 2 sqrt(n) more on both counts (the scatter of one snapshot);
  - no overlap: the demcontact run keeps no more interactions of overlap
    <= 0 than the control (within COUNT_RATIO, + 1);
  - time step: a fixed O.dt the same; a time stepper's mean step within
    DT_RATIO of the control's.

usage: run.py LAUNCHER OUTDIR [--only NAME[,NAME...]] [--json FILE] [--table FILE]
              [--scatter N] [--threads 1|1,2] [--from-json FILES]
  --scatter N: N perturbed runs of the built-in law (default 0)
  --threads: the thread counts run (default 1,2; the checks use -j 1)
  --table FILE: replace the block between <!-- yade-examples --> and
  <!-- /yade-examples --> of FILE (docs/yade.md) with the results tables.
  --from-json A.json[,B.json...]: run nothing; the runs of earlier results
  (their --json files; of an example run twice, the later file's) are
  checked again with the checks of examples.py and go to --json and --table.
An example's `known` (examples.py) names checks that fail for a known
limitation of the law's YADE layer, with the reason: reported as known
failures in the output and the table, not counted as failed.
Exit status 0 when every check passes.
"""
import json
import math
import os
import re
import resource
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import examples  # noqa: E402

EXAMPLES_DIR = os.environ.get('DEMCONTACT_YADE_EXAMPLES', '/usr/share/doc/yade/examples')

# Bounds of the generic checks. Interaction and contact counts: within 25 %
# of the built-in law's (the built-in runs' own scatter of the counts is
# reported next to them; both laws are elastic with the same moduli, or the
# same t_c and e for ViscElMat, so the number of touching pairs of a scene
# is a property of the scene, not of the law, to this accuracy). A time
# stepper's step: within a factor 1.5 (the same stepper on springs of the
# same moduli: the stiffness at the overlaps of these scenes differs
# between the Hertz and linear springs by less than 1.5^2).
COUNT_RATIO = 1.25
DT_RATIO = 1.5
# below this mean number of contacts, counts are not compared (only that
# force is there at all)
MIN_COUNT = 20

PROLOGUE = ("import sys as _dc_sys\n_dc_sys.path.insert(0, %r)\nimport probe as _dc_probe  "
            "# inserted by tests/examples/yade/run.py\n")

EPILOGUE = r'''
# ---- appended by tests/examples/yade/run.py: the observables ----
def _spheres():
    return [b for b in O.bodies if b is not None and isinstance(b.shape, Sphere)]
_obs = {}
%s
_obs['iter'] = O.iter
_obs['time'] = O.time
_dc_probe.finish(_obs)
'''


Check = examples.Check
EXAMPLES = examples.EXAMPLES


def edit(text, edits, name):
    for pattern, repl, count in edits:
        text, n = re.subn(pattern, repl, text, flags=re.M)
        if n != count:
            raise RuntimeError('%s: the edit %r matched %d times, expected %d (changed example?)' % (name, pattern, n,
                                                                                                     count))
    return text


def insert_prologue(text):
    """After the script's `from __future__` imports, which must come first."""
    lines = text.split('\n')
    at = 0
    for k, line in enumerate(lines):
        if line.startswith('from __future__'):
            at = k + 1
    return '\n'.join(lines[:at] + [PROLOGUE % HERE] + lines[at:])


def variant_dir(ex, variant, threads, seed):
    return variant + ('' if threads == 1 else '-j%d' % threads) + ('' if seed == 0 else '-s%d' % seed)


def run_variant(ex, variant, launcher, outdir, threads=1, seed=0):
    d = os.path.join(outdir, ex['short'], variant_dir(ex, variant, threads, seed))
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    for f in ex.get('files', []):
        shutil.copy(os.path.join(EXAMPLES_DIR, f), d)
    prepared = ex['prepare'](d) if 'prepare' in ex else None
    src = open(os.path.join(EXAMPLES_DIR, ex['script'])).read()
    text = edit(src, ex['edits'], ex['name'])
    if variant == 'demcontact':
        text = edit(text, ex.get('swap', examples.SWAP[ex['family']]), ex['name'])
    elif variant == 'hertz':
        text = edit(text, examples.HERTZ[ex['family']], ex['name'])
    text = insert_prologue(text) + EPILOGUE % ex['observe']
    script = os.path.join(d, os.path.basename(ex['script']))
    open(script, 'w').write(text)
    args = ex['args'] if ex['args'] is not None else [str(prepared), ex['time']]
    out = os.path.join(d, 'observables.json')
    env = dict(os.environ, DEMCONTACT_EXAMPLE_OUT=out, OMP_NUM_THREADS=str(threads),
               DEMCONTACT_EXAMPLE_SEED=str(seed),
               DEMCONTACT_EXAMPLE_PERTURB='1' if ex.get('scatter', 'perturb') == 'perturb' else '0')
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    p = subprocess.run([launcher, '-n', '-j', str(threads), '-x', script] + args, cwd=d, env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True)
    wall = time.time() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    open(os.path.join(d, 'yade.log'), 'w').write(p.stdout)
    if variant == 'demcontact' and p.returncode != 0 and not os.path.exists(out):
        # refused while the script builds its scene (the law's functors
        # check their arguments and the materials when they are made): the
        # error YADE printed, as a stopped run
        errors = [line for line in p.stdout.splitlines() if re.match(r'^[A-Za-z_.]*(Error|Exception): ', line)]
        if errors:
            return dict(probe=dict(stopped='while building the scene: ' + errors[-1], samples=[]), iter=0,
                        warnings=[], cpu=0.0, wall=wall)
    stopped = os.path.exists(out) and 'stopped' in json.load(open(out)).get('probe', {})
    if (p.returncode != 0 and not stopped) or not os.path.exists(out):
        raise RuntimeError('%s (%s): yade exited with %d; log %s:\n%s' % (ex['name'], variant, p.returncode,
                                                                          os.path.join(d, 'yade.log'), p.stdout[-3000:]))
    obs = json.load(open(out))
    obs['cpu'] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    obs['wall'] = wall
    obs['warnings'] = [line for line in p.stdout.splitlines() if 'demcontact' in line and ('WARNING' in line or 'rror' in line)]
    return obs


def fmt(x):
    if isinstance(x, float):
        return '%.4g' % x
    return str(x)


# ---- contact statistics of a run (probe.py's samples) ----

def mean_counts(obs, column):
    """Mean over the samples after the start of each kind's count in
    `column` (0 interactions, 1 zero overlap, 2 overlap without force,
    3 with force)."""
    samples = obs['probe']['samples'][1:] or obs['probe']['samples']
    kinds = set(k for s in samples for k in s['contacts'])
    return {k: sum(s['contacts'].get(k, [0] * 5)[column] for s in samples) / len(samples) for k in kinds}


def total(counts):
    return sum(counts.values())


def dts(obs):
    return [s['dt'] for s in obs['probe']['samples']]


def generic_checks(ex, m, ref, hertz, own=None):
    """The checks every example gets (module docstring), as (key, what,
    control, demcontact, bound text, passed), against the control run
    `ref` (YADE's Hertz-Mindlin for a linear-spring script: `hertz`; then
    also: force at every kind of contact where the script's own law, `own`,
    has force)."""
    out = []
    ns = (len(ref['probe']['samples']), len(m['probe']['samples']))
    if min(ns) == 0:
        # the script's loop did not go through the probe's run(): nothing to compare
        out.append(('samples', 'samples of the contacts and O.dt (the runs went through the probe)', ns[0], ns[1],
                    '> 0', False))
        return out
    if hertz and own is not None:
        of = mean_counts(own, 3)
        for k in sorted(of):
            if of[k] > 0:
                seen = any(s['contacts'].get(k, [0] * 5)[3] > 0 for s in m['probe']['samples'])
                out.append(('force-own:' + k, 'contacts with force, %s (the script\'s own law; present at a sample)' % k,
                            of[k], mean_counts(m, 3).get(k, 0.0), 'present', seen))
    law = ' (control: YADE\'s Hertz-Mindlin)' if hertz else ''
    out.append(('errors', 'in-loop errors of the demcontact law (last: %s)' % (m.get('demcontactLastError') or '-'), 0,
                m.get('demcontactErrors', 0), '0', m.get('demcontactErrors', 0) == 0))
    out.append(('steps', 'steps run', ref['iter'], m['iter'], 'equal', ref['iter'] == m['iter']))
    # the upper bound of the counts: COUNT_RATIO, times the overlap ratio
    # the documented stiffness difference predicts where the example names
    # one (examples.overlap_ratio gives the derivation)
    hi, why = COUNT_RATIO, ''
    if 'stiffness' in ex:
        q = quantiles(ref['probe']['overlaps'].get('sphere-sphere', {}).get('force', []))[1]
        rho = examples.overlap_ratio(ex['stiffness'], q or 0.0)
        hi = COUNT_RATIO * rho
        why = ('; softer spring: overlaps %.3g x the control\'s predicted (%s), measured %s' %
               (rho, ex['stiffness'][0], overlap_ratio_measured(ref, m)))
    # an interaction whose overlap is 0 or less carries no force: YADE's own
    # laws erase it once the overlap is negative, and keep it at exactly 0;
    # the demcontact law must keep no more of them
    bz, mz = total(mean_counts(ref, 1)), total(mean_counts(m, 1))
    out.append(('no-overlap', 'interactions kept without overlap (mean over the samples)' + law, bz, mz,
                '<= %g control + 1' % COUNT_RATIO, mz <= COUNT_RATIO * bz + 1.0))
    # a script that runs in one O.run to its end is sampled once, at its end:
    # a count of one snapshot scatters by about its square root (DEM2020
    # Case3's contacts with the facets: 20, 24, 20 in the control from three
    # starts 1e-4 R apart), so there the counts get 2 sqrt(n) more
    snapshot = min(len(ref['probe']['samples']), len(m['probe']['samples'])) <= 2
    bf, mf = mean_counts(ref, 3), mean_counts(m, 3)
    for k in sorted(bf):
        if bf[k] <= 0:
            continue
        if bf[k] < MIN_COUNT:
            # a few contacts (a bouncing sphere): their number at the samples
            # is the law's contact time; present is what is checked
            seen = any(s['contacts'].get(k, [0] * 5)[3] > 0 for s in m['probe']['samples'])
            out.append(('force:' + k, 'contacts with force, %s (mean over the samples; few: present at a sample)%s' %
                        (k, law), bf[k], mf.get(k, 0.0), 'present', seen))
            continue
        n = mf.get(k, 0.0)
        if snapshot:
            ok = bf[k] / COUNT_RATIO - 2 * math.sqrt(bf[k]) <= n <= bf[k] * hi + 2 * math.sqrt(bf[k])
            bound = 'ratio in [1/%g, %.3g], +- 2 sqrt(control) (one sample)' % (COUNT_RATIO, hi)
        else:
            ok, bound = 1 / COUNT_RATIO <= n / bf[k] <= hi, 'ratio in [1/%g, %.3g]' % (COUNT_RATIO, hi)
        out.append(('force:' + k, 'contacts with force, %s (mean over the samples)%s%s' % (k, law, why), bf[k], n,
                    bound, ok))
    bi, mi = total(mean_counts(ref, 0)), total(mean_counts(m, 0))
    if bi >= MIN_COUNT:
        slack = 2 * math.sqrt(bi) if snapshot else 0.0
        out.append(('interactions', 'interactions (mean over the samples)' + law + why, bi, mi,
                    'ratio in [1/%g, %.3g]%s' % (COUNT_RATIO, hi, ', +- 2 sqrt(control) (one sample)' if snapshot else ''),
                    bi / COUNT_RATIO - slack <= mi <= bi * hi + slack))
    # the time step against the control: a time stepper's step follows the
    # law's stiffness (GlobalStiffnessTimeStepper: sqrt(m / k) of the stiffest
    # body), so the same stepper on the same law (for a linear-spring script
    # YADE's Hertz-Mindlin, whose softer spring takes 2.4 times the linear
    # spring's step in the triax tutorial) is what the step is compared with
    dref = ref
    bd, md = dts(dref), dts(m)
    if max(bd) == min(bd):
        same = len(bd) == len(md) and all(abs(x - y) <= 1e-12 * abs(x) for x, y in zip(bd, md))
        out.append(('dt', 'O.dt (fixed)', bd[-1], md[-1], 'equal', same))
    else:
        r = m['probe']['meanDt'] / dref['probe']['meanDt']
        out.append(('dt', "mean O.dt of the time stepper (against the control%s)" % law, dref['probe']['meanDt'],
                    m['probe']['meanDt'], 'ratio in [1/%g, %g]' % (DT_RATIO, DT_RATIO), 1 / DT_RATIO <= r <= DT_RATIO))
    return out


def overlap_ratio_measured(ref, m):
    """The median overlap / R* of the sphere-sphere contacts with force at
    the end, demcontact over the control (text)."""
    a, b = (quantiles(v['probe']['overlaps'].get('sphere-sphere', {}).get('force', []))[1] for v in (ref, m))
    return '%.3g' % (b / a) if a and b else '-'


def quantiles(xs, qs=(0.1, 0.5, 0.9)):
    xs = sorted(xs)
    if not xs:
        return [None] * len(qs)
    return [xs[min(len(xs) - 1, int(q * len(xs)))] for q in qs]


def breakdown(r):
    """The last sample of the runs, per class: interactions, zero overlap,
    overlap without force (force-released), with force; and the overlap /
    R* quantiles (10, 50, 90 %) of the contacts with force."""
    def classes(obs):
        c = [0, 0, 0, 0]
        for v in obs['probe']['contacts'].values():
            for k in range(4):
                c[k] += v[k]
        return c

    def overlaps(obs, cls):
        return [x for k in obs['probe']['overlaps'].values() for x in k.get(cls, [])]

    out = {}
    for v in ('builtin', 'hertz', 'demcontact'):
        if v in r and 'probe' in r[v]:
            out[v] = classes(r[v])
            out[v + 'Overlap'] = quantiles(overlaps(r[v], 'force'))
            out[v + 'Released'] = quantiles(overlaps(r[v], 'released'))
    return out


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    launcher, outdir = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    only = None
    json_out = table = None
    scatter = 0
    threads = [1, 2]
    only_variants = None
    from_json = None
    rest = argv[3:]
    while rest:
        k = rest.pop(0)
        if k == '--only':
            only = rest.pop(0).split(',')
        elif k == '--json':
            json_out = rest.pop(0)
        elif k == '--table':
            table = rest.pop(0)
        elif k == '--scatter':
            scatter = int(rest.pop(0))
        elif k == '--threads':
            threads = [int(x) for x in rest.pop(0).split(',')]
        elif k == '--from-json':
            from_json = rest.pop(0).split(',')
        elif k == '--variants':  # to look at a scene: these runs only, no checks
            only_variants = rest.pop(0).split(',')
        else:
            raise SystemExit('unknown option ' + k)
    if from_json:
        by_name = {}
        for f in from_json:  # a later file's result of an example replaces an earlier one's
            for r in json.load(open(f)):
                by_name[r['short']] = r
        merged = list(by_name.values())
        order = {ex['short']: n for n, ex in enumerate(EXAMPLES)}
        merged.sort(key=lambda r: order[r['short']])
        for r in merged:
            if 'error' not in r:
                evaluate(EXAMPLES[order[r['short']]], r)
        if json_out:
            json.dump(merged, open(json_out, 'w'), indent=1)
        if table:
            write_table(table, merged)
        return 0 if all(r['passed'] for r in merged) else 1
    if only:
        unknown = set(only) - set(ex['short'] for ex in EXAMPLES)
        if unknown:
            raise SystemExit('unknown example(s) %s; known: %s' % (','.join(sorted(unknown)), ','.join(
                ex['short'] for ex in EXAMPLES)))
    results, failed = [], 0
    for ex in EXAMPLES:
        if only and ex['short'] not in only:
            continue
        if only_variants:
            for v in only_variants:
                o = run_variant(ex, v, launcher, outdir)
                print(ex['short'], v, json.dumps({k: x for k, x in o.items() if k not in ('probe', 'plot')})[:2000])
                print('  loop %.2f s (CPU %.2f) for %d steps, dt %g, end contacts %s' % (
                    o['probe']['loop'], o['probe']['loopCpu'], o['probe']['loopSteps'], o['probe']['meanDt'],
                    o['probe']['contacts']))
            continue
        r = run_example(ex, launcher, outdir, threads, scatter)
        failed += 0 if r['passed'] else 1
        results.append(r)
        if json_out:  # after every example: a long run is readable while it goes on
            json.dump(results, open(json_out, 'w'), indent=1)
    if json_out:
        json.dump(results, open(json_out, 'w'), indent=1)
    if table:
        write_table(table, results)
    return 1 if failed else 0


def control_variant(ex):
    """The run the checks compare with: the script's own law, or for a
    linear-spring script YADE's Hertz-Mindlin (module docstring), unless
    the example names its control (examples.py: `control`)."""
    if 'control' in ex:
        return ex['control'][0]
    return 'hertz' if ex['family'] in examples.HERTZ else 'builtin'


def run_example(ex, launcher, outdir, threads, scatter):
    ctrl = control_variant(ex)
    r = dict(name=ex['name'], short=ex['short'], script=ex['script'], shortened=ex['shortened'], control=ctrl,
             checks=[], generic=[], scatterRuns=[], passed=False)
    try:
        variants = ['builtin'] + (['hertz'] if ctrl == 'hertz' else []) + ['demcontact']
        for v in variants:
            r[v] = run_variant(ex, v, launcher, outdir)
        for t in threads:
            if t != 1:
                for v in variants:
                    r['%s-j%d' % (v, t)] = run_variant(ex, v, launcher, outdir, threads=t)
                r['scatterRuns'].append('%s-j%d' % (ctrl, t))
        for k in range(1, scatter + 1):
            r['%s-s%d' % (ctrl, k)] = run_variant(ex, ctrl, launcher, outdir, seed=k)
            r['scatterRuns'].append('%s-s%d' % (ctrl, k))
    except RuntimeError as e:
        r['error'] = str(e)
        print('FAIL', ex['name'], ':', e)
        return r
    return evaluate(ex, r)


def evaluate(ex, r):
    """The checks of one example from its runs (also of a stored result:
    --from-json)."""
    ctrl = r['control'] = control_variant(ex)
    r.update(name=ex['name'], shortened=ex['shortened'], checks=[], generic=[], passed=False)
    if 'control' in ex:
        r['controlWhy'] = ex['control'][1]
    for v in [ctrl] + r['scatterRuns']:
        if 'stopped' in r[v]['probe']:
            r['error'] = '%s: the built-in law stopped (%s): %s' % (ex['name'], v, r[v]['probe']['stopped'])
            print('FAIL', r['error'])
            return r
    c, m = r[ctrl], r['demcontact']
    stopped = m['probe'].get('stopped')
    if 'refuse' in ex:
        # the law must refuse this script, with a message naming the parameter
        passed = bool(stopped) and re.search(ex['refuse'], stopped) is not None
        r['generic'].append(dict(key='refused', what='the demcontact run stops with an error matching %r' % ex['refuse'],
                                 control='runs', demcontact=stopped or 'ran on (%d in-loop errors: %s)' %
                                 (m.get('demcontactErrors', 0), m.get('demcontactLastError')), bound='stopped',
                                 passed=passed))
        v = verdict(ex, r['generic'][-1])
        print('%s %s: refused: %s%s' % (v, ex['short'], r['generic'][-1]['demcontact'], known_note(r['generic'][-1])))
        r['passed'] = counts(v)
        r['breakdown'] = None if stopped else breakdown(r)
        return r
    if stopped:
        r['generic'].append(dict(key='stopped', what='the demcontact run stopped', control='runs', demcontact=stopped,
                                 bound='runs', passed=False))
        v = verdict(ex, r['generic'][-1])
        print('%s %s: the demcontact run stopped: %s%s' % (v, ex['short'], stopped, known_note(r['generic'][-1])))
        r['breakdown'] = None
        r['passed'] = counts(v)
        return r
    ok = True
    for chk in ex['checks']:
        cv, mv = c[chk.key], m[chk.key]
        ref, bound = chk.reference(c, m), chk.bound(c, m)
        passed = abs(mv - ref) <= bound
        entry = dict(key=chk.key, what=chk.what, builtin=r['builtin'][chk.key], control=cv, demcontact=mv,
                     target=None if chk.target_key is None and chk.target is None else ref, bound=bound, passed=passed)
        if r['scatterRuns']:
            entry['scatter'] = max(abs(r[v][chk.key] - cv) for v in r['scatterRuns'])
        r['checks'].append(entry)
        v = verdict(ex, entry)
        ok = ok and counts(v)
        print('%s %s: %s %s %s demcontact %s %s(|diff| %s, bound %s%s)%s' % (
            v, ex['short'], chk.key, ctrl, fmt(cv), fmt(mv),
            '' if entry['target'] is None else 'target %s ' % fmt(ref), fmt(abs(mv - ref)), fmt(bound),
            '' if 'scatter' not in entry else ', scatter %s' % fmt(entry['scatter']), known_note(entry)))
    for key, what, cv, mv, bound, passed in generic_checks(ex, m, c, ctrl == 'hertz', r['builtin']):
        entry = dict(key=key, what=what, control=cv, demcontact=mv, bound=bound, passed=passed)
        if key.startswith('force:') or key == 'interactions':
            col = 0 if key == 'interactions' else 3
            kind = key[6:] if key.startswith('force:') else None
            vals = [(mean_counts(r[v], col).get(kind, 0.0) if kind else total(mean_counts(r[v], col)))
                    for v in r['scatterRuns']]
            if vals:
                entry['scatter'] = max(abs(x - cv) for x in vals)
        r['generic'].append(entry)
        v = verdict(ex, entry)
        ok = ok and counts(v)
        print('%s %s: %s %s demcontact %s (%s%s)%s' % (v, ex['short'], key, fmt(cv), fmt(mv), bound,
                                                       '' if 'scatter' not in entry else
                                                       ', scatter %s' % fmt(entry['scatter']), known_note(entry)))
    r['breakdown'] = breakdown(r)
    r['passed'] = ok
    return r


def verdict(ex, entry):
    """'ok', 'FAIL', or for a check the example's `known` names (a known
    limitation of the law's YADE layer, with its reason) 'known' when it
    fails and 'KNOWN-OK' when it passes: an example is passed when each of
    its checks is ok or known."""
    why = ex.get('unexplained', {}).get(entry['key'])
    if why is not None and not entry['passed']:
        entry['unexplained'] = why
    reason = ex.get('known', {}).get(entry['key'])
    if reason is not None:
        entry['known'] = reason
        return 'KNOWN-OK' if entry['passed'] else 'known'
    return 'ok  ' if entry['passed'] else 'FAIL'


def counts(v):
    return v in ('ok  ', 'known', 'KNOWN-OK')


def known_note(entry):
    if 'unexplained' in entry:
        return ' [not explained yet: %s]' % entry['unexplained']
    if 'known' not in entry:
        return ''
    if entry['passed']:
        return ' [listed as a known failure (%s), passes now]' % entry['known']
    return ' [known: %s]' % entry['known']


def loop_time(r, variant):
    v = r.get(variant)
    if v is None:
        return ''
    return '%.1f' % v['probe']['loop']


def status(c):
    if 'known' in c:
        return ' **known failure**: %s' % c['known'] if not c['passed'] else ' (listed as known: %s; passes)' % c['known']
    if 'unexplained' in c:
        return ' **failed** (not explained yet: %s)' % c['unexplained']
    return '' if c['passed'] else ' **failed**'


def control_name(r):
    return "YADE's Hertz-Mindlin" if r['control'] == 'hertz' else "the script's own law"


def write_table(path, results):
    lines = ['| example (shortened) | observable | control | demcontact | checked against | scatter of the control |',
             '|---|---|---|---|---|---|']
    for r in results:
        if 'error' in r:
            lines.append('| %s (%s) | run failed: %s | | | **failed** | |' % (r['name'], r['shortened'],
                                                                             r['error'].split('\n')[0].replace('|', '/')))
            continue
        rows = r['checks'] + r['generic']
        for k, c in enumerate(rows):
            if 'target' in c:
                ref = '%s ± %s' % ('control' if c['target'] is None else fmt(c['target']), fmt(c['bound']))
            else:
                ref = c['bound']
            lines.append('| %s | %s | %s | %s | %s%s | %s |' % (
                '%s (%s; control: %s)' % (r['name'], r['shortened'], control_name(r)) if k == 0 else '',
                c['what'].replace('|', '/'), fmt(c['control']).replace('|', '/'),
                fmt(c['demcontact']).replace('|', '/'), ref, status(c), fmt(c['scatter']) if 'scatter' in c else ''))
    runs = ['| example | control | interactions, mean over the samples: control / demcontact (ratio) | '
            'mean over the samples, zero overlap / overlap, no force / force: control | demcontact | '
            'end state, interactions (zero overlap / overlap, no force / force): '
            'control | demcontact | overlap / R* with force, 10/50/90 %: control | demcontact | '
            'mean O.dt control / demcontact | loop wall s, control / demcontact |',
            '|---|---|---|---|---|---|---|---|---|---|---|']
    for r in results:
        if 'error' in r or r.get('breakdown') is None:
            continue
        bd = r['breakdown']
        ctrl = r['control']

        def cls(c):
            return '%d (%d / %d / %d)' % tuple(c)

        def q(x):
            return ' / '.join('-' if v is None else '%.2g' % v for v in x)

        c, m = r[ctrl], r['demcontact']
        ci, mi = total(mean_counts(c, 0)), total(mean_counts(m, 0))
        ratio = '%.2f' % (mi / ci) if ci > 0 else '-'

        def means(v):
            return ' / '.join('%.1f' % total(mean_counts(v, k)) for k in (1, 2, 3))

        runs.append('| %s | %s | %.1f / %.1f (%s) | %s | %s | %s | %s | %s | %s | %.3g / %.3g | %s / %s |' % (
            r['short'], control_name(r), ci, mi, ratio, means(c), means(m), cls(bd[ctrl]), cls(bd['demcontact']),
            q(bd[ctrl + 'Overlap']), q(bd['demcontactOverlap']), c['probe']['meanDt'], m['probe']['meanDt'],
            loop_time(r, ctrl), loop_time(r, 'demcontact')))
    block = ('\n'.join(lines) + '\n\nContacts of the runs (interactions and those carrying force, mean over the '
             'samples the probe takes during the run; the end state by class; the overlap quantiles of the contacts '
             'with force at the end; mean O.dt of the run; wall time of the simulation loop alone, -j 1):\n\n' +
             '\n'.join(runs) +
             '\n\nWritten by `tests/examples/yade/run.py` (`bash scripts/host-examples.sh yade --table docs/yade.md`).\n')
    text = open(path).read()
    a, z = '<!-- yade-examples -->\n', '<!-- /yade-examples -->'
    i, j = text.index(a) + len(a), text.index(z)
    open(path, 'w').write(text[:i] + block + text[j:])


if __name__ == '__main__':
    sys.exit(main(sys.argv))
