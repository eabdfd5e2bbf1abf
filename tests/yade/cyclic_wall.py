# The ratchet scene (a contact under cyclic load) in YADE (run by tests/yade_loaded.rs):
#   demcontact-yade -n -x tests/yade/cyclic_wall.py cases.json results.json
# One sphere on a fixed wall (the plane z = 0), pushed towards it by
# F(t) = P (1 + amplitude sin(omega t)), no gravity, NewtonIntegrator damping
# 0. It starts at rest at the static overlap under P. The core's prediction
# is demcontact::scene::cyclic_load_on_wall at the same dt and start.
#
# cases.json: a list of dicts, one run each (all required; SI units):
#   law, separation, en, kn (law 'linear' only)  Ip2 attributes
#   radius, density, young, poisson             bead and wall material
#   meanLoad P [N], amplitude [-], omega [rad/s], dt [s]
#   staticOverlap [m] (start), stepsPerCycle, cycles
# results.json: per case the largest overlap of each load cycle (the overlap
# after each step, as the core measures it) and checks of the load timing.
#
# Engine order: the load must act in the step it is computed for, with the
# time of that step (scene.time = n dt during step n; YADE advances it after
# the last engine). The ForceEngine adds its force after ForceResetter (which
# would wipe it) and before NewtonIntegrator (which consumes it); the
# PyRunner setting the ForceEngine's force must run before the ForceEngine
# (after it, every step would get the previous step's load: the impulse check
# below then fails by 1 P at step 0), with initRun=True (a PeriodicEngine
# skips iteration 0 otherwise: the first call would come at iteration 1).
# A second PyRunner after NewtonIntegrator records the new position and
# checks the step's impulse: m (v_{n+1/2} - v_{n-1/2}) / dt must equal
# P(t_n) + F_n (the law's force of this step).
import json, math, sys
from yade import *
from yade import utils

cases = json.load(open(sys.argv[1]))


def param(c, k, ok, what):
    if k not in c:
        raise ValueError('cyclic_wall.py: case parameter %r is missing (%s)' % (k, what))
    v = c[k]
    if not ok(v):
        raise ValueError('cyclic_wall.py: case parameter %s = %r: must be %s' % (k, v, what))
    return v


