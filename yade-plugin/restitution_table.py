# Writes the side-by-side restitution table of docs/yade.md: requested e
# against the e achieved in YADE head-on collisions by YADE's built-in
# ViscElMat (en) and Ip2_FrictMat_FrictMat_MindlinPhys (en) laws and by the
# demcontact law (tsuji; force and overlap separation).
#
#   demcontact-yade -n -x yade-plugin/restitution_table.py docs/yade.md
#
# Two equal glass-like spheres, R = 5 mm, E = 5 MPa, nu = 0.45, rho = 2500,
# impact speed 1 m/s, dt = 1 us and 0.25 us (about 1300 and 5200 steps per
# Hertz contact), no gravity,
# NewtonIntegrator damping 0. The table goes between the markers
# <!-- restitution-table --> ... <!-- /restitution-table --> of the file.
import json, os, sys, tempfile

here = os.path.dirname(os.path.abspath(sys.argv[0] if sys.argv[0].endswith('.py') else __file__))
root = os.path.dirname(here)
target = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, 'docs', 'yade.md')
collision = os.path.join(root, 'tests', 'yade', 'collision.py')

requested = [0.1, 0.2, 0.3, 0.5, 0.7, 0.9]
columns = [('ViscElMat (en)', dict(model='viscel')),
           ('MindlinPhys (en)', dict(model='mindlin')),
           ('demcontact tsuji, force', dict(model='demcontact', law='tsuji', separation='force')),
           ('demcontact tsuji, overlap', dict(model='demcontact', law='tsuji', separation='overlap')),
           ('demcontact hertz, force', dict(model='demcontact', law='hertz', separation='force', referenceSpeed=1.0)),
           ('demcontact linear, force', dict(model='demcontact', law='linear', separation='force', kn=2e4))]
steps = [1e-6, 2.5e-7]   # the second shows what is discretisation and what is the model
cases = []
for dt in steps:
    for e in requested:
        for _, c in columns:
            d = dict(kind='spheres', r1=5e-3, r2=5e-3, speed=1.0, gap=1e-5, dt=dt, en=e, tangential='mindlin')
            d.update(c)
            cases.append(d)
tmp = tempfile.mkdtemp(prefix='demcontact-table-')
cin, cout = os.path.join(tmp, 'cases.json'), os.path.join(tmp, 'results.json')
json.dump(cases, open(cin, 'w'))
saved = sys.argv
sys.argv = [collision, cin, cout]
exec(compile(open(collision).read(), collision, 'exec'), {'__name__': '__main__'})
sys.argv = saved
res = json.load(open(cout))

def cell(r):
    peak = r['max_force']
    attr = -r['min_force'] / peak if peak > 0 else 0.0
    return '%.4f%s' % (r['e'], ' (attr. %.0f%%)' % (100 * attr) if attr > 1e-3 else '')

lines = []
k = 0
for dt in steps:
    lines += ['dt = %g s (about %d steps per contact):' % (dt, round(1.3e-3 / dt)), '',
              '| requested e | ' + ' | '.join(n for n, _ in columns) + ' |',
              '|---|' + '---|' * len(columns)]
    for e in requested:
        row = []
        for _ in columns:
            row.append(cell(res[k]))
            k += 1
        lines.append('| %.1f | ' % e + ' | '.join(row) + ' |')
    lines.append('')
lines.append('Achieved e = -(relative normal velocity after)/(before); "attr." is the largest attractive '
             'normal force as a fraction of the peak repulsive one (force on body 2 along the normal, '
             'from `O.forces`). Written by `yade-plugin/restitution_table.py`.')
table = '\n'.join(lines)
text = open(target).read() if os.path.exists(target) else ''
start, end = '<!-- restitution-table -->', '<!-- /restitution-table -->'
if start in text and end in text:
    text = text[:text.index(start) + len(start)] + '\n' + table + '\n' + text[text.index(end):]
else:
    text += '\n' + start + '\n' + table + '\n' + end + '\n'
open(target, 'w').write(text)
print(table)
