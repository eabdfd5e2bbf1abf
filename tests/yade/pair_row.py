# A pair row of the core's table that no dc_law_config carries, set on the
# Ip2 from Python, reaches the law and the pair (run by tests/yade_table.rs):
#   demcontact-yade -n -x tests/yade/pair_row.py results.json NAME VALUE ...
# Two spheres pressed together at rest: after one step, the interaction's
# pair constants and the spring part Fn of its normal force, with and
# without the attributes.
import json, sys
from yade import *
from yade import utils

names = sys.argv[2::2]
values = [float(v) for v in sys.argv[3::2]]


def pressed(kw):
    O.reset()
    O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500))
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_DemContactPhys(**kw)],
                                 [Law2_ScGeom_DemContactPhys_DemContact()]),
                 NewtonIntegrator(gravity=(0, 0, 0), damping=0.0)]
    O.bodies.append(utils.sphere((0, 0, 0), 5e-3))
    O.bodies.append(utils.sphere((9.9e-3, 0, 0), 5e-3))
    O.dt = 1e-7
    O.run(1, True)
    p = O.interactions[0, 1].phys
    return {'effectiveYoung': p.effectiveYoung, 'effectiveShear': p.effectiveShear, 'Fn': p.Fn,
            'overlap': O.interactions[0, 1].geom.penetrationDepth}


json.dump({'mixed': pressed({}), 'given': pressed(dict(zip(names, values)))}, open(sys.argv[1], 'w'), indent=1)
print('pair_row.py done')
