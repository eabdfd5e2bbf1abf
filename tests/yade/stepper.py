# YADE's GlobalStiffnessTimeStepper on a settling bed (run by tests/yade_loop.rs):
#   demcontact-yade -n -x tests/yade/stepper.py results.json law
# law: 'demcontact' (tsuji, force criterion, en 0.5, Mindlin tangential
# spring) or 'control' (YADE's Ip2_FrictMat_FrictMat_MindlinPhys +
# Law2_ScGeom_MindlinPhys_Mindlin: the same Hertz and Mindlin springs). 125
# spheres fall into a box of fixed walls of a density-0 material (the triax
# tutorial's walls) under gravity and settle at O.dt = 0.2 of the P-wave
# step; then the stepper (the triax tutorial's safety coefficient) sets O.dt
# from the contacts' kn, ks every 10 steps. (Not from the start: at first
# touch a Hertz contact's tangent stiffness is ~0, and the stepper's step
# would exceed the contact time of the first impacts, with either law.)
# Reports O.dt over the run and the bed's contacts.
import json, math, sys
from yade import *
from yade import utils
import random

out_file, law = sys.argv[1], sys.argv[2]
rng = random.Random(15485863)
O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500, label='grain'))
O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0, density=0, label='walls'))
O.bodies.append(utils.aabbWalls([(0, 0, 0), (0.06, 0.06, 0.2)], thickness=0.004, material='walls'))
for k in range(125):
    i, j, l = k % 5, (k // 5) % 5, k // 25
    O.bodies.append(utils.sphere((0.006 + 0.012 * i + rng.uniform(-5e-4, 5e-4),
                                  0.006 + 0.012 * j + rng.uniform(-5e-4, 5e-4), 0.006 + 0.012 * l),
                                 rng.uniform(4.5e-3, 5.5e-3), material='grain'))
if law == 'demcontact':
    # impacts in this bed: below 1.1 m/s (a fall of 6 cm); the time-step check's
    # default 10 m/s would refuse the stepper's step for new contacts
    ip2 = Ip2_FrictMat_FrictMat_DemContactPhys(law='tsuji', separation='force', en=0.5, maxImpactSpeed=1.0)
    law2 = Law2_ScGeom_DemContactPhys_DemContact()
else:
    ip2, law2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5, es=0.5), Law2_ScGeom_MindlinPhys_Mindlin()
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [ip2], [law2]),
             GlobalStiffnessTimeStepper(active=0, label='stepper', timeStepUpdateInterval=10, timestepSafetyCoefficient=0.8,
                                        defaultDt=0.2 * utils.PWaveTimeStep()),
             NewtonIntegrator(damping=0.2, gravity=(0, 0, -9.81))]
O.dt = 0.2 * utils.PWaveTimeStep()
O.run(12000, True)  # settled at the fixed step
settled_dt = O.dt
stepper.active = True
dts = []
for k in range(20):
    O.run(100, True)
    dts.append(O.dt)
real = [i for i in O.interactions if i.isReal]
json.dump({'dt': dts, 'settledDt': settled_dt, 'pwave': utils.PWaveTimeStep(), 'time': O.time, 'contacts': len(real),
           'meanOverlap': sum(i.geom.penetrationDepth for i in real) / max(1, len(real)),
           'kn': [i.phys.kn for i in real], 'unbalanced': utils.unbalancedForce()}, open(out_file, 'w'), indent=1)
print('stepper.py done')
