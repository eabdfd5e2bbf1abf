# The interaction loop in real YADE (run by tests/yade_loop.rs):
#   demcontact-yade -n -x tests/yade/loop.py results.json
# - an error that leaves a contact without its force stops the run and is
#   raised in Python (test/mindlin.py's Poisson's ratio 0.6, a too-large
#   O.dt, a moving body without mass), and the run goes on once corrected;
# - a periodic cell: a contact across the boundary of a sheared cell, step by
#   step against YADE's own Law2_ScGeom_FrictPhys_CundallStrack with the same
#   linear springs;
# - fixed walls of density 0 (the triax tutorial's material);
# - kn, ks: the contact's tangent stiffnesses, against YADE's own
#   Law2_ScGeom_MindlinPhys_Mindlin at the same overlap;
# - Wall, Facet, Box: a sphere on the far side is not in contact; overlaps of
#   at least R* are counted (deepOverlaps) and warned once per run.
import json, math, sys
from yade import *
from yade import utils

IP2, LAW2 = Ip2_FrictMat_FrictMat_DemContactPhys, Law2_ScGeom_DemContactPhys_DemContact
out = {}


def run_caught(n):
    """O.run(n, True); the exception it raises, if any."""
    try:
        O.run(n, True)
        return {'raised': None, 'iter': O.iter}
    except Exception as e:
        return {'raised': type(e).__name__, 'message': str(e), 'iter': O.iter}


def marker(text):
    sys.stderr.flush()
    print('loop.py:', text, file=sys.stderr, flush=True)


# ---- test/mindlin.py with demcontact's functors: a sphere pushed (gravity
# along x) onto a fixed one, the material (Poisson's ratio 0.6) appended
# after the engines, so that the Ip2 meets it inside the loop
def mindlin_scene(poisson, dt_factor=0.2):
    O.reset()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [IP2()], [LAW2()]),
                 NewtonIntegrator(damping=0.0, gravity=(10, 0, 0))]
    mat = FrictMat(young=600.0e6, poisson=poisson, density=2.60e3, frictionAngle=math.radians(26), label='Friction')
    O.materials.append(mat)
    O.bodies.append(utils.sphere([0, 0, 0], 1, fixed=False, material='Friction'))
    O.bodies.append(utils.sphere([2, 0, 0], 1, fixed=True, material='Friction'))
    O.dt = dt_factor * utils.PWaveTimeStep()
    return mat


mat = mindlin_scene(0.6)
errors_before = LAW2.nErrors
r = run_caught(100)
r['force'] = list(O.forces.f(0))
r['interaction'] = O.interactions.has(0, 1) and O.interactions[0, 1].isReal
r['newErrors'] = LAW2.nErrors - errors_before
out['mindlin_poisson'] = r
# corrected (the example's intent: a valid Poisson's ratio), the same scene
# goes on: the interaction is made again, with its force
mat.poisson = 0.3
r = run_caught(99)
r['force'] = list(O.forces.f(0))
r['fn'] = O.interactions[0, 1].phys.fn if O.interactions.has(0, 1) else None
out['mindlin_poisson_corrected'] = r

# ---- a too-large time step (the stable step of this pair at 10 m/s impacts
# is about 0.1 of the P-wave step)
mindlin_scene(0.3, dt_factor=5.0)
marker('dt begin')
r = run_caught(100)
marker('dt end')
r['force'] = list(O.forces.f(0))
out['dt_too_large'] = r
O.dt = 0.2 * utils.PWaveTimeStep()
r = run_caught(50)
r['force'] = list(O.forces.f(0))
out['dt_corrected'] = r

# ---- O.dt raised after the interaction was made (as a time stepper does):
# checked on every step, not only when the interaction is made
mindlin_scene(0.3, dt_factor=0.2)
r = run_caught(20)
out['dt_raised_before'] = r
O.dt = 5.0 * utils.PWaveTimeStep()
r = run_caught(10)
r['force'] = list(O.forces.f(0))
r['interaction'] = O.interactions.has(0, 1) and O.interactions[0, 1].isReal
out['dt_raised'] = r
O.dt = 0.2 * utils.PWaveTimeStep()
r = run_caught(10)
r['force'] = list(O.forces.f(0))
out['dt_raised_corrected'] = r


