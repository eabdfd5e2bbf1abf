# A sweep of bad and extreme values through every path by which a message of
# the core (dc_law_new, dc_law_stable_timestep, dc_pair_*, dc_law_evaluate)
# reaches a YADE user: Python exceptions of the classes and errors counted
# inside the interaction loop (run by tests/yade_errors.rs, which counts the
# messages that name no parameter or show internals such as "t = NaN"):
#   demcontact-yade -n -x tests/yade/sweep.py results.json
import json, math, sys
from yade import *
from yade import utils

IP2 = Ip2_FrictMat_FrictMat_DemContactPhys
LAW2 = Law2_ScGeom_DemContactPhys_DemContact
out = []
nan, inf = float('nan'), float('inf')
BAD = [nan, inf, -inf, 0.0, -1.0, 1e-320, 1e-300, 1e300]

def attempt(case, fn):
    try:
        fn()
        out.append({'case': case, 'raised': None})
    except Exception as e:
        out.append({'case': case, 'raised': type(e).__name__, 'message': str(e)})

laws = [('linear', dict(kn=1e4)), ('hertz', dict(referenceSpeed=1.0)), ('tsuji', {}), ('viscoelastic', dict(referenceSpeed=1.0))]
# en, with every law and criterion (the calibration's NO_SOLUTION among them)
for law, extra in laws:
    for sep in ('force', 'overlap'):
        for en in BAD + [1e-100, 1e-30, 1e-10, 1e-3, 1 - 1e-16, 1 + 1e-15, 1.5]:
            attempt('en %s %s %r' % (law, sep, en), lambda: IP2(law=law, separation=sep, en=en, **extra))
# the laws' own parameters
for v in BAD + [1e-100, 1e100]:
    for sep in ('force', 'overlap'):
        attempt('kn %s %r' % (sep, v), lambda: IP2(law='linear', separation=sep, en=0.5, kn=v))
        attempt('referenceSpeed %s %r' % (sep, v),
                lambda: IP2(law='hertz', separation=sep, en=0.5, referenceSpeed=v))
    attempt('ks %r' % v, lambda: IP2(tangential='linear', en=0.5, ks=v))
    attempt('tangentialDamping %r' % v, lambda: IP2(en=0.5, tangentialDamping=v))
    attempt('maxImpactSpeed %r' % v, lambda: IP2(en=0.5, maxImpactSpeed=v))
    attempt('DemContactMat.en %r' % v, lambda: DemContactMat(en=v))

# inside the loop: two spheres with extreme speeds, materials, time steps and
# impact speeds for the time-step check; every error is counted (nErrors)
def scene(case, speed=1.0, young=5e6, dt=1e-6, vmax=10.0, law='tsuji', extra={}):
    O.reset()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(law=law, en=0.5, maxImpactSpeed=vmax, **extra)],
                                 [LAW2()]),
                 NewtonIntegrator(gravity=(0, 0, 0), damping=0)]
    m = O.materials.append(FrictMat(young=young, poisson=0.45, frictionAngle=0.46, density=2500))
    a = O.bodies.append(utils.sphere((0, 0, 0), 5e-3, material=m))
    b = O.bodies.append(utils.sphere((9.99e-3, 0, 0), 5e-3, material=m))
    O.bodies[b].state.vel = (-speed, 0, 0)
    before = LAW2.nErrors
    O.dt = dt
    try:
        O.run(3, True)
    except Exception as e:
        out.append({'case': case, 'raised': type(e).__name__, 'message': str(e)})
        return
    if LAW2.nErrors > before:
        out.append({'case': case, 'raised': 'in loop', 'message': LAW2.lastError})
    else:
        out.append({'case': case, 'raised': None})

for law, extra in laws:
    for v in [1e300, 1e150, 1e-300, nan, inf]:
        scene('speed %s %r' % (law, v), speed=v, law=law, extra=extra)
    for dt in [1e-3, 1e-300]:
        scene('dt %s %r' % (law, dt), dt=dt, law=law, extra=extra)
    for vmax in [1e-300, 1e-100, 1e300]:
        scene('maxImpactSpeed %s %r' % (law, vmax), vmax=vmax, law=law, extra=extra)
    for young in [1e-300, 1e300, -5e6]:
        scene('young %s %r' % (law, young), young=young, law=law, extra=extra)
json.dump(out, open(sys.argv[1], 'w'), indent=1)
print('sweep.py done:', len(out), 'cases')
