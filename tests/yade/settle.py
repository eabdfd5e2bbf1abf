# Dense settling with the demcontact law (run by tests/yade_settle.rs and,
# larger, by bench/yade/settle_bench.py):
#   demcontact-yade -n -j N -x tests/yade/settle.py results.json [n_spheres] [steps] [law] [integration] [seed] [dt_factor]
# Spheres of radii 4-6 mm on a loose grid fall into a walled box (5 facet
# walls of FrictMat) under gravity; NewtonIntegrator damping 0: the contact
# law is the only dissipation. Reports NaN checks, the energy history and the
# settled bed's packing fraction and coordination number. law: 'demcontact'
# (default) or YADE's 'mindlin'; integration: the demcontact Ip2's (default
# 'point'); seed: of the random radii and positions; dt_factor: O.dt in
# units of the P-wave time step (default 0.2).
import json, math, sys
from yade import *
from yade import utils, geom
import random as _random

out_file = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 300
steps = int(sys.argv[3]) if len(sys.argv) > 3 else 20000
law = sys.argv[4] if len(sys.argv) > 4 else 'demcontact'
integration = sys.argv[5] if len(sys.argv) > 5 else 'point'
seed = int(sys.argv[6]) if len(sys.argv) > 6 else 15485863
rng = _random.Random(seed)  # own generator: the scene is the same in every run

mat = O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500))
side = int(math.ceil(n ** (1.0 / 3.0) * 0.7)) + 1
L = side * 0.013
O.bodies.append(geom.facetBox((L / 2, L / 2, 2 * L), (L / 2, L / 2, 2 * L), wallMask=31, material=mat))
k = 0
layer = 0
while k < n:
    for i in range(side):
        for j in range(side):
            if k >= n: break
            r = rng.uniform(4e-3, 6e-3)
            c = (0.0065 + i * 0.013 + rng.uniform(-5e-4, 5e-4), 0.0065 + j * 0.013 + rng.uniform(-5e-4, 5e-4),
                 0.0065 + layer * 0.013)
            O.bodies.append(utils.sphere(c, r, material=mat))
            k += 1
    layer += 1
spheres = [b for b in O.bodies if isinstance(b.shape, Sphere)]

if law == 'demcontact':
    ip2 = Ip2_FrictMat_FrictMat_DemContactPhys(law='tsuji', separation='force', en=0.5, tangential='mindlin',
                                               integration=integration)
    law2 = Law2_ScGeom_DemContactPhys_DemContact()
else:  # YADE's built-in Hertz-Mindlin with its own en calibration
    ip2 = Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5, es=0.5)
    law2 = Law2_ScGeom_MindlinPhys_Mindlin()
g = 9.81
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()], [ip2], [law2]),
    NewtonIntegrator(gravity=(0, 0, -g), damping=0.0),
]
# Hertz contact time at 2 m/s impacts is ~0.6 ms; dt well below it
O.dt = (float(sys.argv[7]) if len(sys.argv) > 7 else 0.2) * utils.PWaveTimeStep()

def energy():
    ke = sum(0.5 * b.state.mass * b.state.vel.squaredNorm() + 0.5 * sum(b.state.inertia[k] * b.state.angVel[k] ** 2 for k in range(3)) for b in spheres)
    pe = sum(b.state.mass * g * b.state.pos[2] for b in spheres)
    return ke, pe

ke0, pe0 = energy()
history = []
chunk = max(1, steps // 20)
nan = False
for s in range(0, steps, chunk):
    O.run(chunk, True)
    ke, pe = energy()
    history.append(dict(iter=O.iter, ke=ke, pe=pe, total=ke + pe))
    if any(math.isnan(x) for b in spheres for x in list(b.state.pos) + list(b.state.vel)):
        nan = True
        break
res = dict(n=len(spheres), steps=O.iter, dt=O.dt, e0=ke0 + pe0, pe0=pe0, history=history, nan=nan,
           interactions=sum(1 for i in O.interactions if i.isReal),
           max_speed=max(b.state.vel.norm() for b in spheres),
           min_z=min(b.state.pos[2] - b.shape.radius for b in spheres),
           max_overlap=max([i.geom.penetrationDepth for i in O.interactions if i.isReal] or [0.0]))
# the settled bed: packing fraction sum(V) / (L^2 H), H = 2 z_cm of the
# spheres' volume (uniform density from the floor at 0 to H), and the
# coordination number 2 (sphere-sphere contacts) / n
volume = sum(4.0 / 3.0 * math.pi * b.shape.radius ** 3 for b in spheres)
zcm = sum(4.0 / 3.0 * math.pi * b.shape.radius ** 3 * b.state.pos[2] for b in spheres) / volume
sphere_ids = set(b.id for b in spheres)
pairs = sum(1 for i in O.interactions if i.isReal and i.id1 in sphere_ids and i.id2 in sphere_ids)
res['packing_fraction'] = volume / (L * L * 2.0 * zcm)
res['coordination'] = 2.0 * pairs / len(spheres)
if law == 'demcontact':
    res['nErrors'] = Law2_ScGeom_DemContactPhys_DemContact.nErrors
    res['attractive'] = sum(1 for i in O.interactions if i.isReal and i.phys.fn < 0)
json.dump(res, open(out_file, 'w'), indent=1)
print('settle.py: %d spheres, %d steps, %d contacts' % (len(spheres), O.iter, res['interactions']))