# clumps/triax-basic-with-clumps.py's time stepping: GlobalStiffnessTimeStepper
# from the start, spheres made touching, O.dt = 1e-8 s at the first step
# (YADE's default), after which the stepper reads the near-zero tangent
# stiffness of a Hertz contact at first touch
def stepper_pair(law):
    O.reset()
    O.materials.append(FrictMat(young=6e6, poisson=.4, frictionAngle=math.radians(5), density=2600))
    if law == 'demcontact':
        ip2, law2 = IP2(), LAW2()
    else:
        ip2, law2 = Ip2_FrictMat_FrictMat_MindlinPhys(), Law2_ScGeom_MindlinPhys_Mindlin()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [ip2], [law2]),
                 GlobalStiffnessTimeStepper(timestepSafetyCoefficient=0.6), NewtonIntegrator(damping=.4)]
    O.bodies.append(utils.sphere((0, 0, 0), 0.15))
    O.bodies.append(utils.sphere((0.2999, 0, 0), 0.15))
    O.dt = 1e-8
    dt0 = O.dt
    r = run_caught(20)
    r.update(dt0=dt0, dt=O.dt, distance=(O.bodies[1].state.pos - O.bodies[0].state.pos).norm())
    return r


out['dt_stepper'] = stepper_pair('demcontact')
out['dt_stepper_control'] = stepper_pair('control')

# ---- a run nobody waited for: the error is raised by O.wait()
mindlin_scene(0.6)
O.run(100)
try:
    O.wait()
    out['no_wait'] = {'raised': None, 'iter': O.iter}
except Exception as e:
    out['no_wait'] = {'raised': type(e).__name__, 'message': str(e), 'iter': O.iter}
# and O.step()
mindlin_scene(0.6)
try:
    O.step()
    out['step'] = {'raised': None, 'iter': O.iter}
except Exception as e:
    out['step'] = {'raised': type(e).__name__, 'message': str(e), 'iter': O.iter}


# ---- a moving body without mass (density 0, not fixed)
def massless(fixed):
    O.reset()
    O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500, label='grain'))
    O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=0, label='wall'))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [IP2(en=0.5)], [LAW2()]),
                 NewtonIntegrator(damping=0.0, gravity=(0, 0, -9.81))]
    O.bodies.append(utils.box((0, 0, -0.01), (0.05, 0.05, 0.01), fixed=fixed, material='wall'))
    O.bodies.append(utils.sphere((0, 0, 0.00499), 5e-3, material='grain'))
    O.dt = 1e-6
    r = run_caught(10)
    r['force'] = list(O.forces.f(1))
    return r


out['massless_moving'] = massless(False)

# ---- the triax tutorial's walls: fixed boxes of a density-0 material, made
# before the engines (the Ip2 checks O.materials when it is constructed).
# A sphere settles on the floor: m* of its contact is its own mass, and the
# floor carries its weight.
O.reset()
O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500, label='grain'))
O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0, density=0, label='walls'))
walls = utils.aabbWalls([(-0.03, -0.03, 0), (0.03, 0.03, 0.06)], thickness=0.002, material='walls')
wall_ids = O.bodies.append(walls)
try:
    ip2 = IP2(en=0.3)
    out['density0_ip2'] = {'raised': None}
except Exception as e:
    ip2 = None
    out['density0_ip2'] = {'raised': type(e).__name__, 'message': str(e)}
if ip2 is not None:
    sid = O.bodies.append(utils.sphere((0, 0, 0.005), 5e-3, material='grain'))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [ip2], [LAW2()]),
                 NewtonIntegrator(damping=0.0, gravity=(0, 0, -9.81))]
    O.dt = 1e-5
    r = run_caught(20000)
    floor = [i for i in O.interactions.withBody(sid) if i.isReal]
    r['contacts'] = len(floor)
    if floor:
        r['effectiveMass'] = floor[0].phys.effectiveMass
    r['sphereMass'] = O.bodies[sid].state.mass
    r['floorForce'] = list(O.forces.f(min(i.id1 for i in floor))) if floor else None
    r['sphereVel'] = list(O.bodies[sid].state.vel)
    r['wallMass'] = O.bodies[wall_ids[0]].state.mass
    out['density0_fixed'] = r


