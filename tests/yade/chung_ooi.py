# Chung & Ooi's Tests 1-8 in YADE with the demcontact law, for
# tests/yade_oblique.rs (the rebound against the core's host-scheme
# prediction and the references):
#
#   demcontact-yade -n -x tests/yade/chung_ooi.py cases.json results.json
#
# cases.json: a list of dicts, one impact each:
#   kind      'wall' (a sphere on the Wall z = 0, Ig2_Wall_Sphere_ScGeom) |
#             'box' (on the top face z = 0 of a Box, Ig2_Box_Sphere_ScGeom) |
#             'pair' (two spheres, Ig2_Sphere_Sphere_ScGeom)
#   young, poisson, density, frictionAngle   the spheres' FrictMat
#   wallYoung  the plane's Young's modulus (same poisson and frictionAngle)
#   r1, pos1, vel1, angVel1 (and r2, pos2, vel2, angVel2 of a pair), dt, steps
#   en, referenceSpeed (0: none), maxImpactSpeed   the Ip2's attributes
# results.json: per case the centres' velocities and spins after the run, the
# masses and the pair constants of the contact (I.phys) at its first step.
# Gravity off and NewtonIntegrator damping 0: the impact is the only force.
import json, sys
from yade import *
from yade import utils

cases = json.load(open(sys.argv[1]))
out = []

for c in cases:
    O.reset()
    E, nu, fa = c['young'], c['poisson'], c['frictionAngle']
    mat = O.materials.append(FrictMat(young=E, poisson=nu, frictionAngle=fa, density=c['density']))
    ids = []
    if c['kind'] in ('wall', 'box'):
        plane = O.materials.append(FrictMat(young=c['wallYoung'], poisson=nu, frictionAngle=fa, density=c['density']))
        if c['kind'] == 'wall':
            other = O.bodies.append(utils.wall((0, 0, 0), axis=2, material=plane))
        else:
            L = 20 * c['r1']
            other = O.bodies.append(utils.box((0, 0, -L), (L, L, L), fixed=True, material=plane))
        ids.append(O.bodies.append(utils.sphere(c['pos1'], c['r1'], material=mat)))
    else:
        ids.append(O.bodies.append(utils.sphere(c['pos1'], c['r1'], material=mat)))
        other = O.bodies.append(utils.sphere(c['pos2'], c['r2'], material=mat))
        ids.append(other)
    a, b = (ids[0], ids[1]) if c['kind'] == 'pair' else (other, ids[0])
    for k, i in enumerate(ids):
        O.bodies[i].state.vel = c['vel%d' % (k + 1)]
        O.bodies[i].state.angVel = c['angVel%d' % (k + 1)]
    kw = dict(law='hertz', separation='force', en=c['en'], tangential='mindlin', maxImpactSpeed=c['maxImpactSpeed'])
    if c['referenceSpeed'] > 0:
        kw['referenceSpeed'] = c['referenceSpeed']
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Box_Aabb()]),
        InteractionLoop([Ig2_Wall_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom(), Ig2_Sphere_Sphere_ScGeom()],
                        [Ip2_FrictMat_FrictMat_DemContactPhys(**kw)], [Law2_ScGeom_DemContactPhys_DemContact()]),
        NewtonIntegrator(gravity=(0, 0, 0), damping=0.0),
    ]
    O.dt = c['dt']
    pair, steps = None, 0
    # step by step to the first contact step (its pair), then the rest in one run
    while pair is None and steps < c['steps']:
        O.step()
        steps += 1
        I = O.interactions[a, b] if O.interactions.has(a, b) else None
        if I is not None and I.isReal:
            p = I.phys
            pair = dict(effectiveMass=p.effectiveMass, effectiveRadius=p.effectiveRadius,
                        effectiveYoung=p.effectiveYoung, effectiveShear=p.effectiveShear, friction=p.friction)
    O.run(c['steps'] - steps, True)
    st = [O.bodies[i].state for i in ids]
    out.append(dict(case=c, vel=[list(s.vel) for s in st], angVel=[list(s.angVel) for s in st],
                    mass=[s.mass for s in st], pair=pair, nErrors=Law2_ScGeom_DemContactPhys_DemContact.nErrors))

json.dump(out, open(sys.argv[2], 'w'), indent=1)
print('chung_ooi.py: %d cases done' % len(out))
