# A vibrated bed with the demcontact law (run by tests/yade_loaded.rs):
#   demcontact-yade -n -j N -x tests/yade/vibrated_bed.py config.json results.json
# Spheres fall into a square box (4 fixed side walls, a floor wall) under
# gravity and settle with the force criterion; the settled state is kept in
# memory. For each separation criterion of `separations`, the run starts from
# that state (every interaction's physics re-made by the Ip2 with that
# criterion, so both runs start alike) and the floor is driven by
# HarmonicMotionEngine: z_floor = A (cos(omega (t - t0)) - 1), Gamma =
# A omega^2 / g. NewtonIntegrator damping 0. Sampled at fixed phases: the
# mean and largest overlap / R* over all interactions.
#
# config.json (all required; SI units):
#   n, seed, radiusMin, radiusMax, box (inner side), young, poisson, density,
#   frictionAngle, en, dt0 (largest step wanted), settleTime, frequency [Hz],
#   gamma, cycles, samplesPerCycle, separations (list of 'force'/'overlap')
# The step is dt0 shortened so that a cycle is a whole number of steps.
import json, math, sys
from yade import *
from yade import utils
import random as _random

cfg = json.load(open(sys.argv[1]))


def param(k, ok, what):
    if k not in cfg:
        raise ValueError('vibrated_bed.py: config parameter %r is missing (%s)' % (k, what))
    v = cfg[k]
    if not ok(v):
        raise ValueError('vibrated_bed.py: config parameter %s = %r: must be %s' % (k, v, what))
    return v


pos = lambda v: isinstance(v, (int, float)) and math.isfinite(v) and v > 0
count = lambda v: isinstance(v, int) and v > 0
n = param('n', count, 'an integer > 0')
seed = param('seed', count, 'an integer > 0')
rmin = param('radiusMin', pos, '> 0 [m]')
rmax = param('radiusMax', lambda v: pos(v) and v >= rmin, '>= radiusMin [m]')
L = param('box', lambda v: pos(v) and v > 2 * rmax, '> 2 radiusMax [m]')
E = param('young', pos, '> 0 [Pa]')
nu = param('poisson', lambda v: isinstance(v, float) and -1 < v < 0.5, 'in (-1, 0.5)')
rho = param('density', pos, '> 0 [kg/m^3]')
phi = param('frictionAngle', lambda v: isinstance(v, float) and 0 <= v < math.pi / 2, 'in [0, pi/2) [rad]')
en = param('en', lambda v: pos(v) and v <= 1, 'in (0, 1]')
dt0 = param('dt0', pos, '> 0 [s]')
settle = param('settleTime', pos, '> 0 [s]')
freq = param('frequency', pos, '> 0 [Hz]')
gamma = param('gamma', pos, '> 0 [-]')
cycles = param('cycles', count, 'an integer > 0')
spc = param('samplesPerCycle', count, 'an integer > 0')
seps = param('separations', lambda v: isinstance(v, list) and len(v) > 0 and all(s in ('force', 'overlap') for s in v),
             "a non-empty list of 'force' / 'overlap'")

g = 9.81
omega = 2 * math.pi * freq
A = gamma * g / omega ** 2
steps_per_cycle = spc * int(math.ceil(1.0 / freq / dt0 / spc))  # whole steps per sample and per cycle
dt = 1.0 / freq / steps_per_cycle
rng = _random.Random(seed)

mat = O.materials.append(FrictMat(young=E, poisson=nu, frictionAngle=phi, density=rho))
floor = O.bodies.append(utils.wall((0, 0, 0), axis=2, sense=1, material=mat))
sides = [O.bodies.append(utils.wall((0, 0, 0), axis=0, sense=1, material=mat)),
         O.bodies.append(utils.wall((L, 0, 0), axis=0, sense=-1, material=mat)),
         O.bodies.append(utils.wall((0, 0, 0), axis=1, sense=1, material=mat)),
         O.bodies.append(utils.wall((0, L, 0), axis=1, sense=-1, material=mat))]
