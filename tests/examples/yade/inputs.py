"""Input files for the DEM2020 benchmark scripts that Debian's yade ships
(examples/DEM2020Benchmark): the scripts download their particle coordinates
and wall meshes from yade-dem.org (wget), which is not reachable here, so a
smaller scene of the same kind is written in the format each script reads
(ymport.text: x y z r; ymport.textFacets: x1 y1 z1 x2 y2 z2 x3 y3 z3; Case3's
particle file: a header line, then r x y z, which the script reorders).
Deterministic (a fixed seed), so every run of the suite sees the same scene.
"""
import math
import os
import random


def _facet_lines(tris):
    return ''.join(' '.join('%.9g' % c for v in t for c in v) + '\n' for t in tris)


def _ring(r, z, n, phase=0.0):
    return [(r * math.cos(phase + 2 * math.pi * k / n), r * math.sin(phase + 2 * math.pi * k / n), z) for k in range(n)]


def _band(r0, z0, r1, z1, n):
    """Triangles of the surface between two coaxial rings (a cylinder or a cone)."""
    a, b = _ring(r0, z0, n), _ring(r1, z1, n)
    tris = []
    for k in range(n):
        j = (k + 1) % n
        tris.append((a[k], a[j], b[j]))
        tris.append((a[k], b[j], b[k]))
    return tris


def _disk(r, z, n):
    a = _ring(r, z, n)
    return [((0.0, 0.0, z), a[k], a[(k + 1) % n]) for k in range(n)]


def _lattice(inside, lo, hi, spacing, jitter, rng):
    """Points of a simple cubic lattice inside a region, each moved by up to
    `jitter` (uniform) in x and y, to break the lattice's symmetry (less
    than half the gap between neighbours: no initial overlap)."""
    pts = []
    nx = [int((hi[i] - lo[i]) / spacing) + 1 for i in range(3)]
    for k in range(nx[2]):
        for j in range(nx[1]):
            for i in range(nx[0]):
                p = [lo[0] + i * spacing, lo[1] + j * spacing, lo[2] + k * spacing]
                if not inside(p):
                    continue
                p[0] += rng.uniform(-jitter, jitter)
                p[1] += rng.uniform(-jitter, jitter)
                pts.append(p)
    return pts


def case1_silo(directory, size='small'):
    """Case 1 (silo flow): a cylinder of radius 25 mm from z = 0 to 0.1 m on
    a conical funnel whose 11 mm-radius orifice lies at the script's
    z = -59.3 mm (small orifice; the benchmark's silo has a 100 mm radius),
    and particle centres (the script adds r = 2 mm) on a lattice of spacing
    4.1 mm (gap 0.1 mm, moved by up to 0.02 mm) filling the funnel and the
    cylinder up to z = 12 mm (about 1000 particles; the benchmark: 122k)."""
    rng = random.Random(15485863)
    z = 55.4222e-3 if size == 'large' else 59.3008e-3
    name = 'Case1_large' if size == 'large' else 'Case1_small'
    os.makedirs(os.path.join(directory, 'inputData'), exist_ok=True)
    R, Ro, n = 0.025, 0.011, 32
    tris = _band(R, 0.0, R, 0.1, n) + _band(Ro, -z, R, 0.0, n)
    with open(os.path.join(directory, 'inputData', 'Case1_SiloFlow_Walls_' + name + '.txt'), 'w') as f:
        f.write(_facet_lines(tris))
    r, s = 2e-3, 4.1e-3

    def inside(p):  # the cylinder up to 30 mm and the funnel, 1.3 mm (1.2 mm in z) from the walls
        if p[2] >= 0.0:
            return math.hypot(p[0], p[1]) < R - r - 3e-4 and p[2] < 0.012
        wall = Ro + (R - Ro) * (p[2] + z) / z
        return math.hypot(p[0], p[1]) < wall - (r + 3e-4) * math.hypot(1.0, (R - Ro) / z)

    pts = _lattice(inside, (-R, -R, -z + r + 1.2e-3), (R, R, 0.012), s, 0.2 * (s - 2 * r), rng)
    with open(os.path.join(directory, 'inputData', 'Case1_SiloFlow_PartCoordinates_' + name + '.txt'), 'w') as f:
        for p in pts:
            f.write('%.9g\t%.9g\t%.9g 0.002\n' % tuple(p))
    return len(pts)


