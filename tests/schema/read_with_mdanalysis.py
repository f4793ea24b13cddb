# Loads a rodflow trajectory with MDAnalysis (python3-mdanalysis) by the call documented in
# docs/trajectory-schema.md (mdanalysis_call.py) and prints, as one JSON line, what it read at
# frame K: frame count, atom count, time, step, box lengths, positions and velocities.
# Usage: python3 read_with_mdanalysis.py DOC TRAJ K
import json
import sys
import warnings

warnings.simplefilter("ignore")
import mdanalysis_call

doc, path, k = sys.argv[1], sys.argv[2], int(sys.argv[3])
u = mdanalysis_call.load(doc, path)
ts = u.trajectory[k]
print(json.dumps({
    "frames": len(u.trajectory),
    "atoms": int(u.atoms.n_atoms),
    "time": float(ts.time),
    "step": int(ts.data["step"]),
    "dimensions": [float(v) for v in ts.dimensions[:3]],
    "position": [float(v) for v in ts.positions.ravel()],
    "velocity": [float(v) for v in ts.velocities.ravel()],
    "units": u.trajectory.units,
}))
