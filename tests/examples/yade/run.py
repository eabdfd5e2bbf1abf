#!/usr/bin/env python3
"""The YADE examples that Debian's yade ships, as a regression suite of the
demcontact law (issue 14; `scripts/host-examples.sh yade` runs it).

For each example the installed script (/usr/share/doc/yade/examples/...) is
read and written, at run time, to a scratch directory twice:
  - builtin: the script with its own law, shortened (fewer steps or a
    shorter simulated time, fewer particles where it makes them) and made
    headless (no qt; no plot files inside the loop);
  - demcontact: the same, with the smallest change a user makes, the two
    functors of the InteractionLoop (Ip2_..._MindlinPhys or
    Ip2_ViscElMat_ViscElMat_ViscElPhys -> Ip2_FrictMat_FrictMat_DemContactPhys,
    keeping their MatchMaker arguments; the Law2 -> Law2_ScGeom_DemContactPhys_DemContact).
A few lines appended to both write the example's observables as JSON. Both
run in the same YADE (the demcontact-yade launcher, -n -j 1). Each check
compares an observable of the demcontact run with the built-in run's, within
a stated tolerance (the reasons are in docs/yade.md, "The shipped examples").
Every edit must match the installed file as expected, else the example fails
(a changed example is noticed, not silently run unmodified).

usage: run.py LAUNCHER OUTDIR [--only NAME[,NAME...]] [--json FILE] [--table FILE] [--scatter]
  --scatter: also run the built-in law with -j 2 (another order of the
  contacts: round-off that a granular flow amplifies) and report how far
  its observables move, the scatter the tolerances are set against.
  --table FILE: replace the block between <!-- yade-examples --> and
  <!-- /yade-examples --> of FILE (docs/yade.md) with the results table.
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

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import inputs  # noqa: E402

EXAMPLES_DIR = os.environ.get('DEMCONTACT_YADE_EXAMPLES', '/usr/share/doc/yade/examples')

# The two functors, per family of built-in law (regex, replacement, count).
SWAP = {
    'mindlin': [
        (r'Ip2_FrictMat_FrictMat_MindlinPhys\(', 'Ip2_FrictMat_FrictMat_DemContactPhys(', 1),
        # Mindlin's own keywords (preventGranularRatcheting) go; a label stays
        (r"Law2_ScGeom_MindlinPhys_Mindlin\((?:preventGranularRatcheting=False|label='contactLaw')?\)",
         lambda m: 'Law2_ScGeom_DemContactPhys_DemContact(%s)' % ("label='contactLaw'" if 'label' in m.group(0) else ''),
         1),
    ],
    'viscel': [
        (r'Ip2_ViscElMat_ViscElMat_ViscElPhys\(', 'Ip2_FrictMat_FrictMat_DemContactPhys(', 1),
        (r'Law2_ScGeom_ViscElPhys_Basic\(\)', 'Law2_ScGeom_DemContactPhys_DemContact()', 1),
    ],
}

# Appended to every script: the observables, and demcontact's error count.
EPILOGUE = r'''
# ---- appended by tests/examples/yade/run.py: the observables ----
import json as _json, os as _os
def _spheres():
    return [b for b in O.bodies if b is not None and isinstance(b.shape, Sphere)]
_obs = {}
%s
_obs['iter'] = O.iter
_obs['time'] = O.time
try:
    _obs['demcontactErrors'] = Law2_ScGeom_DemContactPhys_DemContact.nErrors
    _obs['demcontactLastError'] = Law2_ScGeom_DemContactPhys_DemContact.lastError
except NameError:
    pass
_json.dump(_obs, open(_os.environ['DEMCONTACT_EXAMPLE_OUT'], 'w'), indent=1)
'''

KINETIC = "sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in _spheres())"


class Check:
    """|demcontact - reference| <= rel |reference| + abs for one observable,
    the reference being the built-in law's run, or a `target` (a closed form
    of the request, where the built-in law is known to miss it: docs/yade.md)."""

    def __init__(self, key, rel, abs_=0.0, what='', target=None):
        self.key, self.rel, self.abs, self.what, self.target = key, rel, abs_, what, target

    def reference(self, builtin):
        return builtin if self.target is None else self.target

    def bound(self, builtin):
        extra = self.abs(builtin) if callable(self.abs) else self.abs
        return self.rel * abs(self.reference(builtin)) + extra


EXAMPLES = [
    dict(
        name='DEM2020 Case1 silo flow',
        short='case1',
        script='DEM2020Benchmark/Case1_SiloFlow.py',
        family='mindlin',
        args=['small', 'M1', '0.05'],
        prepare=lambda d: inputs.case1_silo(d, 'small'),
        edits=[
            # headless, no files in the loop
            (r"^\tplot\.plot\(noShow=True\)\.savefig\([^\n]*\)\n", '', 1),
            (r"^\tplot\.saveDataTxt\([^\n]*\)\n", '', 1),
        ],
        observe="_obs['discharged'] = numErased\n_obs['retained'] = numSpheres - numErased\n"
        "_obs['kineticEnergy'] = " + KINETIC,
        # a discharge through an orifice of 5.5 particle diameters is
        # intermittent: counts in a window scatter by about their square root
        checks=[Check('discharged', 0.0, lambda n: 2.0 * math.sqrt(max(n, 1.0)),
                      'particles discharged through the orifice in 0.05 s (bound 2 sqrt(n))')],
        shortened='0.05 s of discharge (the benchmark: 5 s); about 1000 particles (122k)',
    ),
    dict(
        name='DEM2020 Case2 rotating drum',
        short='case2',
        script='DEM2020Benchmark/Case2_rotating_drum_openmp.py',
        family='mindlin',
        args=['0.04'],
        prepare=lambda d: inputs.case2_drum(d),
        edits=[
            (r"while O\.time < 5:", "while O.time < simulatedTime - 0.5 * O.dt:", 1),
            (r"^\tplot\.plot\(noShow=True\)\.savefig\([^\n]*\)\n", '', 1),
            (r"^\tplot\.saveDataTxt\([^\n]*\)\n", '', 1),
            (r"^\t\tplot\.saveDataTxt\([^\n]*\)\n\t\tplot\.plot\(noShow=True\)\.savefig\([^\n]*\)\n", '\t\tpass\n', 1),
        ],
        observe="_s = _spheres()\n_obs['kineticEnergy'] = " + KINETIC + "\n"
        "_obs['meanZ'] = sum(b.state.pos[2] for b in _s) / len(_s)\n"
        "_obs['meanX_M1'] = sum(b.state.pos[0] for b in _s if b.material.label == 'M1') / "
        "max(1, sum(1 for b in _s if b.material.label == 'M1'))\n"
        "_obs['zones'] = list(getNumParticlesInQuadrants())",
        checks=[Check('meanZ', 0.0, 1.5e-3, 'mean height of the particles [m] (drum radius 30 mm)'),
                Check('meanX_M1', 0.0, 1.5e-3, 'mean x of the M1 particles [m]')],
        shortened='0.04 s of rotation (5 s); about 500 particles',
    ),
    dict(
        name='DEM2020 Case3 penetration',
        short='case3',
        script='DEM2020Benchmark/Case3_PenetrationTest.py',
        family='mindlin',
        args=None,  # [N, simulated time]: N from the prepared input
        time='0.005',
        prepare=lambda d: inputs.case3_penetration(d),
        edits=[],
        # the script's own record: the steel sphere's height every 0.5 ms
        observe="_obs['lowestZ'] = min(plot.data['z'])\n_obs['sphereZ'] = bSphere.state.pos[2]\n"
        "_obs['sphereVz'] = bSphere.state.vel[2]\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[Check('lowestZ', 0.0, 1e-3, 'lowest height of the steel sphere, sampled every 0.5 ms [m]'),
                Check('sphereVz', 0.0, 0.5, 'its vertical velocity at the end [m/s] (impact at 5 m/s)')],
        shortened='0.005 s (0.1 s); 864 particles (25000)',
    ),
    dict(
        name='spheresFactory',
        short='factory',
        script='spheresFactory.py',
        family='mindlin',
        args=[],
        edits=[(r"^O\.run\(\)\s*$", 'O.run(9000, True)', 1)],
        observe="_s = _spheres()\n_obs['inserted'] = factory.numParticles\n_obs['inDomain'] = len(_s)\n"
        "_obs['kineticEnergy'] = " + KINETIC + "\n_obs['meanZ'] = sum(b.state.pos[2] for b in _s) / max(1, len(_s))",
        checks=[Check('inserted', 0.02, 5, 'particles the BoxFactory inserted'),
                Check('kineticEnergy', 0.10, 0.0, 'kinetic energy of the particles at the end [J]')],
        shortened='9000 steps (until 10000 particles + 8000 steps)',
    ),
    dict(
        name='hourglass (ViscElMat tc, en, et)',
        short='hourglass',
        script='hourglass/hourglass.py',
        family='viscel',
        args=[],
        files=['hourglass/hourglass.mesh'],
        edits=[
            (r"maxParticles=1500,", 'maxParticles=400,', 1),
            # VTKRecorder segfaults in this Debian build when headless
            (r"        VTKRecorder\(\n(?:.*\n)*?        \),\n        VTKRecorder\([^\n]*\),\n", '', 1),
            (r"\nfrom yade import qt\nqt\.View\(\)\nr = qt\.Renderer\(\)\n?", '\nO.run(7000, True)\n', 1),
        ],
        observe="_s = _spheres()\n_obs['generated'] = factorySpheres.numParticles\n"
        "_obs['meanZ'] = sum(b.state.pos[2] for b in _s) / max(1, len(_s))\n"
        "_obs['below'] = sum(1 for b in _s if b.state.pos[2] < 0)\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[Check('generated', 0.0, 0, 'particles generated (400 asked)'),
                Check('meanZ', 0.0, 1.5e-3, 'mean height of the particles [m] (particle radius 0.25 mm)')],
        shortened='7000 steps (before the first turn at 13000), 400 particles (1500)',
    ),
    # The two below are the test suite's subset (tests/yade_examples.rs).
    dict(
        name='simple-scene/2SpheresNormVisc (ViscElMat; plots Fn, Fv)',
        short='2spheres',
        script='simple-scene/2SpheresNormVisc.py',
        family='viscel',
        args=[],
        edits=[
            (r"^from yade import utils, plot, qt$", 'from yade import utils, plot', 1),
            (r"^o\.dt = 0\.000002 \* tc$", 'o.dt = 0.0002 * tc', 1),
            (r"^plot\.plot\(\)\n", '', 1),
            (r"^O\.run\(1\)\nqt\.View\(\)$", 'O.run(7000, True)', 1),
        ],
        # the script's plot data (what its plot shows), and what the test
        # needs to check Fn and Fv against the closed form
        observe="_obs['plot'] = {k: list(v) for k, v in plot.data.items()}\n"
        "_obs['samples'] = sum(1 for x in plot.data.get('Fn', []) if x > 0)\n"
        "_obs['e'] = O.bodies[id2].state.vel[2] / -1.0\n_obs['mass'] = O.bodies[id2].state.mass\n"
        "_obs['dt'] = O.dt\n_obs['tc'] = tc\n_obs['en'] = en\n_obs['radius'] = Rad",
        # e of the request: gravity changes the rebound speed by less than
        # g (t_c + 4 t_c/10) = 1.4e-3 m/s (of 1 m/s) by the end
        checks=[Check('e', 0.0, 1.4e-3, 'rebound speed / impact speed at the end (en = 0.7)', target=-0.7)],
        shortened='7000 steps of dt = 2e-4 tc (the script: dt = 2e-6 tc, run from the GUI)',
    ),
    dict(
        name='ViscElMatchMaker (MatchMaker en, et, frictAngle on ViscElMat)',
        short='viscelmm',
        script='ViscElMatchMaker.py',
        family='viscel',
        args=[],
        edits=[
            (r"^plot\.plot\(\)\n", '', 1),
            (r"^from yade import qt\nqt\.View\(\)\n", '', 1),
            # the per-pair values of the three interactions, after the script's first step
            (r"^O\.run\(100000, True\)$",
             "_pairs = {}\nfor _a, _b in ((id11, id12), (id21, id22), (id31, id32)):\n"
             "    _p = O.interactions[_a, _b].phys\n"
             "    _pairs['%d-%d' % (_a, _b)] = dict(tangensOfFrictionAngle=_p.tangensOfFrictionAngle,\n"
             "        en=getattr(_p, 'en', None), et=getattr(_p, 'et', None), tc=getattr(_p, 'tc', None))\n"
             "O.run(1000, True)", 1),
        ],
        observe="_obs['pairs'] = _pairs\n"
        "for _k, _i in (('vz12', id12), ('vz22', id22), ('vz32', id32)): _obs[_k] = O.bodies[_i].state.vel[2]\n"
        "_obs['frict12'] = _pairs['%d-%d' % (id11, id12)]['tangensOfFrictionAngle']\n"
        "_obs['frict22'] = _pairs['%d-%d' % (id21, id22)]['tangensOfFrictionAngle']\n"
        "_obs['frict32'] = _pairs['%d-%d' % (id31, id32)]['tangensOfFrictionAngle']\n"
        "_obs['dt'] = O.dt\n_obs['tc'] = tc",
        # the rebound of each pair at 2 ms: en v0 - g (2 ms - tc), within the
        # impulse of gravity during the contact, g tc = 9.8e-3 m/s
        checks=[Check('frict12', 0.0, 0.0, 'friction of the pair mat1-mat2 (MatchMaker frictAngle 0.1)'),
                Check('frict22', 0.0, 0.0, 'friction of mat1-mat3 (0.2)'),
                Check('frict32', 0.0, 0.0, 'friction of mat2-mat3 (0.3)')]
        + [Check(k, 0.0, 9.81e-3, 'vertical speed at 2 ms, pair of en = %g [m/s] (impact 0.5 m/s)' % e,
                 target=e * 0.5 - 9.81 * (2e-3 - 1e-3)) for k, e in (('vz12', 0.9), ('vz22', 0.5), ('vz32', 0.1))],
        shortened='1000 steps (100000)',
    ),
]


def edit(text, edits, name):
    for pattern, repl, count in edits:
        text, n = re.subn(pattern, repl, text, flags=re.M)
        if n != count:
            raise RuntimeError('%s: the edit %r matched %d times, expected %d (changed example?)' % (name, pattern, n,
                                                                                                     count))
    return text


def run_variant(ex, variant, launcher, outdir, threads=1):
    d = os.path.join(outdir, ex['short'], variant + ('' if threads == 1 else '-j%d' % threads))
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    for f in ex.get('files', []):
        shutil.copy(os.path.join(EXAMPLES_DIR, f), d)
    prepared = ex['prepare'](d) if 'prepare' in ex else None
    src = open(os.path.join(EXAMPLES_DIR, ex['script'])).read()
    text = edit(src, ex['edits'], ex['name'])
    if variant == 'demcontact':
        text = edit(text, SWAP[ex['family']], ex['name'])
    text += EPILOGUE % ex['observe']
    script = os.path.join(d, os.path.basename(ex['script']))
    open(script, 'w').write(text)
    args = ex['args'] if ex['args'] is not None else [str(prepared), ex['time']]
    out = os.path.join(d, 'observables.json')
    env = dict(os.environ, DEMCONTACT_EXAMPLE_OUT=out, OMP_NUM_THREADS=str(threads))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    p = subprocess.run([launcher, '-n', '-j', str(threads), '-x', script] + args, cwd=d, env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True)
    wall = time.time() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    open(os.path.join(d, 'yade.log'), 'w').write(p.stdout)
    if p.returncode != 0 or not os.path.exists(out):
        raise RuntimeError('%s (%s): yade exited with %d; log %s:\n%s' % (ex['name'], variant, p.returncode,
                                                                          os.path.join(d, 'yade.log'), p.stdout[-3000:]))
    obs = json.load(open(out))
    obs['cpu'] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    obs['wall'] = wall
    obs['warnings'] = [l for l in p.stdout.splitlines() if 'demcontact' in l and ('WARNING' in l or 'error' in l)]
    return obs


def fmt(x):
    if isinstance(x, float):
        return '%.4g' % x
    return str(x)


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    launcher, outdir = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    only = None
    json_out = table = None
    scatter = False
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
            scatter = True
        else:
            raise SystemExit('unknown option ' + k)
    results, failed = [], 0
    for ex in EXAMPLES:
        if only and ex['short'] not in only:
            continue
        r = dict(name=ex['name'], short=ex['short'], script=ex['script'], shortened=ex['shortened'], checks=[])
        try:
            r['builtin'] = run_variant(ex, 'builtin', launcher, outdir)
            r['demcontact'] = run_variant(ex, 'demcontact', launcher, outdir)
            if scatter:
                r['builtin-j2'] = run_variant(ex, 'builtin', launcher, outdir, threads=2)
        except RuntimeError as e:
            r['error'] = str(e)
            failed += 1
            print('FAIL', ex['name'], ':', e)
            results.append(r)
            continue
        ok = r['demcontact'].get('demcontactErrors', 0) == 0
        if not ok:
            print('FAIL', ex['name'], ': demcontact errors:', r['demcontact'].get('demcontactLastError'))
        for c in ex['checks']:
            b, m = r['builtin'][c.key], r['demcontact'][c.key]
            passed = abs(m - c.reference(b)) <= c.bound(b)
            r['checks'].append(dict(key=c.key, what=c.what, builtin=b, demcontact=m, target=c.target, bound=c.bound(b),
                                    passed=passed))
            if 'builtin-j2' in r:
                r['checks'][-1]['scatter'] = abs(r['builtin-j2'][c.key] - b)
                print('     scatter of the built-in law (-j 2): %s' % fmt(r['checks'][-1]['scatter']))
            ok = ok and passed
            print('%s %s: %s builtin %s demcontact %s %s(|diff| %s, bound %s)' % (
                'ok  ' if passed else 'FAIL', ex['name'], c.key, fmt(b), fmt(m),
                '' if c.target is None else 'target %s ' % fmt(c.target), fmt(abs(m - c.reference(b))), fmt(c.bound(b))))
        r['passed'] = ok
        failed += 0 if ok else 1
        results.append(r)
    if json_out:
        json.dump(results, open(json_out, 'w'), indent=1)
    if table:
        write_table(table, results)
    return 1 if failed else 0


def write_table(path, results):
    lines = ['| example (shortened) | observable | built-in law | demcontact | checked against | CPU s (built-in / '
             'demcontact) |', '|---|---|---|---|---|---|']
    for r in results:
        if 'error' in r:
            lines.append('| %s | run failed | | | | |' % r['name'])
            continue
        for k, c in enumerate(r['checks']):
            ref = 'built-in' if c['target'] is None else fmt(c['target'])
            lines.append('| %s | %s | %s | %s | %s ± %s%s%s | %s |' % (
                '%s (%s)' % (r['name'], r['shortened']) if k == 0 else '', c['what'], fmt(c['builtin']),
                fmt(c['demcontact']), ref, fmt(c['bound']),
                '' if 'scatter' not in c else ' (-j 2 scatter %s)' % fmt(c['scatter']), '' if c['passed'] else ' **failed**',
                '%.0f / %.0f' % (r['builtin']['cpu'], r['demcontact']['cpu']) if k == 0 else ''))
    block = '\n'.join(lines) + '\n\nWritten by `tests/examples/yade/run.py` (`bash scripts/host-examples.sh yade`).\n'
    text = open(path).read()
    a, b = '<!-- yade-examples -->\n', '<!-- /yade-examples -->'
    i, j = text.index(a) + len(a), text.index(b)
    open(path, 'w').write(text[:i] + block + text[j:])


if __name__ == '__main__':
    sys.exit(main(sys.argv))
