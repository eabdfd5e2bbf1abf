# Bad parameters must raise a Python exception naming the parameter, and
# never crash YADE (run by tests/yade_errors.rs):
#   demcontact-yade -n -x tests/yade/errors.py results.json
import json, math, sys
from yade import *
from yade import utils

IP2 = Ip2_FrictMat_FrictMat_DemContactPhys
out = {}

def run_caught(n):
    """O.run(n, True): an error found inside the loop stops the run and is
    raised when it returns; {'raised': type or None, 'message', 'iter'}."""
    try:
        O.run(n, True)
        return {'raised': None, 'iter': O.iter}
    except Exception as e:
        return {'raised': type(e).__name__, 'message': str(e), 'iter': O.iter}

def attempt(name, fn):
    try:
        fn()
        out[name] = {'raised': None}
    except Exception as e:
        out[name] = {'raised': type(e).__name__, 'message': str(e)}

attempt('law', lambda: IP2(law='foo'))
attempt('separation', lambda: IP2(separation='sometimes'))
attempt('integration', lambda: IP2(integration='midpoint'))
attempt('tangential', lambda: IP2(tangential='sticky'))
attempt('en_zero', lambda: IP2(en=0.0))
attempt('en_above_one', lambda: IP2(en=1.5))
attempt('en_negative', lambda: IP2(en=-0.2))
attempt('en_nan', lambda: IP2(en=float('nan')))
attempt('kn_negative', lambda: IP2(law='linear', kn=-1.0, en=0.5))
attempt('kn_missing', lambda: IP2(law='linear', en=0.5))
attempt('ks_nan', lambda: IP2(tangential='linear', ks=float('nan')))
attempt('positional', lambda: IP2('tsuji'))
# the core's rules and ranges for the law's parameters (tests/yade_errors.rs
# compares with the core's messages; tests/liggghts_errors.rs the same for
# the deck's keywords)
attempt('rule_kn_unused', lambda: IP2(kn=-1.0))
attempt('rule_ks', lambda: IP2(tangential='linear', ks=-1.0))
attempt('rule_reference_speed', lambda: IP2(law='hertz', referenceSpeed=-1.0, en=0.5))
attempt('rule_reference_speed_unused', lambda: IP2(referenceSpeed=float('inf')))
attempt('rule_tangential_damping', lambda: IP2(tangentialDamping=-0.5))
attempt('rule_max_impact_speed_nan', lambda: IP2(maxImpactSpeed=float('nan')))
attempt('unknown_attribute', lambda: IP2(colour='red'))
# FrictMat's name of the friction angle: the Ip2's is frictAngle, said so
attempt('friction_angle_keyword', lambda: IP2(frictionAngle=0.3))
attempt('friction_angle_set', lambda: setattr(IP2(), 'frictionAngle', 0.3))
attempt('friction_angle_get', lambda: IP2().frictionAngle)
# per-pair attributes: a number or a MatchMaker, each value by the core's rule
attempt('en_string', lambda: IP2(en='abc'))
attempt('en_match_bad', lambda: IP2(en=MatchMaker(matches=((0, 1, 0.4), (1, 1, 1.5)))))
attempt('en_match_zero', lambda: IP2(en=MatchMaker(algo='zero')))
attempt('frict_match_bad', lambda: IP2(frictAngle=MatchMaker(matches=((0, 0, -0.3),))))
attempt('kn_match_bad', lambda: IP2(law='linear', kn=MatchMaker(matches=((0, 0, -5.0),)), en=0.5))
attempt('en_match_valid', lambda: IP2(en=MatchMaker(matches=((0, 1, 0.4), (1, 1, 0.5))), frictAngle=0.3))
attempt('tc_negative', lambda: IP2(tc=-1.0))
attempt('tc_nan', lambda: IP2(tc=float('nan')))
attempt('tc_with_tsuji', lambda: IP2(law='tsuji', tc=1e-3))
attempt('tc_with_kn', lambda: IP2(tc=1e-3, kn=1e4, en=0.5))
attempt('et_above_one', lambda: IP2(tc=1e-3, et=1.5))
attempt('et_with_mindlin', lambda: IP2(tc=1e-3, et=0.5, tangential='mindlin'))
attempt('et_with_ks', lambda: IP2(tc=1e-3, et=0.5, ks=100.0))
attempt('tc_valid', lambda: IP2(tc=1e-3, et=0.5, en=0.3))
attempt('valid', lambda: IP2(law='tsuji', separation='force', en=0.5))
attempt('material_en', lambda: DemContactMat(en=1.5))
# setting an attribute later validates too, and leaves the old value on error
ip = IP2(en=0.5)
attempt('set_en', lambda: setattr(ip, 'en', 2.0))
out['en_after_failed_set'] = ip.en
attempt('set_law', lambda: setattr(ip, 'law', 'hooke'))
out['law_after_failed_set'] = ip.law
# materials already in the scene are checked when the Ip2 is made
for name, mat in [('young_negative', dict(young=-5e6)), ('young_nan', dict(young=float('nan'))),
                  ('poisson_too_large', dict(poisson=0.7)), ('density_negative', dict(density=-1.0)),
                  ('friction_negative', dict(frictionAngle=-0.3))]:
    O.reset()
    kw = dict(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500)
    kw.update(mat)
    O.materials.append(FrictMat(**kw))
    attempt('material_' + name, lambda: IP2(en=0.5))
