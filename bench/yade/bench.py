# Speed of the demcontact law in YADE against YADE's built-in Hertz-Mindlin
# (Law2_ScGeom_MindlinPhys_Mindlin), on the settled phase of ~10,000 spheres
# in a facet box, same -j, in one YADE session:
#
#   demcontact-yade -n -j 2 -x bench/yade/bench.py [n] [settle_steps] [block] [blocks] [out.json] [state]
#
# 1. Spheres (radii 4-6 mm) on a loose grid settle under gravity with the
#    demcontact law (tsuji, force separation, en 0.5) for settle_steps; the
#    state is saved to `state` (reused when it exists: the settling of 10k
#    spheres takes ~15 min on a loaded 2-core machine).
# 2. Two scenes are loaded from that state, one per law (interactions
#    dropped, the law's Ip2/Law2 and a fresh collider installed, 200 warm-up
#    steps to rebuild the contact network). Then blocks of `block` steps
#    alternate between the two scenes (order swapped every block), timed by
#    wall clock and by YADE's own per-engine timing (O.timingEnabled).
#    Medians and minima over blocks are robust to other jobs on the machine;
#    NewtonIntegrator does the same work in both scenes and shows the noise.
#
# BENCH_LAWS="a,b" compares two other laws: 'demcontact', 'mindlin',
# 'demcontact_step_average' (integration='step_average'). BENCH_COUNT=law:
# instead of 2., one scene of that law, warmed up, then `block` steps with
# callgrind's counters zeroed just before them (bench/yade/count.sh runs this
# under valgrind --tool=callgrind; the counts of the dump are those steps).
import json, math, os, sys, time
from yade import *
from yade import utils, geom
import random as _random

n = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
settle_steps = int(sys.argv[2]) if len(sys.argv) > 2 else 20000
block = int(sys.argv[3]) if len(sys.argv) > 3 else 50
blocks = int(sys.argv[4]) if len(sys.argv) > 4 else 20
out_file = sys.argv[5] if len(sys.argv) > 5 else 'bench-yade.json'
state = sys.argv[6] if len(sys.argv) > 6 else 'bench-yade-settled-%d.yade.gz' % n
warmup = 200
rng = _random.Random(15485863)

def laws(name):
    if name.startswith('demcontact'):
        integration = 'step_average' if name == 'demcontact_step_average' else 'point'
        return (Ip2_FrictMat_FrictMat_DemContactPhys(law='tsuji', separation='force', en=0.5, tangential='mindlin',
                                                     integration=integration),
                Law2_ScGeom_DemContactPhys_DemContact())
    return (Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5, es=0.5), Law2_ScGeom_MindlinPhys_Mindlin())

def engines(name):
    ip2, law2 = laws(name)
    return [ForceResetter(),
            InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()], label='collider'),
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()], [ip2], [law2], label='loop'),
            NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.0, label='newton')]

def build_and_settle():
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
    O.save(state)



if not os.path.exists(state):
    build_and_settle()
else:
    print('reusing the settled state', state)

if os.environ.get('BENCH_COUNT'):
    name = os.environ['BENCH_COUNT']
    O.load(state)
    O.interactions.clear()
    O.engines = engines(name)
    O.run(warmup, True)
    contacts = sum(1 for i in O.interactions if i.isReal)
    import subprocess
    subprocess.call(['callgrind_control', '-z', str(os.getpid())], stdout=subprocess.DEVNULL)
    O.run(block, True)
    subprocess.call(['callgrind_control', '-d', str(os.getpid())], stdout=subprocess.DEVNULL)
    print('COUNTED %s %d steps %d contacts' % (name, block, contacts))
    sys.exit(0)
LAWS = os.environ.get('BENCH_LAWS', 'demcontact,mindlin').split(',')

# ---- 2. two scenes, alternating blocks ------------------------------------
scenes = {}
for name in LAWS:
    sid = O.addScene()
    O.switchToScene(sid)
    O.load(state)
    O.interactions.clear()
    O.engines = engines(name)
    O.run(warmup, True)
    scenes[name] = sid
    print('%s scene %d: %d bodies, %d contacts after %d warm-up steps'
          % (name, sid, len(O.bodies), sum(1 for i in O.interactions if i.isReal), warmup))
O.timingEnabled = True
runs = []
for k in range(blocks):
    for name in (LAWS if k % 2 == 0 else LAWS[::-1]):
        O.switchToScene(scenes[name])
        for e in O.engines: e.execTime, e.execCount = 0, 0
        t0 = time.time()
        O.run(block, True)
        wall = time.time() - t0
        runs.append(dict(law=name, block=k, ms_per_step=1e3 * wall / block,
                         engine_us_per_step={e.__class__.__name__: e.execTime / 1e3 / block for e in O.engines}))
O.timingEnabled = False

def median(xs):
    xs = sorted(xs)
    m = len(xs) // 2
    return xs[m] if len(xs) % 2 else 0.5 * (xs[m - 1] + xs[m])

summary = dict(n=n, block=block, blocks=blocks, threads=O.numThreads, laws={})
for name in LAWS:
    O.switchToScene(scenes[name])
    rs = [r for r in runs if r['law'] == name]
    eng = {e: dict(median=median([r['engine_us_per_step'][e] for r in rs]),
                   min=min(r['engine_us_per_step'][e] for r in rs)) for e in rs[0]['engine_us_per_step']}
    contacts = sum(1 for i in O.interactions if i.isReal)
    summary['laws'][name] = dict(ms_per_step_median=median([r['ms_per_step'] for r in rs]),
                                 ms_per_step_min=min(r['ms_per_step'] for r in rs), contacts=contacts,
                                 potential_interactions=len(O.interactions), engines_us_per_step=eng)
d, m = summary['laws'][LAWS[0]], summary['laws'][LAWS[1]]
summary['ratio_median'] = d['ms_per_step_median'] / m['ms_per_step_median']
summary['ratio_min'] = d['ms_per_step_min'] / m['ms_per_step_min']
il = lambda x, k: x['engines_us_per_step']['InteractionLoop'][k]
summary['ratio_interaction_loop_median'] = il(d, 'median') / il(m, 'median')
summary['ratio_interaction_loop_min'] = il(d, 'min') / il(m, 'min')
summary['runs'] = runs
json.dump(summary, open(out_file, 'w'), indent=1)
for name in LAWS:
    x = summary['laws'][name]
    print('%-10s %.2f ms/step median (min %.2f), %d contacts; engines median us/step: %s'
          % (name, x['ms_per_step_median'], x['ms_per_step_min'], x['contacts'],
             ', '.join('%s %.0f' % (e, v['median']) for e, v in x['engines_us_per_step'].items())))
print('ratio %s/%s, whole step: median %.3f, min %.3f; InteractionLoop: median %.3f, min %.3f (-j %d)'
      % (LAWS[0], LAWS[1], summary['ratio_median'], summary['ratio_min'], summary['ratio_interaction_loop_median'],
         summary['ratio_interaction_loop_min'], O.numThreads))
