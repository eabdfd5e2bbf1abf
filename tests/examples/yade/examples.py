"""The shipped YADE examples that run.py runs: for each, the installed script,
the edits that shorten it and make it headless (both laws), the observables
it records, and the checks (docs/yade.md, "The shipped examples", gives the
reasons of each tolerance).

Keys of an example: name, short (the --only name), script (under the
examples directory), family (the SWAP of its law) or swap (its own list),
args (command-line arguments; None: from `prepare`), files (copied next to
the script), prepare (writes inputs the script would download), edits (regex,
replacement, count: on both variants), observe (Python appended to the
script: fills `_obs`), checks, shortened (how it was shortened), scatter
('perturb': the scatter runs move the bodies; 'seed': the edits pass
_dc_probe.seed() to the script's random packing), refuse (a regex: the
demcontact run must stop with an error whose message matches it), known
(check key -> reason: a check that fails for a known limitation of the YADE
layer, reported as a known failure with the reason; the run says so when it
passes), control ((variant, reason): the run the checks compare with, where
run.py's rule would pick another), stiffness (('viscel', en) or
('hertz-linear', poisson): demcontact's spring is documented as softer than
the control's, docs/yade.md "Contact counts against YADE's own laws"; the
count checks then allow the excess of contacts that softness predicts:
`overlap_ratio`), unexplained (check key -> reason: a check that fails for
a reason not yet explained; still a failure, reported with the reason).
"""
import math

import inputs


class Check:
    """|demcontact - reference| <= rel |reference| + abs for one observable,
    the reference being the built-in law's run, a `target` (a closed form of
    the request, where the built-in law is known to miss it: docs/yade.md),
    or `target_key`, an observable of the demcontact run itself (a closed
    form that run computed from its own state); `bound_key` adds an
    observable of the demcontact run to the bound."""

    def __init__(self, key, rel, abs_=0.0, what='', target=None, target_key=None, bound_key=None):
        self.key, self.rel, self.abs, self.what, self.target = key, rel, abs_, what, target
        self.target_key, self.bound_key = target_key, bound_key

    def reference(self, builtin, demcontact=None):
        if self.target_key is not None:
            return demcontact[self.target_key]
        return builtin[self.key] if self.target is None else self.target

    def bound(self, builtin, demcontact=None):
        ref = self.reference(builtin, demcontact)
        extra = self.abs(builtin[self.key]) if callable(self.abs) else self.abs
        if self.bound_key is not None:
            extra += demcontact[self.bound_key]
        return self.rel * abs(ref) + extra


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
    # YADE's linear elastic spring and Coulomb slider (no damping: NewtonIntegrator's
    # damping dissipates) -> demcontact's default, Hertz-Mindlin with en = 1
    'frict': [
        (r'Ip2_FrictMat_FrictMat_FrictPhys\(\)', 'Ip2_FrictMat_FrictMat_DemContactPhys()', 1),
        (r'Law2_ScGeom_FrictPhys_CundallStrack\(\)', 'Law2_ScGeom_DemContactPhys_DemContact()', 1),
    ],
}

# The same scripts with YADE's own Hertz-Mindlin law (no damping: en
# not given), the law of demcontact's default: for a 'frict' script the
# reference of the contact counts (a linear spring kn = E r is stiffer than
# Hertz with the same E at the overlaps of these scenes, so it makes fewer
# contacts: docs/yade.md)
HERTZ = {
    'frict': [
        (r'Ip2_FrictMat_FrictMat_FrictPhys\(\)', 'Ip2_FrictMat_FrictMat_MindlinPhys()', 1),
        (r'Law2_ScGeom_FrictPhys_CundallStrack\(\)', 'Law2_ScGeom_MindlinPhys_Mindlin()', 1),
    ],
}

def _h(a):
    """h(a) of the linear law's force criterion (docs/physics.md): e_f =
    exp(-2 a h(a)), contact time 2 h(a) t0."""
    if a < 1.0:
        return math.acos(a) / math.sqrt(1.0 - a * a)
    if a > 1.0:
        return math.acosh(a) / math.sqrt(a * a - 1.0)
    return 1.0


