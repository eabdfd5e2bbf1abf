# The time-step report of Ip2_FrictMat_FrictMat_DemContactPhys (run by
# tests/yade_step_report.rs):
#
#   demcontact-yade -n -x tests/yade/step_report.py cases.json results.json
#
# cases.json: a list of dicts: law, separation, en, integration,
# referenceSpeed (optional), stepReport (optional: the Ip2 attribute), dt.
# Two pairs of spheres of the same two materials (0: r = 5 mm, 2500 kg/m^3;
# 1: r = 4 mm, 7800 kg/m^3), each pair touching at the start: the report
# must come once per pair of materials. Before each case "CASE k" is
# printed (flushed, as the plugin flushes its lines), so that the test can
# tell the cases' lines apart.
import json, sys
from yade import *
from yade import utils

cases = json.load(open(sys.argv[1]))
out = []
for k, c in enumerate(cases):
    O.reset()
    print('CASE %d' % k, flush=True)
    E, nu = 5e6, 0.45
    m1 = O.materials.append(FrictMat(young=E, poisson=nu, frictionAngle=0.4, density=2500.0))
    m2 = O.materials.append(FrictMat(young=E, poisson=nu, frictionAngle=0.4, density=7800.0))
    r1, r2 = 0.005, 0.004
    ids = []
    for y in (0.0, 0.1):
        a = O.bodies.append(utils.sphere((0, y, 0), r1, material=m1))
        b = O.bodies.append(utils.sphere((r1 + r2 - 1e-6, y, 0), r2, material=m2))
        O.bodies[a].state.vel = (0.05, 0, 0)
        O.bodies[b].state.vel = (-0.05, 0, 0)
        ids.append((a, b))
    kw = dict(law=c['law'], separation=c['separation'], en=c['en'], tangential='mindlin')
    for key in ('integration', 'referenceSpeed', 'stepReport'):
        if key in c: kw[key] = c[key]
    ip2 = Ip2_FrictMat_FrictMat_DemContactPhys(**kw)
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [ip2], [Law2_ScGeom_DemContactPhys_DemContact()]),
        NewtonIntegrator(gravity=(0, 0, 0), damping=0.0),
    ]
    O.dt = c['dt']
    O.run(3, True)
    a, b = ids[0]
    p = O.interactions[a, b].phys
    out.append(dict(case=c, stepReport=ip2.stepReport, pair=dict(
        effectiveMass=p.effectiveMass, effectiveRadius=p.effectiveRadius, effectiveYoung=p.effectiveYoung,
        effectiveShear=p.effectiveShear, friction=p.friction), real=[O.interactions[i, j].isReal for i, j in ids]))
print('CASE end', flush=True)
json.dump(out, open(sys.argv[2], 'w'), indent=1)
