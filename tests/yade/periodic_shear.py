# YADE's periodic-simple-shear.py scene (examples/PeriodicBoundaries), run
# headless and shortened (run by tests/yade_loop.rs):
#   demcontact-yade -n -x tests/yade/periodic_shear.py results.json law
# law: 'demcontact' (tsuji, force criterion, en 0.5, Mindlin tangential
# spring) or 'control' (YADE's Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5,
# es=0.5) + Law2_ScGeom_MindlinPhys_Mindlin: the same Hertz and Mindlin
# springs and friction). 300 spheres in a periodic cell are compacted
# isotropically to 10 kPa by the example's PeriTriaxController, then sheared
# by the cell's velocity gradient (L_xy = 1/s) at constant 10 kPa, as the
# example does after its doneHook; the stress tensor (utils.getStress) at the
# end of the compaction and after 5000 steps of shear.
import json, sys, time
from yade import *
from yade import pack, utils

out_file, law = sys.argv[1], sys.argv[2]
O.periodic = True
O.cell.setBox(.1, .1, .1)
O.materials.append(FrictMat(young=1e8, poisson=0.3, density=2600, frictionAngle=0.5))
sp = pack.SpherePack()
radius = 5e-3
sp.makeCloud((0, 0, 0), (.1, .1, .1), radius, .2, 300, periodic=True, seed=1)
O.bodies.append([utils.sphere(s[0], s[1]) for s in sp])
if law == 'demcontact':
    ip2, law2 = Ip2_FrictMat_FrictMat_DemContactPhys(en=0.5), Law2_ScGeom_DemContactPhys_DemContact()
else:
    ip2, law2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5, es=0.5), Law2_ScGeom_MindlinPhys_Mindlin()
phase = [0]


def triaxDone():
    if phase[0] == 0:
        O.cell.velGrad = Matrix3(0, 1, 0, 0, 0, 0, 0, 0, 0)
        triax.stressMask = 7
        triax.goal = [-1e4, -1e4, -1e4]
        phase[0] = 1
        O.pause()


O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=.05 * radius),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [ip2], [law2]),
             PeriTriaxController(dynCell=True, mass=0.2, maxUnbalanced=0.01, relStressTol=0.02,
                                 goal=[-1e4, -1e4, -1e4], stressMask=7, globUpdate=5, maxStrainRate=[1., 1., 1.],
                                 doneHook='triaxDone()', label='triax'),
             NewtonIntegrator(damping=.2)]
O.dt = 0.3 * utils.PWaveTimeStep()
t0 = time.time()
O.run(150000, True)
res = {'compacted': phase[0] == 1, 'compactionIter': O.iter}
res['stressCompacted'] = [list(r) for r in utils.getStress()]
O.run(5000, True)
res['stressSheared'] = [list(r) for r in utils.getStress()]
res['shearStrain'] = O.cell.trsf[0, 1]
res['contacts'] = len([i for i in O.interactions if i.isReal])
res['seconds'] = time.time() - t0
if law == 'demcontact':
    res['nErrors'] = Law2_ScGeom_DemContactPhys_DemContact.nErrors
json.dump(res, open(out_file, 'w'), indent=1)
print('periodic_shear.py done')
