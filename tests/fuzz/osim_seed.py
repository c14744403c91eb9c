"""Cuts an OpenSim model down to a few bodies (the joints, forces and contact geometry that
only reference them), for small seeds of the osim fuzz target (scripts/fuzz.sh).

usage: python3 tests/fuzz/osim_seed.py IN.osim OUT.osim BODY[,BODY...]
Display geometry, wrap objects, markers and probes are dropped."""
import re, sys, xml.etree.ElementTree as ET
src, out, keep = sys.argv[1], sys.argv[2], set(sys.argv[3].split(','))
t = ET.parse(src)
m = t.getroot().find('Model')
def refs(e):
    return set(re.findall(r'/bodyset/([A-Za-z0-9_]+)', ET.tostring(e, encoding='unicode')))
for e in list(m.iter()):
    for c in list(e):
        if c.tag in ('attached_geometry', 'WrapObjectSet', 'MarkerSet', 'ProbeSet'):
            e.remove(c)
bs = m.find('BodySet/objects')
for b in list(bs):
    if b.get('name') not in keep: bs.remove(b)
for path in ('JointSet/objects', 'ForceSet/objects', 'ContactGeometrySet/objects',
             'ConstraintSet/objects', 'ControllerSet/objects'):
    s = m.find(path)
    if s is None: continue
    for e in list(s):
        if not refs(e) <= keep or not refs(e): s.remove(e)
for g in m.iter('groups'):
    for c in list(g): g.remove(c)
t.write(out, encoding='unicode', xml_declaration=True)
