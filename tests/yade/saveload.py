# O.save / O.load of a scene using the demcontact classes, in the middle of a
# collision (run by tests/yade_saveload.rs):
#   demcontact-yade -n -x tests/yade/saveload.py results.json [integration]
# Attributes of the Ip2 and the interaction's DemContactPhys (pair constants,
# contact history) must survive XML and binary archives, and the collision
# continued after loading must end exactly as the uninterrupted one.
import json, sys
integration = sys.argv[2] if len(sys.argv) > 2 else 'point'
from yade import *
from yade import utils

def build():
    O.reset()
    O.materials.append(DemContactMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500, en=0.4, label='beads'))
    a = O.bodies.append(utils.sphere((0, 0, 0), 5e-3))
    b = O.bodies.append(utils.sphere((9.02e-3, 0, 0), 4e-3))
    O.bodies[a].state.vel = (0.5, 0.05, 0)   # oblique: the tangential history is not zero
    O.bodies[b].state.vel = (-0.5, 0, 0)
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom()],
                        # per-pair values as MatchMakers (saved as plain fields): the pair's e and
                        # friction angle as the material's (0.4, 0.46)
                        [Ip2_FrictMat_FrictMat_DemContactPhys(law='tsuji', separation='force',
                                                              en=MatchMaker(matches=((0, 0, 0.4),), algo='min'),
                                                              frictAngle=MatchMaker(matches=((0, 0, 0.46),)),
                                                              tangential='mindlin', tangentialDamping=0.1, tangentialIncrement='drift_mean',
                                                              integration=integration)],
                        [Law2_ScGeom_DemContactPhys_DemContact(label='dclaw')]),
        NewtonIntegrator(gravity=(0, 0, 0), damping=0.0),
    ]
    O.dt = 1e-6

def phys_state():
    I = O.interactions[0, 1]
    d = I.phys.dict()
    return {k: (list(v) if hasattr(v, '__len__') and not isinstance(v, str) else v) for k, v in d.items()}

def ip2_state():
    # a MatchMaker attribute as its own attributes
    d = O.engines[2].physDispatcher.functors[0].dict()
    plain = lambda m: {'matches': [list(v) for v in m.matches], 'algo': m.algo, 'val': str(m.val)}
    return {k: (plain(v) if isinstance(v, MatchMaker) else v) for k, v in d.items()}

def finish():
    O.run(4000, True)
    return [list(O.bodies[i].state.vel) for i in (0, 1)] + [list(O.bodies[i].state.angVel) for i in (0, 1)]

out = {}
build()
O.run(500, True)            # in contact, engaged
before = phys_state()
ip2 = ip2_state()
out['before'] = before
out['ip2'] = ip2
out['material'] = dict(O.materials[0].dict(), cls=O.materials[0].__class__.__name__)
O.save('scene.xml')
O.save('scene.yade.gz')
out['reference'] = finish()
for f in ['scene.xml', 'scene.yade.gz']:
    O.load(f)
    r = {'phys': phys_state(), 'ip2': ip2_state(),
         'ip2_class': O.engines[2].physDispatcher.functors[0].__class__.__name__,
         'law_class': O.engines[2].lawDispatcher.functors[0].__class__.__name__,
         'phys_class': O.interactions[0, 1].phys.__class__.__name__,
         'material': dict(O.materials[0].dict(), cls=O.materials[0].__class__.__name__)}
    r['end'] = finish()
    out[f] = r
out['nErrors'] = Law2_ScGeom_DemContactPhys_DemContact.nErrors
json.dump(out, open(sys.argv[1], 'w'), indent=1)
print('saveload.py done')