# a ViscElMat's own tc, en, et (YADE's parameterisation) by the core's rules
for name, mat in [('tc_negative', dict(tc=-1e-3, en=0.5)), ('en_above_one', dict(tc=1e-3, en=1.2)),
                  ('et_zero', dict(tc=1e-3, en=0.5, et=0.0))]:
    O.reset()
    O.materials.append(ViscElMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500, **mat))
    attempt('viscel_' + name, lambda: IP2())
# a material added after the engines: the error is found inside the loop,
# where it cannot raise: no force is applied, the run stops after the step
# and O.run raises
O.reset()
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(en=0.5)], [Law2_ScGeom_DemContactPhys_DemContact()]),
             NewtonIntegrator(gravity=(0, 0, 0), damping=0)]
m = O.materials.append(FrictMat(young=-5e6, poisson=0.45, frictionAngle=0.46, density=2500))
a = O.bodies.append(utils.sphere((0, 0, 0), 5e-3, material=m))
b = O.bodies.append(utils.sphere((9.9e-3, 0, 0), 5e-3, material=m))
O.dt = 1e-6
out['in_loop'] = run_caught(10)
out['in_loop'].update({'nErrors': Law2_ScGeom_DemContactPhys_DemContact.nErrors,
                       'lastError': Law2_ScGeom_DemContactPhys_DemContact.lastError,
                       'force': list(O.forces.f(b))})

def two_spheres(**material):
    O.reset()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(en=0.5)], [Law2_ScGeom_DemContactPhys_DemContact()]),
                 NewtonIntegrator(gravity=(0, 0, 0), damping=0)]
    kw = dict(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500)
    kw.update(material)
    m = O.materials.append(FrictMat(**kw))
    a = O.bodies.append(utils.sphere((0, 0, 0), 5e-3, material=m))
    b = O.bodies.append(utils.sphere((9.9e-3, 0, 0), 5e-3, material=m))
    O.dt = 1e-6
    return a, b, run_caught(10)

# a negative friction coefficient (frictionAngle < 0) found inside the loop:
# refused by the core when the Ip2 builds the pair, no force
before = Law2_ScGeom_DemContactPhys_DemContact.nErrors
a, b, run = two_spheres(frictionAngle=-0.3)
out['in_loop_friction'] = run
run.update({'newErrors': Law2_ScGeom_DemContactPhys_DemContact.nErrors - before,
            'lastError': Law2_ScGeom_DemContactPhys_DemContact.lastError,
            'force': list(O.forces.f(b))})
# a pair changed from Python is checked against the interaction's law, and
# the old value kept on error
a, b, _ = two_spheres()
phys = O.interactions[a, b].phys
out['phys_friction_before'] = phys.friction
attempt('phys_friction_negative', lambda: setattr(phys, 'friction', -0.5))
out['phys_friction_after'] = phys.friction
attempt('phys_young_nan', lambda: setattr(phys, 'effectiveYoung', float('nan')))
out['phys_young_after'] = phys.effectiveYoung
attempt('phys_mass_zero', lambda: setattr(phys, 'effectiveMass', 0.0))
attempt('phys_friction_zero', lambda: setattr(phys, 'friction', 0.0))
out['phys_friction_set'] = phys.friction
# the bad-input sweep, YADE: a time step too large for the pair at maxImpactSpeed (and
# one that is no time step) is refused per interaction like LIGGGHTS's check
def dt_case(dt, **ip2):
    O.reset()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(en=0.5, **ip2)],
                                 [Law2_ScGeom_DemContactPhys_DemContact()]),
                 NewtonIntegrator(gravity=(0, 0, 0), damping=0)]
    m = O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500))
    a = O.bodies.append(utils.sphere((0, 0, 0), 5e-3, material=m))
    b = O.bodies.append(utils.sphere((9.9e-3, 0, 0), 5e-3, material=m))
    before = Law2_ScGeom_DemContactPhys_DemContact.nErrors
    O.dt = dt
    r = run_caught(1)
    r.update({'newErrors': Law2_ScGeom_DemContactPhys_DemContact.nErrors - before,
              'lastError': Law2_ScGeom_DemContactPhys_DemContact.lastError,
              'force': list(O.forces.f(b))})
    return r
