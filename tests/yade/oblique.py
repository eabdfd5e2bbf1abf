# Oblique impacts of a sphere on a plane in YADE with the demcontact law, for
# tests/yade_oblique.rs (the rebound velocity and spin against the core's
# host-scheme prediction):
#
#   demcontact-yade -n -x tests/yade/oblique.py cases.json results.json
#
# cases.json: a list of dicts, one impact each:
#   kind      'wall' | 'facet' | 'box'   the plane z = 0 (Ig2_Wall_Sphere_ScGeom,
#             Ig2_Facet_Sphere_ScGeom, Ig2_Box_Sphere_ScGeom)
#   young, poisson, density, frictionAngle   the sphere's FrictMat
#   wallYoung  the plane's Young's modulus (same poisson and frictionAngle)
#   radius [m], speed [m/s], theta [rad] from the normal, gap [m], dt [s]
#   law, separation, en, tangential          the Ip2's attributes
# results.json: per case the centre velocity and spin before and after, the
# pair constants of the contact (I.phys), and the geometry of its first step.
# Gravity off and NewtonIntegrator damping 0: the impact is the only force.
import json, math, sys
from yade import *
from yade import utils

cases = json.load(open(sys.argv[1]))
out = []

for c in cases:
    O.reset()
    E, nu, fa = c['young'], c['poisson'], c['frictionAngle']
    sphere_mat = O.materials.append(FrictMat(young=E, poisson=nu, frictionAngle=fa, density=c['density']))
    plane_mat = O.materials.append(FrictMat(young=c['wallYoung'], poisson=nu, frictionAngle=fa, density=c['density']))
    r, kind = c['radius'], c['kind']
    if kind == 'wall':
        a = O.bodies.append(utils.wall((0, 0, 0), axis=2, material=plane_mat))
    elif kind == 'facet':
        L = 20 * r
        a = O.bodies.append(utils.facet([(-L, -L, 0), (2 * L, -L, 0), (-L, 2 * L, 0)], material=plane_mat))
    else:  # a box whose top face is the plane z = 0
        L = 20 * r
        a = O.bodies.append(utils.box((0, 0, -L), (L, L, L), fixed=True, material=plane_mat))
    b = O.bodies.append(utils.sphere((0, 0, r + c['gap']), r, material=sphere_mat))
    s, co = math.sin(c['theta']), math.cos(c['theta'])
    O.bodies[b].state.vel = (c['speed'] * s, 0, -c['speed'] * co)
    ip2 = Ip2_FrictMat_FrictMat_DemContactPhys(law=c['law'], separation=c['separation'], en=c['en'],
                                               tangential=c['tangential'])
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb(), Bo1_Box_Aabb()]),
        InteractionLoop([Ig2_Wall_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [ip2],
                        [Law2_ScGeom_DemContactPhys_DemContact()]),
        NewtonIntegrator(gravity=(0, 0, 0), damping=0.0),
    ]
    O.dt = c['dt']
    st = O.bodies[b].state
    before = dict(vel=list(st.vel), angVel=list(st.angVel))
    steps, contact_steps, first, pair, geom = 0, 0, None, None, None
    while steps < c.get('maxSteps', 1000000):
        O.step()
        steps += 1
        I = O.interactions[a, b] if O.interactions.has(a, b) else None
        if I is not None and I.isReal:
            contact_steps += 1
            if first is None:
                first = steps
                p, g = I.phys, I.geom
                pair = dict(effectiveMass=p.effectiveMass, effectiveRadius=p.effectiveRadius,
                            effectiveYoung=p.effectiveYoung, effectiveShear=p.effectiveShear, friction=p.friction)
                geom = dict(refR1=g.refR1, refR2=g.refR2, penetrationDepth=g.penetrationDepth,
                            contactPoint=list(g.contactPoint), normal=list(g.normal), id1=I.id1, id2=I.id2)
        elif first is not None:
            break
    out.append(dict(case=c, before=before, vel=list(st.vel), angVel=list(st.angVel), mass=st.mass,
                    inertia=list(st.inertia), steps=steps, contact_steps=contact_steps, first_contact_step=first,
                    pair=pair, geom=geom, nErrors=Law2_ScGeom_DemContactPhys_DemContact.nErrors))

json.dump(out, open(sys.argv[2], 'w'), indent=1)
print('oblique.py: %d cases done' % len(out))