def case2_drum(directory):
    """Case 2 (rotating drum): a drum of radius 30 mm and width 12 mm, axis
    y through the origin (the script rotates it about y), its mantle and two
    end plates as facets; particles of r = 1.5 mm, M1 (x < 0) and M2 (x > 0)
    side by side on a lattice of spacing 3.1 mm in the lower 60 % of the drum
    (the benchmark's drum is larger, with smaller particles)."""
    rng = random.Random(32452843)
    os.makedirs(os.path.join(directory, 'inputData'), exist_ok=True)
    R, W, n = 0.03, 0.012, 40

    def rot(t):  # the drum's axis is y: map (x, y, z) of an axis-z drum to (x, z, y)
        return tuple((v[0], v[2], v[1]) for v in t)

    tris = [rot(t) for t in _band(R, -W / 2, R, W / 2, n) + _disk(R, -W / 2, n) + _disk(R, W / 2, n)]
    with open(os.path.join(directory, 'inputData', 'Case2_Drum_Walls.txt'), 'w') as f:
        f.write(_facet_lines(tris))
    r, s = 1.5e-3, 3.1e-3
    pts = _lattice(lambda p: math.hypot(p[0], p[2]) < R - r - 3e-4 and abs(p[1]) < W / 2 - r - 3e-4 and p[2] < 0.2 * R,
                   (-R, -W / 2, -R), (R, W / 2, R), s, 0.2 * (s - 2 * r), rng)
    m1 = [p for p in pts if p[0] < 0]
    m2 = [p for p in pts if p[0] >= 0]
    for name, ps in (('M1', m1), ('M2', m2)):
        with open(os.path.join(directory, 'inputData', 'Case2_Drum_PartCoordinates_%s.txt' % name), 'w') as f:
            for p in ps:
                f.write('%.9g %.9g %.9g %.9g\n' % (p[0], p[1], p[2], r))
    return len(m1), len(m2)


def case3_penetration(directory):
    """Case 3 (penetration test): an open box 60 x 60 mm, 80 mm high, of 10
    facets; 864 particles of r = 2.5 mm on a lattice of spacing 5.05 mm (12
    x 12 x 6, bed height 30 mm), and last the steel sphere, r = 8 mm, 2 mm
    above the bed (the benchmark's bed has 25000 particles). Returns N, the
    body id of the steel sphere (the script fixes O.bodies[N], then gives it
    5 m/s downwards): the facets come first."""
    rng = random.Random(49979687)
    os.makedirs(os.path.join(directory, 'inputData'), exist_ok=True)
    L, H = 0.03, 0.08
    c = [(-L, -L), (L, -L), (L, L), (-L, L)]
    tris = [((-L, -L, 0), (L, -L, 0), (L, L, 0)), ((-L, -L, 0), (L, L, 0), (-L, L, 0))]
    for k in range(4):
        a, b = c[k], c[(k + 1) % 4]
        tris.append(((a[0], a[1], 0), (b[0], b[1], 0), (b[0], b[1], H)))
        tris.append(((a[0], a[1], 0), (b[0], b[1], H), (a[0], a[1], H)))
    r, s = 2.5e-3, 5.05e-3
    x0 = -L + r + 2e-4
    pts = _lattice(lambda p: True, (x0, x0, r + 1e-4), (x0 + 11 * s, x0 + 11 * s, r + 1e-4 + 5 * s), s,
                   0.2 * (s - 2 * r), rng)
    top = max(p[2] for p in pts) + r
    rb = 8e-3
    n_facets = len(tris)
    N = n_facets + len(pts)
    tag = str(int(N / 1000))
    with open(os.path.join(directory, 'inputData', 'Case3Walls%s.txt' % tag), 'w') as f:
        f.write(_facet_lines(tris))
    with open(os.path.join(directory, 'inputData', '%sKParticles.txt' % tag), 'w') as f:
        f.write('r x y z\n')
        for p in pts:
            f.write('%.9g %.9g %.9g %.9g\n' % (r, p[0], p[1], p[2]))
        f.write('%.9g %.9g %.9g %.9g\n' % (rb, 0.0, 0.0, top + rb + 2e-3))
    return N