# YADE's ViscElMat parameterisation: the linear law's stable step from tc
# (tc = 1 ms, en = 0.5, et = 0.5: the limit is about 0.5 tc, the tangential
# spring's); the hourglass example's 0.05 tc passes, 0.6 tc is refused
def viscel_dt_case(dt):
    O.reset()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2()], [Law2_ScGeom_DemContactPhys_DemContact()]),
                 NewtonIntegrator(gravity=(0, 0, 0), damping=0)]
    m = O.materials.append(ViscElMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500, tc=1e-3, en=0.5,
                                     et=0.5))
    a = O.bodies.append(utils.sphere((0, 0, 0), 5e-3, material=m))
    b = O.bodies.append(utils.sphere((9.9e-3, 0, 0), 5e-3, material=m))
    before = Law2_ScGeom_DemContactPhys_DemContact.nErrors
    O.dt = dt
    r = run_caught(1)
    r.update({'newErrors': Law2_ScGeom_DemContactPhys_DemContact.nErrors - before,
              'lastError': Law2_ScGeom_DemContactPhys_DemContact.lastError,
              'force': list(O.forces.f(b))})
    return r
out['viscel_dt_too_large'] = viscel_dt_case(6e-4)
out['viscel_dt_fine'] = viscel_dt_case(5e-5)
out['dt_too_large'] = dt_case(1e-3)
out['dt_fine'] = dt_case(1e-6)
out['dt_slow_impacts'] = dt_case(3e-4, maxImpactSpeed=0.1)
out['dt_tiny_speed'] = dt_case(1e-6, maxImpactSpeed=1e-300)
out['dt_zero'] = dt_case(0.0)
out['dt_nan'] = dt_case(float('nan'))
# O.dt raised above the stable step the interaction kept when it was made,
# after its m* was raised from Python (the step's check against the pair's
# constants now passes): refused against the kept step, in YADE's words
a, b, _ = two_spheres()
phys = O.interactions[a, b].phys
out['kept_mass'] = phys.effectiveMass
phys.effectiveMass = 100 * phys.effectiveMass
before = Law2_ScGeom_DemContactPhys_DemContact.nErrors
O.dt = 3e-4
r = run_caught(1)
r.update({'newErrors': Law2_ScGeom_DemContactPhys_DemContact.nErrors - before,
          'lastError': Law2_ScGeom_DemContactPhys_DemContact.lastError})
out['dt_above_kept_step'] = r
attempt('max_impact_speed_negative', lambda: IP2(maxImpactSpeed=-1.0))
# a saved DemContactMat with a bad en (edited file) is refused on load
O.reset()
O.materials.append(DemContactMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500, en=0.5, label='bead'))
O.bodies.append(utils.sphere((0, 0, 0), 5e-3, material='bead'))
import os, tempfile
saved = os.path.join(tempfile.mkdtemp(prefix='demcontact-errors-'), 'scene.xml')
O.save(saved)
import re
text = open(saved).read()
edited, n = re.subn(r'<en>[^<]*</en>', '<en>-3</en>', text)
out['saved_has_en'] = n == 1
open(saved, 'w').write(edited)
attempt('material_en_loaded', lambda: O.load(saved))
# a saved Ip2 with a law name this version does not know (edited file):
# refused on load in the Ip2's names
O.reset()
O.engines = [InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(law='hertz', referenceSpeed=1.0, en=0.5)],
                             [Law2_ScGeom_DemContactPhys_DemContact()])]