# a loose grid of spheres with jitter, lowest layer just above the floor
pitch = 2 * rmax * 1.05
per_row = int(L / pitch)
margin = 0.5 * (L - per_row * pitch) + 0.5 * pitch
spheres = []
k = 0
while k < n:
    layer, rest = divmod(k, per_row * per_row)
    i, j = divmod(rest, per_row)
    c = (margin + i * pitch + rng.uniform(-0.02, 0.02) * rmax, margin + j * pitch + rng.uniform(-0.02, 0.02) * rmax,
         rmax * 1.05 + layer * pitch)
    spheres.append(O.bodies.append(utils.sphere(c, rng.uniform(rmin, rmax), material=mat)))
    k += 1

ip2 = Ip2_FrictMat_FrictMat_DemContactPhys(law='tsuji', separation='force', en=en, tangential='mindlin')
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [ip2],
                    [Law2_ScGeom_DemContactPhys_DemContact()]),
    NewtonIntegrator(gravity=(0, 0, -g), damping=0.0),
]
O.dt = dt
O.run(int(math.ceil(settle / dt)), True)
settled_ke = sum(0.5 * O.bodies[b].state.mass * O.bodies[b].state.vel.squaredNorm() for b in spheres)
settled_pe = sum(O.bodies[b].state.mass * g * O.bodies[b].state.pos[2] for b in spheres)
settled_iter = O.iter
O.saveTmp('settled')


def mean_overlap():
    s, m, cnt, attractive, released = 0.0, 0.0, 0, 0, 0
    for I in O.interactions:
        if not I.isReal:
            continue
        x = I.geom.penetrationDepth / I.phys.effectiveRadius
        s += x
        m = max(m, x)
        cnt += 1
        attractive += I.phys.fn < 0
        released += (I.phys.flags & 4) != 0
    return s / max(cnt, 1), m, cnt, attractive, released


runs = {}
for sep in seps:
    O.loadTmp('settled')
    O.dt = dt
    t0 = O.time
    il = O.engines[2]
    il.physDispatcher.functors[0].separation = sep
    # the settled contacts get new physics from the Ip2 (with `sep`) in the
    # next step; the normal law is memoryless, so only the tangential spring
    # starts again from zero (alike in every run)
    for I in O.interactions:
        if I.isReal:
            I.phys = None
    hme = HarmonicMotionEngine(ids=[floor], A=(0, 0, A), f=(0, 0, freq), fi=(0, 0, -omega * t0))
    # after the InteractionLoop: the law of step n sees the floor velocity
    # that moved it to z_n (as the spheres' v_{n-1/2}); NewtonIntegrator then
    # moves the (non-dynamic) floor with the velocity set for step n
    O.engines = O.engines[:3] + [hme] + O.engines[3:]
    samples = []

    def sample():
        mo, mx, cnt, att, rel = mean_overlap()
        samples.append(dict(t=O.time - t0, mean=mo, max=mx, n=cnt, attractive=att, released=rel,
                            floor=O.bodies[floor].state.pos[2]))

    O.engines = O.engines + [PyRunner(iterPeriod=steps_per_cycle // spc, command='sample()')]
    O.run(cycles * steps_per_cycle, True)
    bad = [b for b in spheres if any(math.isnan(x) for x in list(O.bodies[b].state.pos) + list(O.bodies[b].state.vel))]
    # a sphere whose centre left the box (through a side wall or the floor)
    zf = O.bodies[floor].state.pos[2]
    out_of_box = [b for b in spheres if not (0 < O.bodies[b].state.pos[0] < L and 0 < O.bodies[b].state.pos[1] < L
                                             and O.bodies[b].state.pos[2] > zf)]
    runs[sep] = dict(samples=samples, nan=len(bad), escaped=len(out_of_box),
                     maxZ=max(O.bodies[b].state.pos[2] for b in spheres), iterations=O.iter - settled_iter)

json.dump(dict(config=cfg, dt=dt, stepsPerCycle=steps_per_cycle, amplitude=A, omega=omega, settledKE=settled_ke,
               settledPE=settled_pe, n=len(spheres), runs=runs,
               nErrors=Law2_ScGeom_DemContactPhys_DemContact.nErrors),
          open(sys.argv[2], 'w'), indent=1)
print('vibrated_bed.py: %d spheres, %s' % (len(spheres), ', '.join(
    '%s %.4g' % (s, sum(x['mean'] for x in r['samples']) / len(r['samples'])) for s, r in runs.items())))
