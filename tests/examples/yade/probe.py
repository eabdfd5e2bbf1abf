"""What run.py inserts into every example it runs (`import probe as
_dc_probe` after the script's __future__ imports; `_dc_probe.finish(_obs)`
at its end): the simulation loop timed, the time step and the contacts
sampled while it runs, the control's perturbation for the scatter runs, and
the record written as JSON.

- `run(n)` replaces the script's `O.run(n, True)` (or its `O.run()`): the n
  steps in `chunks` parts, timed (wall clock of the loop alone, not of the
  scene's set-up), with a sample after each part (iteration, time, O.dt,
  the contacts by kind: interactions, of those with zero overlap, overlapping
  without force, with force; the sum of the normal forces).
- The scatter runs of the built-in law (DEMCONTACT_EXAMPLE_SEED = k > 0)
  either draw the script's own random packing with another seed (`seed()`,
  which the runner's edits pass to makeCloud or random.seed), or, for a
  scene without randomness (DEMCONTACT_EXAMPLE_PERTURB=1), move every
  dynamic body (a clump as a whole) by a random displacement of
  PERTURBATION x the mean sphere radius before the first step.
- `finish(obs)` adds the last contacts in full (overlap / R* of every
  interaction, with its force class) and writes everything to
  DEMCONTACT_EXAMPLE_OUT.
"""
import json
import math
import os
import random
import time

import yade
from yade.wrapper import Omega, Sphere

O = Omega()
SEED = int(os.environ.get('DEMCONTACT_EXAMPLE_SEED', '0'))
PERTURB = os.environ.get('DEMCONTACT_EXAMPLE_PERTURB', '0') == '1'
# relative to the mean sphere radius: far above round-off (which a -j 2 run
# changes), far below any length of the scene
PERTURBATION = 1e-4

_record = dict(loop=0.0, loopCpu=0.0, loopSteps=0, samples=[], seed=SEED, perturbed=False)


def seed(base=1):
    """The seed of the script's own random generator: `base` for the
    compared runs, `base + k` for the k-th scatter run."""
    return base + SEED


def _sphere_radii():
    return [b.shape.radius for b in O.bodies if b is not None and isinstance(b.shape, Sphere)]


def perturb():
    if not PERTURB or SEED == 0 or _record['perturbed']:
        return
    radii = _sphere_radii()
    eps = PERTURBATION * sum(radii) / max(1, len(radii))
    rng = random.Random(15485863 * SEED)
    moved = 0
    for b in O.bodies:
        if b is None or b.isClumpMember or not b.dynamic:
            continue
        if b.isClump or isinstance(b.shape, Sphere):
            b.state.pos = b.state.pos + yade.Vector3(rng.uniform(-eps, eps), rng.uniform(-eps, eps), rng.uniform(-eps, eps))
            moved += 1
    _record['perturbed'] = True
    _record['perturbedBodies'] = moved
    _record['perturbation'] = eps


def _kind(b1, b2):
    names = sorted(type(b.shape).__name__ for b in (b1, b2))
    if names[0] == 'Sphere' and names[1] == 'Sphere':
        return 'sphere-sphere'
    other = names[1] if names[0] == 'Sphere' else names[0]
    return 'sphere-' + other.lower()


def _radius(shape):
    return shape.radius if isinstance(shape, Sphere) else math.inf


def contacts(full=False):
    """Real interactions by kind: [interactions, zero overlap, overlap without
    force, with force, sum of |normal force|]; with full, also the overlap /
    R* of each (R* = r1 r2 / (r1 + r2), r of the sphere against a wall or
    facet) by force class."""
    kinds, rows = {}, {}
    for i in O.interactions:
        if not i.isReal:
            continue
        b1, b2 = O.bodies[i.id1], O.bodies[i.id2]
        k = _kind(b1, b2)
        c = kinds.setdefault(k, [0, 0, 0, 0, 0.0])
        delta = getattr(i.geom, 'penetrationDepth', float('nan'))
        fn = i.phys.normalForce.norm()
        c[0] += 1
        if fn > 0:
            cls = 3
            c[4] += fn
        elif delta > 0:
            cls = 2
        else:
            cls = 1
        c[cls] += 1
        if full:
            r1, r2 = _radius(b1.shape), _radius(b2.shape)
            rstar = r2 if r1 == math.inf else r1 if r2 == math.inf else r1 * r2 / (r1 + r2)
            rows.setdefault(k, {}).setdefault(('zero', 'released', 'force')[cls - 1], []).append(delta / rstar)
    return (kinds, rows) if full else kinds


