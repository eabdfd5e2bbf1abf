# The ABI self-check (run by tests/yade_errors.rs, optionally with
# DEMCONTACT_YADE_SELFCHECK_FAULT=<probe> to exercise the refusal path):
#   demcontact-yade -n -x tests/yade/selfcheck.py results.json
import json, sys
from yade import *
out = {'report': {k: v for k, v in demcontactSelfCheck().items()}}
try:
    Law2_ScGeom_DemContactPhys_DemContact()
    out['constructed'] = True
except Exception as e:
    out['constructed'] = False
    out['raised'] = type(e).__name__
    out['message'] = str(e)
out['version'] = demcontactVersion()
json.dump(out, open(sys.argv[1], 'w'), indent=1)
print('selfcheck.py done')