# ---- a contact across the boundary of a periodic cell under simple shear:
# demcontact's linear springs (kn = E R, ks = nu E R, en = 1: FrictPhys's
# stiffnesses of Ip2_FrictMat_FrictMat_FrictPhys for two equal spheres) against
# YADE's own Law2_ScGeom_FrictPhys_CundallStrack, recorded every step
def periodic_pair(law):
    E, R, nu = 1e8, 5e-3, 0.3
    O.reset()
    O.materials.append(FrictMat(young=E, poisson=nu, density=2600, frictionAngle=0.5))
    O.periodic = True
    O.cell.setBox(.1, .1, .1)
    O.cell.velGrad = Matrix3(0, 2, 0, 0, 0, 0, 0, 0, 0)
    a = O.bodies.append(utils.sphere((0.05, 0.097, 0.05), R))
    # its image in the next period (+0.1 in y) overlaps a
    b = O.bodies.append(utils.sphere((0.053, 0.097 + 0.0093 - 0.1, 0.05), R))
    if law == 'demcontact':
        ip2 = IP2(law='linear', kn=E * R, en=1.0, tangential='linear', ks=nu * E * R)
        law2 = LAW2()
    else:
        ip2, law2 = Ip2_FrictMat_FrictMat_FrictPhys(), Law2_ScGeom_FrictPhys_CundallStrack()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom(avoidGranularRatcheting=False)], [ip2], [law2]),
                 NewtonIntegrator(damping=0)]
    O.dt = 1e-6
    rec = []
    for k in range(400):
        r = run_caught(1)
        if r['raised']:
            rec.append(r)
            break
        i = O.interactions[a, b] if O.interactions.has(a, b) else None
        if i is None or not i.isReal:
            break
        rec.append({'normalForce': list(i.phys.normalForce), 'shearForce': list(i.phys.shearForce),
                    'cellDist': list(i.cellDist), 'torque1': list(O.forces.t(a)), 'torque2': list(O.forces.t(b)),
                    'pos2': list(O.bodies[b].state.pos), 'vel2': list(O.bodies[b].state.vel),
                    'angVel2': list(O.bodies[b].state.angVel)})
    return rec


out['periodic_demcontact'] = periodic_pair('demcontact')
out['periodic_control'] = periodic_pair('control')


# ---- kn, ks: two spheres pressed together (one fixed, a constant force on
# the other), at the same overlap for demcontact and YADE's Mindlin law
def pressed_pair(law, separation='force'):
    O.reset()
    O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500))
    if law == 'demcontact':
        ip2, law2 = IP2(en=0.5, separation=separation), LAW2()
    else:
        ip2, law2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5, es=0.5), Law2_ScGeom_MindlinPhys_Mindlin()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [ip2], [law2]),
                 NewtonIntegrator(damping=0.0, gravity=(0, 0, 0))]
    a = O.bodies.append(utils.sphere((0, 0, 0), 5e-3, fixed=True))
    b = O.bodies.append(utils.sphere((9.9e-3, 0, 0), 6e-3))
    O.bodies[b].state.blockedDOFs = 'yzXYZ'  # moves along the line of centres only
    O.dt = 1e-6
    O.run(1, True)
    i = O.interactions[a, b]
    g = i.geom
    return {'kn': i.phys.kn, 'ks': i.phys.ks, 'overlap': g.penetrationDepth}


out['stiffness_demcontact'] = pressed_pair('demcontact')
out['stiffness_control'] = pressed_pair('control')


# ---- walls: a sphere at rest on the far side of a Wall (sense = 1: acts on
# +z only), behind a Facet and beside a Box, at 1.5 R from the surface: no
# interaction and it stays at rest (as with YADE's own law); a sphere within
# R behind a two-sided Wall (sense = 0) is pushed away on its own side
def wall_scene(kind, z, law='demcontact', sense=0):
    O.reset()
    O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500))
    if law == 'demcontact':
        ip2, law2 = IP2(en=0.5), LAW2()
    else:
        ip2, law2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5, es=0.5), Law2_ScGeom_MindlinPhys_Mindlin()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb(),
                                                         Bo1_Box_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(),
                                  Ig2_Box_Sphere_ScGeom()], [ip2], [law2]),
                 NewtonIntegrator(damping=0.0, gravity=(0, 0, 0))]
    if kind == 'wall':
        O.bodies.append(utils.wall(0, axis=2, sense=sense))
    elif kind == 'facet':
        O.bodies.append(utils.facet([(-0.1, -0.1, 0), (0.1, -0.1, 0), (0, 0.1, 0)]))
    else:  # a box below z = 0
        O.bodies.append(utils.box((0, 0, -0.01), (0.05, 0.05, 0.01), fixed=True))
    s = O.bodies.append(utils.sphere((0, 0, z), 5e-3))
    O.dt = 1e-6
    deep_before = LAW2.deepOverlaps
    marker('walls %s %s %g begin' % (kind, law, z))
    r = run_caught(200)
    marker('walls %s %s %g end' % (kind, law, z))
    r['vel'] = list(O.bodies[s].state.vel)
    r['interactions'] = len([i for i in O.interactions if i.isReal])
    r['deepOverlaps'] = LAW2.deepOverlaps - deep_before
    r['deepOverlapWorst'] = LAW2.deepOverlapWorst
    return r


R = 5e-3
for law in ('demcontact', 'control'):
    out['far_wall_' + law] = wall_scene('wall', -1.5 * R, law, sense=1)
    out['far_facet_' + law] = wall_scene('facet', -1.5 * R, law)
    out['far_box_' + law] = wall_scene('box', -0.02 - 1.5 * R, law)
    out['near_back_wall_' + law] = wall_scene('wall', -0.8 * R, law, sense=0)
    out['near_back_facet_' + law] = wall_scene('facet', -0.8 * R, law)
