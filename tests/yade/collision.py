# Head-on collisions in YADE with the demcontact law (or a YADE built-in law
# for comparison). Run by tests/yade_collision.rs and docs/yade_table.py:
#
#   demcontact-yade -n -x tests/yade/collision.py cases.json results.json
#
# cases.json: a list of dicts, one collision each:
#   kind      'spheres' | 'fixedsphere' | 'wall' | 'facet'
#   model     'demcontact' | 'viscel' | 'mindlin'   (default 'demcontact')
#   law, separation, en, kn, referenceSpeed, integration (demcontact Ip2 attributes)
#   enMatch, frictMatch: [[id1, id2, value], ...]   (the Ip2's en, frictAngle as MatchMakers)
#   tc, vEn, et: both materials ViscElMat(tc, en=vEn, et) (YADE's contact-time parameterisation)
#   young, poisson, density1, density2, r1, r2      (material, radii [m])
#   speed     relative impact speed [m/s]; gap: initial surface gap [m]; dt [s]
# results.json: per case the achieved restitution and force statistics.
# NewtonIntegrator damping is 0 and gravity off: the collision is the only force.
import json, math, sys
from yade import *
from yade import utils

cases = json.load(open(sys.argv[1]))
out = []

for c in cases:
    O.reset()
    model = c.get('model', 'demcontact')
    E, nu, fa = c.get('young', 5e6), c.get('poisson', 0.45), c.get('frictionAngle', 0.46)
    r1, r2 = c['r1'], c.get('r2', c['r1'])
    rho1, rho2 = c.get('density1', 2500.0), c.get('density2', c.get('density1', 2500.0))
    kind = c.get('kind', 'spheres')
    if model == 'viscel':
        mk = lambda rho: ViscElMat(young=E, poisson=nu, frictionAngle=fa, density=rho, en=c['en'], et=1.0)
    elif 'tc' in c:  # YADE's ViscElMat parameterisation (tc, en, et) with the demcontact law
        mk = lambda rho: ViscElMat(young=E, poisson=nu, frictionAngle=fa, density=rho, tc=c['tc'], en=c['vEn'],
                                   et=c.get('et', float('nan')))
    else:
        mk = lambda rho: FrictMat(young=E, poisson=nu, frictionAngle=fa, density=rho)
    # per-material restitution (DemContactMat): 'matEn1' / 'matEn2'
    mk_en = lambda rho, en: DemContactMat(young=E, poisson=nu, frictionAngle=fa, density=rho, en=en)
    m1 = O.materials.append(mk_en(rho1, c['matEn1']) if 'matEn1' in c else mk(rho1))
    m2 = O.materials.append(mk_en(rho2, c['matEn2']) if 'matEn2' in c else mk(rho2))
    speed, gap = c['speed'], c['gap']
    if kind == 'spheres':
        # body 1 moves +x, body 2 -x; the relative speed is `speed`
        a = O.bodies.append(utils.sphere((0, 0, 0), r1, material=m1))
        b = O.bodies.append(utils.sphere((r1 + r2 + gap, 0, 0), r2, material=m2))
        O.bodies[a].state.vel = (0.5 * speed, 0, 0)
        O.bodies[b].state.vel = (-0.5 * speed, 0, 0)
    elif kind == 'fixedsphere':  # body 1 is a sphere YADE does not move (fixed=True)
        a = O.bodies.append(utils.sphere((0, 0, 0), r1, material=m1, fixed=True))
        b = O.bodies.append(utils.sphere((r1 + r2 + gap, 0, 0), r2, material=m2))
        O.bodies[b].state.vel = (-speed, 0, 0)
    elif kind == 'wall':
        a = O.bodies.append(utils.wall((0, 0, 0), axis=0, material=m1))
        b = O.bodies.append(utils.sphere((r2 + gap, 0, 0), r2, material=m2))
        O.bodies[b].state.vel = (-speed, 0, 0)
    else:  # facet in the plane x = 0, large compared to the sphere
        L = 20 * r2
        a = O.bodies.append(utils.facet([(0, -L, -L), (0, 2 * L, -L), (0, -L, 2 * L)], material=m1))
        b = O.bodies.append(utils.sphere((r2 + gap, 0, 0), r2, material=m2))
        O.bodies[b].state.vel = (-speed, 0, 0)
    if model == 'demcontact':
        kw = dict(law=c['law'], separation=c['separation'], en=c['en'], tangential=c.get('tangential', 'mindlin'))
        if 'tc' in c:  # as a ViscElMat script: the materials' tc and et imply the linear law and spring
            del kw['law'], kw['tangential']
        if 'kn' in c: kw['kn'] = c['kn']
        if 'referenceSpeed' in c: kw['referenceSpeed'] = c['referenceSpeed']
        if 'integration' in c: kw['integration'] = c['integration']
        # per-pair values by material id (ids 0 and 1: body 1's and body 2's)
        if 'enMatch' in c: kw['en'] = MatchMaker(matches=[tuple(m) for m in c['enMatch']])
        if 'frictMatch' in c: kw['frictAngle'] = MatchMaker(matches=[tuple(m) for m in c['frictMatch']])
        ip2, law2 = Ip2_FrictMat_FrictMat_DemContactPhys(**kw), Law2_ScGeom_DemContactPhys_DemContact()
    elif model == 'viscel':
        ip2, law2 = Ip2_ViscElMat_ViscElMat_ViscElPhys(), Law2_ScGeom_ViscElPhys_Basic()
    else:
        ip2, law2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=c['en']), Law2_ScGeom_MindlinPhys_Mindlin()
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
                        [ip2], [law2]),
        NewtonIntegrator(gravity=(0, 0, 0), damping=0.0),
    ]
    O.dt = c['dt']
    vrel = lambda: O.bodies[b].state.vel[0] - O.bodies[a].state.vel[0]
    v_before = vrel()
    steps, contact_steps, force_steps, first, last = 0, 0, 0, None, None
    min_fn, max_fn, pair = 0.0, 0.0, None
    max_steps = c.get('maxSteps', 2000000)
    while steps < max_steps:
        O.step()
        steps += 1
        I = O.interactions[a, b] if O.interactions.has(a, b) else None
        if I is not None and I.isReal:
            contact_steps += 1
            if first is None: first = steps
            last = steps
            # force on body 2 along the normal (from 1 to 2): repulsive > 0
            fn = O.forces.f(b)[0]
            if fn != 0.0: force_steps += 1
            min_fn, max_fn = min(min_fn, fn), max(max_fn, fn)
            if model == 'demcontact' and pair is None:
                p = I.phys
                pair = dict(effectiveMass=p.effectiveMass, effectiveRadius=p.effectiveRadius,
                            effectiveYoung=p.effectiveYoung, effectiveShear=p.effectiveShear, friction=p.friction,
                            tangensOfFrictionAngle=p.tangensOfFrictionAngle, en=p.en, tc=p.tc, et=p.et)
        elif first is not None and vrel() > 0:
            break
    v_after = vrel()
    res = dict(case=c, e=-v_after / v_before, v_before=v_before, v_after=v_after, steps=steps,
               contact_steps=contact_steps, force_steps=force_steps, first_contact_step=first, last_contact_step=last,
               min_force=min_fn, max_force=max_fn, pair=pair,
               mass1=O.bodies[a].state.mass, mass2=O.bodies[b].state.mass,
               x1=O.bodies[a].state.pos[0], x2=O.bodies[b].state.pos[0])
    if model == 'demcontact':
        res['nErrors'] = Law2_ScGeom_DemContactPhys_DemContact.nErrors
        d = ip2.normalisedDamping  # NaN when en is a MatchMaker (one per pair): null in JSON
        res['normalisedDamping'] = d if d == d else None
    out.append(res)

json.dump(out, open(sys.argv[2], 'w'), indent=1)
print('collision.py: %d cases done' % len(out))