def viscel_stiffness_ratio(en):
    """demcontact's kn / YADE's ViscElPhys kn for the same t_c and e (both
    linear springs on the same m*): the force criterion's
    (tau_f / t_c)^2 m*, tau_f = 2 h(a), a from e = exp(-2 a h(a))
    (docs/physics.md), against YADE's overlap-criterion spring
    (pi^2 + ln^2 e) m* / t_c^2 (Ip2_ViscElMat_ViscElMat_ViscElPhys).
    0.518 at e = 0.3 (docs/yade.md, baraban)."""
    lo, hi = 0.0, 50.0
    for _ in range(200):  # e_f(a) decreases in a
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if math.exp(-2.0 * mid * _h(mid)) > en else (lo, mid)
    tau = 2.0 * _h(0.5 * (lo + hi))
    return tau ** 2 / (math.pi ** 2 + math.log(en) ** 2)


def overlap_ratio(stiffness, control_overlap):
    """The overlap of demcontact's contacts over the control's under the same
    load, from the documented stiffness difference of the two springs
    (`stiffness` of an example; `control_overlap`: the control's median
    overlap / R* of the sphere-sphere contacts with force):
      - ('viscel', en): linear springs, delta = F / k: the inverse of
        viscel_stiffness_ratio (1.93 at e = 0.3);
      - ('hertz-linear', nu): the control YADE's linear FrictPhys, kn = E r
        for equal spheres (F = E r delta_L), demcontact Hertz with the same
        E, F = 4/3 E* sqrt(R*) delta_H^1.5, E* = E / (2 (1 - nu^2)),
        R* = r / 2: at equal F, with x = delta / r,
        x_H = (3 / sqrt(2) (1 - nu^2) x_L)^(2/3), so the ratio is
        (3 / sqrt(2) (1 - nu^2))^(2/3) x_L^(-1/3), x_L = control_overlap / 2.
    The bound of the count checks (run.py, generic_checks) is COUNT_RATIO
    times this ratio: the pairs in contact under an overlap scale delta are
    those whose unloaded gap is below about delta; the number N(h) of pairs
    with a gap below h is the integral from 0 to h of the gap density, which
    is largest at contact (the pair distribution of a granular packing peaks
    at contact and falls off beyond), so N is concave with N(0) = 0 and
    N(rho h) <= rho N(h) for rho >= 1: a rho times larger overlap scale makes
    at most rho times as many contacts."""
    kind, value = stiffness
    if kind == 'viscel':
        return 1.0 / viscel_stiffness_ratio(value)
    if kind == 'hertz-linear':
        x = max(control_overlap, 1e-12) / 2.0
        return max(1.0, (3.0 / math.sqrt(2.0) * (1.0 - value ** 2)) ** (2.0 / 3.0) * x ** (-1.0 / 3.0))
    raise ValueError('stiffness %r: kind must be viscel or hertz-linear' % kind)


KINETIC = "sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in _spheres())"
NO_QT = (r"^from yade import qt\n", '', 1)