# a sphere whose centre is 1 mm inside a Box: overlap R + 1 mm >= R* = R
out['deep_box'] = wall_scene('box', -1e-3)
# a sphere within R on the back of a one-sided Wall (sense = 1): YADE's
# geometry gives it the overlap R - |z| and the normal +z (the wall's side),
# so that its own law pushes it through to +z; demcontact follows that
# geometry
for law in ('demcontact', 'control'):
    out['back_one_sided_wall_' + law] = wall_scene('wall', -0.4 * R, law, sense=1)


# two spheres overlapping by more than R* (R* = R/2 for equal spheres)
def deep_pair():
    O.reset()
    O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(en=0.5, maxImpactSpeed=1.0)], [LAW2()]),
                 NewtonIntegrator(damping=0.0, gravity=(0, 0, 0))]
    O.bodies.append(utils.sphere((0, 0, 0), R))
    O.bodies.append(utils.sphere((2 * R - 0.6 * R, 0, 0), R))  # overlap 0.6 R = 1.2 R*
    O.dt = 1e-7
    before = LAW2.deepOverlaps
    marker('deep pair begin')
    r = run_caught(5)
    marker('deep pair end')
    r['deepOverlaps'] = LAW2.deepOverlaps - before
    r['deepOverlapWorst'] = LAW2.deepOverlapWorst
    return r


out['deep_pair'] = deep_pair()



# ---- contact counts: a head-on collision with the force criterion (e =
# 0.3): after the force is released the contact is kept with no force while
# the spheres still overlap, and is gone (not real) from the step whose
# geometry has a negative overlap on (the law asks YADE to erase it)
def release():
    O.reset()
    O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(en=0.3)], [LAW2()]),
                 NewtonIntegrator(damping=0.0, gravity=(0, 0, 0))]
    a = O.bodies.append(utils.sphere((0, 0, 0), R))
    b = O.bodies.append(utils.sphere((2 * R + 1e-6, 0, 0), R))
    O.bodies[b].state.vel = (-1, 0, 0)
    O.dt = 1e-6
    rec = []
    for k in range(6000):
        O.run(1, True)
        real = O.interactions.has(a, b) and O.interactions[a, b].isReal
        i = O.interactions[a, b] if real else None
        # (the overlap the law saw in this step, and its force)
        rec.append([real, i.geom.penetrationDepth if real else None, i.phys.fn if real else None])
        if k > 10 and not real:
            break
    return rec


out['release'] = release()


# ViscElMat (tc = 1 ms, en = 0.3): with the overlap criterion demcontact's
# spring is YADE's own (Law2_ScGeom_ViscElPhys_Basic: Pournin et al. 2001),
# with the force criterion softer (same tc with an earlier end)
def viscel_kn(law, separation='force'):
    O.reset()
    O.materials.append(ViscElMat(density=2400, frictionAngle=0.6, tc=1e-3, en=0.3, et=0.3))
    if law == 'demcontact':
        ip2, law2 = IP2(separation=separation), LAW2()
    else:
        ip2, law2 = Ip2_ViscElMat_ViscElMat_ViscElPhys(), Law2_ScGeom_ViscElPhys_Basic()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [ip2], [law2]),
                 NewtonIntegrator(damping=0.0, gravity=(0, 0, 0))]
    a = O.bodies.append(utils.sphere((0, 0, 0), 0.2))
    b = O.bodies.append(utils.sphere((0.3999, 0, 0), 0.2))
    O.dt = 2e-4
    O.run(1, True)
    return O.interactions[a, b].phys.kn


out['viscel_kn'] = {'force': viscel_kn('demcontact'), 'overlap': viscel_kn('demcontact', 'overlap'),
                    'control': viscel_kn('control')}


# ---- a given friction is never ignored: tangential='none' beside materials
# with frictionAngle > 0 stops the run naming what to change; frictionAngle 0
# runs frictionless
def frictionless_pair(angle):
    O.reset()
    O.materials.append(FrictMat(young=1e7, poisson=0.3, density=2600, frictionAngle=angle))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(tangential='none', en=0.5)], [LAW2()]),
                 NewtonIntegrator(damping=0.0, gravity=(0, 0, 0))]
    a = O.bodies.append(utils.sphere((0, 0, 0), 0.01))
    b = O.bodies.append(utils.sphere((0.0199, 0, 0), 0.01))
    O.bodies[a].state.vel = (0.1, 0.05, 0)
    O.dt = 0.1 * utils.PWaveTimeStep()
    return run_caught(10)


out['tangential_none_friction'] = frictionless_pair(0.5)
out['tangential_none_frictionless'] = frictionless_pair(0.0)

json.dump(out, open(sys.argv[1], 'w'), indent=1)
print('loop.py done')
