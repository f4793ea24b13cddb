# Reads frame K of a rodflow GSD export with the gsd package (python3-gsd) and prints what it
# read as JSON, for tests/export/test_export_readers.cpp to compare with the trajectory.
# Usage: python3 read_gsd.py FILE.gsd K
import json
import sys

import gsd.hoomd

path, k = sys.argv[1], int(sys.argv[2])
with gsd.hoomd.open(path, "rb") as trajectory:
    frame = trajectory[k]
    p = frame.particles
    out = {
        "frames": len(trajectory),
        "step": int(frame.configuration.step),
        "box": [float(v) for v in frame.configuration.box],
        "N": int(p.N),
        "types": list(p.types),
        "typeid": [int(v) for v in p.typeid],
        "type_shapes": p.type_shapes,
        "position": [float(v) for v in p.position.ravel()],
        "orientation": [float(v) for v in p.orientation.ravel()],
        "velocity": [float(v) for v in p.velocity.ravel()],
        "body": [int(v) for v in p.body],
        "time": float(frame.log["rodflow/time"][0]) if "rodflow/time" in frame.log else None,
    }
print(json.dumps(out))