def mean_of(expr, where='_spheres()'):
    return "sum(%s for b in %s) / max(1, len(%s))" % (expr, where, where)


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
            (r"^\t\tO\.run\(substeps, True\)$", '\t\t_dc_probe.run(substeps, 1)', 1),
            # this YADE has MPI, so the script takes its mpirun branch (which
            # with one thread is O.run(substeps, True))
            (r"^\t\tmp\.mpirun\(substeps, numThreads, withMerge=True\)", '\t\t_dc_probe.run(substeps, 1)', 1),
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
            (r"^O\.run\(1, True\)$", '_dc_probe.run(1, 1)', 1),
            (r"^O\.run\(NSTEPS, True\)$", '_dc_probe.run(NSTEPS, 1)', 1),
            (r"^\tO\.run\(substeps, True\)$", '\t_dc_probe.run(substeps, 1)', 1),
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
        edits=[(r"^O\.run\(-1, wait=opts\.nogui\)$", '_dc_probe.run_until_stop()', 1)],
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
        edits=[(r"^O\.run\(\)\s*$", '_dc_probe.run(9000)', 1)],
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
            (r"\nfrom yade import qt\nqt\.View\(\)\nr = qt\.Renderer\(\)\n?", '\n_dc_probe.run(7000)\n', 1),
        ],
        observe="_s = _spheres()\n_obs['generated'] = factorySpheres.numParticles\n"
        "_obs['meanZ'] = sum(b.state.pos[2] for b in _s) / max(1, len(_s))\n"
        "_obs['below'] = sum(1 for b in _s if b.state.pos[2] < 0)\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[Check('generated', 0.0, 0, 'particles generated (400 asked)'),
                Check('meanZ', 0.0, 1.5e-3, 'mean height of the particles [m] (particle radius 0.25 mm)')],
        # tc = 0.1 ms, en = et = 0.01 (the script's material): at e = 0.01 the
        # force criterion's spring for the same t_c is 0.0295 of YADE's
        # (docs/yade.md, "Contact counts against YADE's own laws")
        stiffness=('viscel', 0.01),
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
            (r"^O\.run\(1\)\nqt\.View\(\)$", '_dc_probe.run(7000)', 1),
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
             "_dc_probe.run(1000)", 1),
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
    dict(
        name='simple-scene (a sphere dropped on a box, FrictPhys; NewtonIntegrator damping 0.1)',
        short='simplescene',
        script='simple-scene/simple-scene.py',
        family='frict',
        args=[],
        edits=[
            (r"^o\.save\('/tmp/a\.xml\.bz2'\)\n", '', 1),
            (r"^try:\n\tfrom yade import qt\n\tqt\.View\(\)\n\tqt\.Controller\(\)\nexcept ImportError:\n\tpass\n", '', 1),
            (r"^O\.run\(20000\)$", '_dc_probe.track([1])\n_dc_probe.run(20000, 100)', 1),
        ],
        # The rebounds: an elastic contact under NewtonIntegrator's damping
        # alpha (the net force scaled by 1 + alpha while the sphere moves into
        # the box, 1 - alpha while it leaves) gives back (1 - alpha)/(1 + alpha)
        # of the kinetic energy, whatever the spring: e = sqrt(0.9/1.1) =
        # 0.9045 when the weight is small against the contact force; where it
        # is not (the start and end of the contact, longer for the softer
        # Hertz spring) the damping acts on the weight too: bound 0.02.
        # The force of every contact step against Hertz's closed form with the
        # script's moduli (E* = E / (2 (1 - nu^2)), R* = r on the flat box).
        observe="_r = _dc_probe.bounces(1)\n_obs['bounces'] = len(_r)\n"
        "_obs['e1'] = -_r[0][1] / _r[0][0] if _r else 0.0\n"
        "_obs['eAll'] = [-x[1] / x[0] for x in _r]\n_obs['contactSteps'] = [x[2] for x in _r]\n"
        "_b = O.bodies[1]\n_m = _b.material\n_es = _m.young / (2 * (1 - _m.poisson ** 2))\n"
        "_c = [row[4] for row in _dc_probe.tracks[1] if row[4] is not None and row[4][1] > 0]\n"
        "_peak = max([f for f, d in _c] + [1e-300])\n"
        "_obs['hertzError'] = max([abs(f - 4 / 3 * _es * _b.shape.radius ** 0.5 * d ** 1.5) for f, d in _c] + [0.0]) / _peak\n"
        "_obs['contactSamples'] = len(_c)\n"
        "_obs['z'] = _b.state.pos[2]\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[Check('e1', 0.0, 0.02, 'first rebound: speed after / before (NewtonIntegrator damping 0.1: '
                      'sqrt(0.9/1.1) = 0.9045 for any spring)'),
                Check('hertzError', 0.0, 1e-9, 'largest |F - 4/3 E* sqrt(R*) delta^1.5| / peak force of the contact '
                      'steps (Hertz with the script\'s moduli)', target=0.0)],
        shortened='as shipped: 20000 steps',
    ),
    dict(
        name='test/mindlin.py (two spheres pressed by gravity, MindlinPhys; poisson = 0.6)',
        short='mindlin',
        script='test/mindlin.py',
        family='mindlin',
        args=[],
        edits=[
            (r"^from yade import qt\nqt\.View\(\)\nqt\.Controller\(\)\n", '', 1),
            (r"^O\.run\(100, True\)\nplot\.plot\(subPlots=False\)$", '_dc_probe.run(100)', 1),
        ],
        observe="_obs['fn'] = list(plot.data.get('fn', []))\n_obs['un'] = list(plot.data.get('un', []))",
        checks=[],
        # Poisson's ratio 0.6 is outside the isotropic range (-1, 0.5]: the
        # core refuses the pair, and the run must stop saying so
        refuse='poisson',
        shortened='as shipped: 100 steps',
    ),
    dict(
        name='funnel (spheres through a GTS funnel of facets, FrictPhys)',
        short='funnel',
        script='funnel.py',
        family='frict',
        args=[],
        scatter='seed',
        edits=[
            (r"sp\.makeCloud\(Vector3\(-1, -9, 30\), Vector3\(1, -13, 32\), \.2, rRelFuzz=\.3\)",
             'sp.makeCloud(Vector3(-1, -9, 30), Vector3(1, -13, 32), .2, rRelFuzz=.3, seed=_dc_probe.seed(1))', 1),
            # VTKRecorder writes to /tmp (and crashes this Debian build headless)
            (r",\n        VTKRecorder\(iterPeriod=100, recorders=\['spheres', 'facets', 'colors'\], fileName='/tmp/p1-'\)\n",
             '\n', 1),
            (r"^from yade import qt\nqt\.Controller\(\)\nqt\.View\(\)\n", '', 1),
            (r"^O\.run\(8500\)$", "_dc_probe.extra = lambda: dict(below=sum(1 for b in O.bodies if isinstance(b.shape, Sphere) "
             "and b.state.pos[2] < 20))\n_dc_probe.run(8500, 34)", 1),
        ],
        observe="_s = _spheres()\n_obs['n'] = len(_s)\n_obs['meanZ'] = " + mean_of('b.state.pos[2]') + "\n"
        "_obs['below20'] = sum(1 for b in _s if b.state.pos[2] < 20)\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        shortened='as shipped: 8500 steps',
    ),
    dict(
        name='mill (a rotating mill of facets, FrictPhys)',
        short='mill',
        script='mill.py',
        family='frict',
        args=[],
        scatter='seed',
        edits=[
            (r"sp\.makeCloud\(bb\[0\], bb\[1\], sphRad, sphRadFuzz, int\(\.25 \* vol / \(\(4\. / 3\) \* pi \* sphRad\*\*3\)\), False\)",
             'sp.makeCloud(bb[0], bb[1], sphRad, sphRadFuzz, int(.25 * vol / ((4. / 3) * pi * sphRad**3)), False, '
             'seed=_dc_probe.seed(1 + i))', 1),
            (r"^from yade import qt\nv = qt\.View\(\)\n(?:v\.[^\n]*\n)*", '_dc_probe.run(3000)\n', 1),
        ],
        observe="_s = _spheres()\n_obs['n'] = len(_s)\n_obs['meanY'] = " + mean_of('b.state.pos[1]') + "\n"
        "_obs['meanZ'] = " + mean_of('b.state.pos[2]') + "\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        shortened='3000 steps',
    ),
    dict(
        name='baraban (a rotating drum from STL, ViscElMat tc, en, et)',
        short='baraban',
        script='baraban/baraban.py',
        family='viscel',
        args=[],
        files=['baraban/baraban.stl'],
        edits=[(r"^from yade import qt\nqt\.View\(\)\n#O\.saveTmp\(\)\n#O\.run\(\)$", '_dc_probe.run(5000)', 1)],
        observe="_obs['meanX'] = " + mean_of('b.state.pos[0]') + "\n_obs['meanY'] = " + mean_of('b.state.pos[1]') +
        "\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        # tc = 1 ms, en = 0.3 (the script's materials): demcontact's spring at
        # the same t_c is 0.518 of YADE's
        stiffness=('viscel', 0.3),
        shortened='5000 steps (the script: run from the GUI)',
    ),
    dict(
        name='bulldozer (a facet blade pushing clumps, FrictPhys)',
        short='bulldozer',
        script='bulldozer/bulldozer.py',
        family='frict',
        args=[],
        edits=[
            NO_QT,
            (r"^O\.saveTmp\(\)\nqt\.Controller\(\)\nqt\.View\(\)\nr = qt\.Renderer\(\)\nr\.lightPos = Vector3\(0, 0, 50\)\n"
             r"O\.stopAtIter = 2000\nO\.run\(\)$", 'O.saveTmp()\n_dc_probe.run(2000)', 1),
        ],
        observe="_obs['meanX'] = " + mean_of('b.state.pos[0]') + "\n_obs['meanZ'] = " + mean_of('b.state.pos[2]') +
        "\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        shortened='as shipped: 2000 steps',
    ),
    dict(
        name='packs (packings, clumps, a helix, a bunker, a BoxFactory, FrictPhys)',
        short='packs',
        script='packs/packs.py',
        family='frict',
        args=[],
        files=['packs/LSMGenGeo.geo', 'packs/cone.mesh', 'packs/foo.spheres'],
        edits=[(r"^O\.run\(1, True\)\ntry:\n\tfrom yade import qt\n\tqt\.Controller\(\)\n\tqt\.View\(\)\nexcept ImportError:\n\tpass$",
                '_dc_probe.run(3000)', 1)],
        observe="_obs['n'] = len(_spheres())\n_obs['inserted'] = factory.numParticles\n_obs['meanZ'] = " +
        mean_of('b.state.pos[2]') + "\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        shortened='3000 steps',
    ),
    dict(
        name='clumps/clump-hopper-test (clumps and spheres through a vibrated bunker, ViscElMat)',
        short='clumphopper',
        script='clumps/clump-hopper-test.py',
        family='viscel',
        args=[],
        edits=[
            (r"^from yade import pack, export, qt, geom$", 'from yade import pack, export, geom', 1),
            (r"^from yade import qt\nqt\.View\(\)\nO\.saveTmp\(\)\n\n#O\.run\(50001\)$", 'O.saveTmp()\n_dc_probe.run(30000)', 1),
        ],
        observe="_obs['generated'] = numSphereGen\n_obs['deleted'] = domLim.nDeleted\n_obs['meanZ'] = " +
        mean_of('b.state.pos[2]') + "\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        # tc = 1 ms, en = 0.3 (the script's materials): demcontact's spring at
        # the same t_c is 0.518 of YADE's
        stiffness=('viscel', 0.3),
        shortened='30000 steps (five of the seven fillings)',
    ),
    dict(
        name='clumps/clump-hopper-viscoelastic (clumps and spheres out of a hopper, ViscElMat)',
        short='clumphopperve',
        script='clumps/clump-hopper-viscoelastic.py',
        family='viscel',
        args=[],
        edits=[
            (r"^from yade import pack, export, qt$", 'from yade import pack, export', 1),
            (r"^from yade import qt\nqt\.View\(\)\nO\.saveTmp\(\)$", 'O.saveTmp()\n_dc_probe.run(10000)', 1),
        ],
        observe="_obs['below'] = sum(1 for b in _spheres() if b.state.pos[2] < zb)\n_obs['meanZ'] = " +
        mean_of('b.state.pos[2]') + "\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        # tc = 1 ms, en = 0.3 (the script's materials): demcontact's spring at
        # the same t_c is 0.518 of YADE's
        stiffness=('viscel', 0.3),
        shortened='10000 steps (the script: run from the GUI)',
    ),
    dict(
        name='triax-tutorial/script-session1 (isotropic compaction, TriaxialStressController, '
        'GlobalStiffnessTimeStepper, FrictPhys)',
        short='triax',
        script='triax-tutorial/script-session1.py',
        family='frict',
        # the two functors swapped, and the time-step check's impact speed
        # set to this scene's (its impacts reach 0.013 m/s, warned once): the
        # stepper's O.dt is stable for impacts up to 0.01 m/s (docs/yade.md,
        # Errors); with the default 10 m/s the run stops (triaxstop below)
        swap=[(r'Ip2_FrictMat_FrictMat_FrictPhys\(\)', 'Ip2_FrictMat_FrictMat_DemContactPhys(maxImpactSpeed=0.01)', 1),
              (r'Law2_ScGeom_FrictPhys_CundallStrack\(\)', 'Law2_ScGeom_DemContactPhys_DemContact()', 1)],
        args=[],
        scatter='seed',
        edits=[
            (r"sp\.makeCloud\(mn, mx, -1, 0\.3333, num_spheres, False, 0\.95, seed=1\)",
             'sp.makeCloud(mn, mx, -1, 0.3333, num_spheres, False, 0.95, seed=_dc_probe.seed(1))', 1),
            (r"^if nRead == 0:\n\tyade\.qt\.Controller\(\), yade\.qt\.View\(\)\n", '', 1),
            (r"^triax\.goal1 = triax\.goal2 = triax\.goal3 = -10000$",
             'triax.goal1 = triax.goal2 = triax.goal3 = -10000\n_dc_probe.run(6000)', 1),
        ],
        observe="_obs['meanStress'] = triax.meanStress\n_obs['porosity'] = triax.porosity\n"
        "_obs['unbalanced'] = unbalancedForce()\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        shortened='6000 steps of the confining phase (the tutorial: until unbalanced force < 0.01)',
    ),
    dict(
        name='triax-tutorial/script-session1 as swapped (isotropic compaction, TriaxialStressController, '
        'GlobalStiffnessTimeStepper, FrictPhys)',
        short='triaxstop',
        script='triax-tutorial/script-session1.py',
        family='frict',
        # the two functors swapped, nothing else: GlobalStiffnessTimeStepper,
        # active from the start, takes a step longer than a contact of the
        # first impacts lasts (a Hertz contact's tangent stiffness is about 0
        # at first touch), which the time-step check refuses at the default
        # maxImpactSpeed = 10 m/s: the run must stop, naming maxImpactSpeed
        refuse='maxImpactSpeed',
        args=[],
        scatter='seed',
        edits=[
            (r"sp\.makeCloud\(mn, mx, -1, 0\.3333, num_spheres, False, 0\.95, seed=1\)",
             'sp.makeCloud(mn, mx, -1, 0.3333, num_spheres, False, 0.95, seed=_dc_probe.seed(1))', 1),
            (r"^if nRead == 0:\n\tyade\.qt\.Controller\(\), yade\.qt\.View\(\)\n", '', 1),
            (r"^triax\.goal1 = triax\.goal2 = triax\.goal3 = -10000$",
             'triax.goal1 = triax.goal2 = triax.goal3 = -10000\n_dc_probe.run(6000)', 1),
        ],
        observe="_obs['meanStress'] = triax.meanStress\n_obs['porosity'] = triax.porosity\n"
        "_obs['unbalanced'] = unbalancedForce()\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        shortened='6000 steps of the confining phase (the tutorial: until unbalanced force < 0.01)',
    ),
    dict(
        name='clumps/triax-basic-with-clumps (TriaxialCompressionEngine on clumps, GlobalStiffnessTimeStepper, FrictPhys)',
        short='triaxclumps',
        script='clumps/triax-basic-with-clumps.py',
        family='frict',
        args=[],
        scatter='seed',
        edits=[
            (r"^import random$", 'import random\nrandom.seed(_dc_probe.seed(1))', 1),
            (r"^d = 8$", 'd = 5', 1),
            (r"^from yade import qt\nqt\.Controller\(\)\nqt\.View\(\)\n", '', 1),
            (r"\Z", '\n_dc_probe.run(4000)\n', 1),
        ],
        observe="_obs['meanStress'] = triax.meanStress\n_obs['porosity'] = triax.porosity\n"
        "_obs['unbalanced'] = unbalancedForce()\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        shortened='4000 steps; 5 x 5 x 5 clumps (8 x 8 x 8)',
        control=('builtin', "YADE's Hertz-Mindlin under this script's GlobalStiffnessTimeStepper is no control: it "
                 "took O.dt = 68 s from the first step and the packing flew apart (porosity 1)"),
        # Hertz (demcontact's default) with the script's E against its linear
        # spring kn = E r (nu = 0.4)
        stiffness=('hertz-linear', 0.4),
        # GlobalStiffnessTimeStepper, which reads the contacts' tangent
        # stiffnesses kn, ks, raises O.dt from the first contacts (made at
        # O.dt = 1e-8 s; a Hertz contact's tangent stiffness is about 0 at
        # first touch) far above their stable step, as it does with YADE's
        # own Hertz-Mindlin (68 s; hence the script's own law as the
        # control): the time-step check on every step stops the run, naming
        # O.dt and the limit
        refuse=r'O\.dt = .* is too large .* the limit is',
        known={'refused': "no interaction of the demcontact law lives at the larger step, so neither time-step check "
               "(the Ip2's when an interaction is made, the Law2's on every step) has a contact to refuse: the "
               "stepper sets O.dt = 57 s after the first step (YADE's own Hertz-Mindlin: 68 s), with 0 in-loop "
               "errors and no contact at any sample from iteration 400 on (porosity 1), the time-step behaviour of "
               "YADE's own Hertz law on this script"},
    ),
    dict(
        name='PeriodicBoundaries/periodic-simple-shear (PeriTriaxController, then shear, FrictPhys)',
        short='perishear',
        script='PeriodicBoundaries/periodic-simple-shear.py',
        family='frict',
        args=[],
        scatter='seed',
        edits=[
            (r"^from yade import pack, qt$", 'from yade import pack', 1),
            (r"num = sp\.makeCloud\(\(0, 0, 0\), \(\.1, \.1, \.1\), radius, \.2, 500, periodic=True\)",
             'num = sp.makeCloud((0, 0, 0), (.1, .1, .1), radius, .2, 500, periodic=True, seed=_dc_probe.seed(1))', 1),
            (r"\Z", '\n_dc_probe.run(12000)\n', 1),
        ],
        observe="_obs['phase'] = phase\n_s = getStress()\n_obs['sxx'] = _s[0, 0]\n_obs['syy'] = _s[1, 1]\n"
        "_obs['sxy'] = _s[0, 1]\n_obs['kineticEnergy'] = " + KINETIC,
        checks=[],
        shortened='12000 steps: the compression to its goal, then shear (the script pauses there for the GUI)',
    ),
]