pos = lambda v: isinstance(v, (int, float)) and math.isfinite(v) and v > 0
count = lambda v: isinstance(v, int) and v > 0
out = []
for c in cases:
    O.reset()
    law = param(c, 'law', lambda v: v in ('linear', 'hertz', 'tsuji'), "'linear', 'hertz' or 'tsuji'")
    sep = param(c, 'separation', lambda v: v in ('force', 'overlap'), "'force' or 'overlap'")
    en = param(c, 'en', lambda v: pos(v) and v <= 1, 'in (0, 1]')
    R = param(c, 'radius', pos, 'a radius > 0 [m]')
    rho = param(c, 'density', pos, '> 0 [kg/m^3]')
    E = param(c, 'young', pos, '> 0 [Pa]')
    nu = param(c, 'poisson', lambda v: isinstance(v, float) and -1 < v < 0.5, 'in (-1, 0.5)')
    P = param(c, 'meanLoad', pos, '> 0 [N]')
    amp = param(c, 'amplitude', lambda v: isinstance(v, (int, float)) and 0 <= v < 1, 'in [0, 1)')
    omega = param(c, 'omega', pos, '> 0 [rad/s]')
    dt = param(c, 'dt', pos, '> 0 [s]')
    ds = param(c, 'staticOverlap', lambda v: pos(v) and v < R, 'in (0, radius) [m]')
    S = param(c, 'stepsPerCycle', count, 'an integer > 0')
    cycles = param(c, 'cycles', count, 'an integer > 0')
    kw = dict(law=law, separation=sep, en=en, tangential='none')
    if law == 'linear':
        kw['kn'] = param(c, 'kn', pos, "> 0 [N/m] for law 'linear'")

    mat = O.materials.append(FrictMat(young=E, poisson=nu, frictionAngle=0.0, density=rho))
    wall = O.bodies.append(utils.wall((0, 0, 0), axis=2, sense=1, material=mat))
    bead = O.bodies.append(utils.sphere((0, 0, R - ds), R, material=mat))
    m = O.bodies[bead].state.mass
    st = O.bodies[bead].state
    law2 = Law2_ScGeom_DemContactPhys_DemContact()
    load_engine = ForceEngine(ids=[bead])
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
        InteractionLoop([Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_DemContactPhys(**kw)], [law2]),
        PyRunner(iterPeriod=1, initRun=True, command='set_load()'),
        load_engine,
        NewtonIntegrator(gravity=(0, 0, 0), damping=0.0),
        PyRunner(iterPeriod=1, initRun=True, command='record()'),
    ]
    O.dt = dt
    run = dict(maxima=[], peak=-math.inf, loadCalls=[], loadIters=0, recordIters=0, impulseError=0.0,
               minFn=math.inf, maxFn=-math.inf, released=0, separated=0, v=0.0, pair=None, load=0.0)

    def set_load():
        # the load of this step, at this step's time; the bead pushed down (-z)
        # (the core's Load::Sinusoid: mean + amplitude sin(omega t), with
        # mean = -P and amplitude = -amp P, evaluated the same way)
        run['load'] = -P + (-amp * P) * math.sin(omega * O.time)
        load_engine.force = (0, 0, run['load'])
        if len(run['loadCalls']) < 3:
            run['loadCalls'].append([O.iter, O.time])
        if O.iter != run['loadIters']:
            raise RuntimeError('cyclic_wall.py: load set at iteration %d, expected %d' % (O.iter, run['loadIters']))
        run['loadIters'] += 1

    def record():
        if O.iter != run['recordIters']:
            raise RuntimeError('cyclic_wall.py: record at iteration %d, expected %d' % (O.iter, run['recordIters']))
        run['recordIters'] += 1
        fn = 0.0
        if O.interactions.has(wall, bead) and O.interactions[wall, bead].isReal:
            p = O.interactions[wall, bead].phys
            fn = p.fn
            run['released'] += (p.flags & 4) != 0
            if run['pair'] is None:
                run['pair'] = dict(effectiveMass=p.effectiveMass, effectiveRadius=p.effectiveRadius,
                                   effectiveYoung=p.effectiveYoung, effectiveShear=p.effectiveShear)
        else:
            run['separated'] += 1
        if sep == 'force' or fn != 0.0:
            run['minFn'] = min(run['minFn'], fn)
        run['maxFn'] = max(run['maxFn'], fn)
        # the step's impulse against the forces meant for it (fn acts on the
        # bead along +z, the wall's normal; applied only while engaged)
        applied = m * (st.vel[2] - run['v']) / dt
        run['impulseError'] = max(run['impulseError'], abs(applied - (run['load'] + fn)) / P)
        run['v'] = st.vel[2]
        # overlap after the step, as the core measures it: r - (z - 0)
        run['peak'] = max(run['peak'], R - st.pos[2])
        if (O.iter + 1) % S == 0:
            run['maxima'].append(run['peak'])
            run['peak'] = -math.inf

    O.run(S * cycles, True)
    out.append(dict(case=c, maxima=run['maxima'], mass=m, pair=run['pair'], steps=O.iter,
                    loadCalls=run['loadCalls'], impulseError=run['impulseError'], minFn=run['minFn'],
                    maxFn=run['maxFn'], releasedSteps=run['released'], separatedSteps=run['separated'],
                    nErrors=Law2_ScGeom_DemContactPhys_DemContact.nErrors))

json.dump(out, open(sys.argv[2], 'w'), indent=1)
print('cyclic_wall.py: %d cases done' % len(out))
