# Speed of the demcontact law in YADE against YADE's built-in Hertz-Mindlin
# (Law2_ScGeom_MindlinPhys_Mindlin), on the settled phase of ~10,000 spheres
# in a facet box. Alternating runs in one YADE session, same -j:
#
#   demcontact-yade -n -j 2 -x bench/yade/bench.py [n] [settle_steps] [timed_steps] [repeats] [out.json]
#
# 1. Spheres (radii 4-6 mm) on a loose grid settle under gravity with the
#    demcontact law (tsuji, force separation, en 0.5); the state is saved.
# 2. For each run: load that state, drop all interactions, install the law
#    under test with a fresh collider, run `warmup` steps (the contact network
#    is rebuilt), then time `timed_steps` steps; per-engine times from YADE's
#    own timing (O.timingEnabled). Runs alternate demcontact / Mindlin.
import json, math, sys, time
from yade import *
from yade import utils, geom, timing
import random as _random

n = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
settle_steps = int(sys.argv[2]) if len(sys.argv) > 2 else 20000
timed = int(sys.argv[3]) if len(sys.argv) > 3 else 1000
repeats = int(sys.argv[4]) if len(sys.argv) > 4 else 3
out_file = sys.argv[5] if len(sys.argv) > 5 else 'bench-yade.json'
warmup = 200
rng = _random.Random(15485863)

def laws(name):
    if name == 'demcontact':
        return (Ip2_FrictMat_FrictMat_DemContactPhys(law='tsuji', separation='force', en=0.5, tangential='mindlin'),
                Law2_ScGeom_DemContactPhys_DemContact())
    return (Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5, es=0.5), Law2_ScGeom_MindlinPhys_Mindlin())

def engines(name):
    ip2, law2 = laws(name)
    return [ForceResetter(),
            InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()], label='collider'),
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()], [ip2], [law2], label='loop'),
            NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.0, label='newton')]

# ---- 1. build and settle --------------------------------------------------
mat = O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500))
side = 25                                  # 25 x 25 columns: L = 0.325 m
L = side * 0.013
layers = int(math.ceil(n / float(side * side)))
O.bodies.append(geom.facetBox((L / 2, L / 2, layers * 0.013), (L / 2, L / 2, layers * 0.013), wallMask=31, material=mat))
k = 0
for layer in range(layers):
    for i in range(side):
        for j in range(side):
            if k < n:
                O.bodies.append(utils.sphere((0.0065 + i * 0.013 + rng.uniform(-5e-4, 5e-4),
                                              0.0065 + j * 0.013 + rng.uniform(-5e-4, 5e-4),
                                              0.0065 + layer * 0.013), rng.uniform(4e-3, 6e-3), material=mat))
                k += 1
O.engines = engines('demcontact')
O.dt = 0.2 * utils.PWaveTimeStep()
t0 = time.time()
O.run(settle_steps, True)
settle_wall = time.time() - t0
spheres = [b for b in O.bodies if isinstance(b.shape, Sphere)]
ke = sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in spheres)
print('settled %d spheres in %d steps (%.1f s wall), kinetic energy %.3g J, %d contacts'
      % (len(spheres), settle_steps, settle_wall, ke, sum(1 for i in O.interactions if i.isReal)))
O.save('/tmp/demcontact-yade-bench-settled.yade.gz')

# ---- 2. alternating timed runs -------------------------------------------
runs = []
for r in range(repeats):
    for name in (['demcontact', 'mindlin'] if r % 2 == 0 else ['mindlin', 'demcontact']):
        O.load('/tmp/demcontact-yade-bench-settled.yade.gz')
        O.interactions.clear()
        O.engines = engines(name)
        O.run(warmup, True)
        O.timingEnabled = True
        for e in O.engines: e.execTime, e.execCount = 0, 0
        t0 = time.time()
        O.run(timed, True)
        wall = time.time() - t0
        O.timingEnabled = False
        per_engine = {e.__class__.__name__: e.execTime / 1e3 / timed for e in O.engines}  # us per step
        contacts = sum(1 for i in O.interactions if i.isReal)
        rec = dict(law=name, repeat=r, wall_per_step_ms=1e3 * wall / timed, contacts=contacts,
                   engine_us_per_step=per_engine,
                   loop_ns_per_contact=1e3 * per_engine['InteractionLoop'] / max(contacts, 1))
        runs.append(rec)
        print('%-10s run %d: %.3f ms/step, %d contacts, InteractionLoop %.0f ns/contact, engines (us/step) %s'
              % (name, r, rec['wall_per_step_ms'], contacts, rec['loop_ns_per_contact'],
                 ', '.join('%s %.0f' % kv for kv in per_engine.items())))

def mean(xs): return sum(xs) / len(xs)
dc = [x['wall_per_step_ms'] for x in runs if x['law'] == 'demcontact']
mi = [x['wall_per_step_ms'] for x in runs if x['law'] == 'mindlin']
dcl = [x['engine_us_per_step']['InteractionLoop'] for x in runs if x['law'] == 'demcontact']
mil = [x['engine_us_per_step']['InteractionLoop'] for x in runs if x['law'] == 'mindlin']
summary = dict(n=len(spheres), dt=O.dt, timed_steps=timed, repeats=repeats, threads=O.numThreads,
               demcontact_ms_per_step=mean(dc), mindlin_ms_per_step=mean(mi), ratio=mean(dc) / mean(mi),
               ratio_interaction_loop=mean(dcl) / mean(mil), runs=runs)
json.dump(summary, open(out_file, 'w'), indent=1)
print('demcontact %.3f ms/step, Mindlin %.3f ms/step: ratio %.3f (InteractionLoop alone %.3f), -j %d'
      % (mean(dc), mean(mi), summary['ratio'], summary['ratio_interaction_loop'], O.numThreads))