# set by a script's edit: a function of no argument returning a dict of
# observables to record at every sample
extra = None


def sample():
    row = dict(iter=O.iter, time=O.time, dt=O.dt, contacts=contacts())
    if extra is not None:
        row['extra'] = extra()
    _record['samples'].append(row)


tracks = {}


def track(ids, period=1):
    """Record the position and velocity of bodies `ids` every `period`
    steps (a PyRunner appended to O.engines, after the integrator): the
    script's observables read `_dc_probe.tracks[id]` = [(iter, time, pos,
    vel, contact), ...], contact = (|normal force|, overlap) of the body's
    first real interaction, or None."""
    for i in ids:
        tracks[i] = []
    O.engines = O.engines + [yade.wrapper.PyRunner(iterPeriod=period, command='_dc_probe.record()', initRun=True)]


def record():
    for i, rows in tracks.items():
        b = O.bodies[i]
        real = [x for x in O.interactions.withBody(i) if x.isReal]
        contact = (real[0].phys.normalForce.norm(), real[0].geom.penetrationDepth) if real else None
        rows.append((O.iter, O.time, tuple(b.state.pos), tuple(b.state.vel), contact))


def bounces(i, axis=2):
    """(speed before, speed after, steps in contact) of each contact of body
    i from its track: the normal speeds along `axis` at the last step
    before the contact and the first after it."""
    out, rows, k = [], tracks[i], 1
    while k < len(rows):
        if rows[k][4] is not None and rows[k - 1][4] is None:
            j = k
            while j < len(rows) and rows[j][4] is not None:
                j += 1
            if j == len(rows):
                break
            out.append((rows[k - 1][3][axis], rows[j][3][axis], j - k))
            k = j
        k += 1
    return out


def _start():
    if 'iter0' not in _record:
        perturb()
        _record['iter0'], _record['time0'] = O.iter, O.time
        sample()


def _loop(fn):
    """One O.run call, timed (wall clock, and the CPU time of all the
    process's threads); an exception of the loop (an error the law raises)
    is recorded, the record written, and raised on."""
    it = O.iter
    t0, c0 = time.perf_counter(), time.process_time()
    try:
        fn()
    except Exception as e:
        _add_time(t0, c0, it)
        _record['stopped'] = '%s: %s' % (type(e).__name__, e)
        sample()
        finish({})
        raise
    _add_time(t0, c0, it)


def _add_time(t0, c0, it):
    _record['loop'] += time.perf_counter() - t0
    _record['loopCpu'] += time.process_time() - c0
    _record['loopSteps'] += O.iter - it


def run(n, chunks=10):
    """O.run(n, True) in `chunks` parts, timed, sampled after each; n steps
    in all also when an engine of the script pauses the run on the way."""
    _start()
    end = O.iter + n
    for k in range(chunks):
        part = end - n + n * (k + 1) // chunks
        while O.iter < part:
            m, it = part - O.iter, O.iter
            _loop(lambda: O.run(m, True))
            if O.iter == it:  # stopped by the scene itself (O.stopAtIter, O.stopAtTime)
                break
        sample()


def run_until_stop():
    """O.run(-1, True): until the script's O.stopAtIter / O.stopAtTime, timed."""
    _start()
    _loop(lambda: O.run(-1, True))
    sample()


def finish(obs):
    if 'iter0' not in _record:
        _record['iter0'], _record['time0'] = 0, 0.0
    kinds, rows = contacts(full=True)
    steps = O.iter - _record['iter0']
    obs['probe'] = dict(
        _record,
        iter=O.iter,
        time=O.time,
        dt=O.dt,
        # the mean step of the run: a time stepper's choice over the run
        meanDt=(O.time - _record['time0']) / steps if steps > 0 else O.dt,
        contacts=kinds,
        overlaps=rows,
        kineticEnergy=sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in O.bodies
                          if b is not None and not b.isClumpMember and b.dynamic),
    )
    try:
        law = yade.wrapper.Law2_ScGeom_DemContactPhys_DemContact
        obs['demcontactErrors'] = law.nErrors
        obs['demcontactLastError'] = law.lastError
    except AttributeError:
        pass
    with open(os.environ['DEMCONTACT_EXAMPLE_OUT'], 'w') as f:
        json.dump(obs, f, indent=1)