saved_ip2 = os.path.join(os.path.dirname(saved), 'ip2.xml')
O.save(saved_ip2)
edited, n = re.subn(r'>hertz<', '>sticky<', open(saved_ip2).read())
out['saved_has_law'] = n == 1
open(saved_ip2, 'w').write(edited)
attempt('ip2_law_loaded', lambda: O.load(saved_ip2))
# a restitution no damping reaches: the message names the attribute, no internals
attempt('en_no_solution', lambda: IP2(law='hertz', separation='overlap', referenceSpeed=1.0, en=1e-300))
attempt('en_no_solution_tsuji', lambda: IP2(en=1e-300))
# DemContactPhys with a foreign Law2 (CundallStrack takes FrictPhys): refused
# from the first interaction (one contact): the error is counted, printed,
# the run stops after the step that found it and O.run raises RuntimeError
def one_contact(law2):
    O.reset()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(en=0.5)], [law2]),
                 NewtonIntegrator(gravity=(0, 0, 0), damping=0)]
    m = O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500))
    O.bodies.append(utils.sphere((0, 0, 0), 5e-3, material=m))
    O.bodies.append(utils.sphere((9.9e-3, 0, 0), 5e-3, material=m))
    before = Law2_ScGeom_DemContactPhys_DemContact.nErrors
    O.dt = 1e-6
    r = run_caught(400)
    r.update({'newErrors': Law2_ScGeom_DemContactPhys_DemContact.nErrors - before,
              'lastError': Law2_ScGeom_DemContactPhys_DemContact.lastError,
              'interactions': len([i for i in O.interactions if i.isReal])})
    return r
out['foreign_law2'] = one_contact(Law2_ScGeom_FrictPhys_CundallStrack())
out['own_law2'] = one_contact(Law2_ScGeom_DemContactPhys_DemContact())
# an impact faster than maxImpactSpeed: one warning on stderr with its speed
# (two such impacts, 2 m/s each: warned once), none at the default 10 m/s
def impacts(**ip2):
    O.reset()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(en=0.5, **ip2)],
                                 [Law2_ScGeom_DemContactPhys_DemContact()]),
                 NewtonIntegrator(gravity=(0, 0, 0), damping=0)]
    m = O.materials.append(FrictMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500))
    for y in (0.0, 0.05):
        a = O.bodies.append(utils.sphere((-5.02e-3, y, 0), 5e-3, material=m))
        b = O.bodies.append(utils.sphere((5.02e-3, y, 0), 5e-3, material=m))
        O.bodies[a].state.vel = (1, 0, 0)
        O.bodies[b].state.vel = (-1, 0, 0)
    O.dt = 1e-6
    sys.stderr.flush()
    print('impacts', ip2, 'begin', file=sys.stderr, flush=True)
    O.run(200, True)
    print('impacts', ip2, 'end', file=sys.stderr, flush=True)
    return {'interactions_made': O.iter}
out['impacts_fast'] = impacts(maxImpactSpeed=0.5)
out['impacts_default'] = impacts()
# the core's composition rules for a pair of materials (its friction, its
# ViscElMat's tc and et), found when the Ip2 builds the pair: the run stops
def pair_case(ip2, mat1, mat2=None):
    O.reset()
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [IP2(**ip2)], [Law2_ScGeom_DemContactPhys_DemContact()]),
                 NewtonIntegrator(gravity=(0, 0, 0), damping=0)]
    m1 = O.materials.append(mat1)
    m2 = O.materials.append(mat2) if mat2 is not None else m1
    a = O.bodies.append(utils.sphere((0, 0, 0), 5e-3, material=m1))
    b = O.bodies.append(utils.sphere((9.9e-3, 0, 0), 5e-3, material=m2))
    O.dt = 1e-6
    before = Law2_ScGeom_DemContactPhys_DemContact.nErrors
    r = run_caught(10)
    r.update({'newErrors': Law2_ScGeom_DemContactPhys_DemContact.nErrors - before,
              'lastError': Law2_ScGeom_DemContactPhys_DemContact.lastError,
              'force': list(O.forces.f(b))})
    return r
def frict(**kw):
    base = dict(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500)
    base.update(kw)
    return FrictMat(**base)
def viscel(**kw):
    return ViscElMat(young=5e6, poisson=0.45, frictionAngle=0.46, density=2500, en=0.5, **kw)
out['pair_friction_ignored'] = pair_case(dict(en=0.5, tangential='none'), frict())
out['pair_friction_zero'] = pair_case(dict(en=0.5, tangential='none'), frict(frictionAngle=0.0))
out['pair_viscel_tc_tsuji'] = pair_case(dict(law='tsuji'), viscel(tc=1e-3))
out['pair_viscel_et_mindlin'] = pair_case(dict(tangential='mindlin'), viscel(tc=1e-3, et=0.5))
out['pair_viscel_linear'] = pair_case({}, viscel(tc=1e-3, et=0.5))
phys = O.interactions[0, 1].phys
out['pair_viscel_linear'].update({'tc': phys.tc, 'et': phys.et})
out['pair_viscel_one_sided'] = pair_case({}, viscel(tc=1e-3), frict())
json.dump(out, open(sys.argv[1], 'w'), indent=1)
print('errors.py done')
