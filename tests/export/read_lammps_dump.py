# Reads frame K of a rodflow LAMMPS dump export with MDAnalysis's LAMMPS dump reader
# (python3-mdanalysis) and prints what it read as JSON, for tests/export/test_export_readers.cpp.
# MDAnalysis sorts the atoms by id and moves the box's lower corner to the origin.
# Usage: python3 read_lammps_dump.py FILE K
import json
import sys
import warnings

warnings.simplefilter("ignore")
import MDAnalysis

path, k = sys.argv[1], int(sys.argv[2])
universe = MDAnalysis.Universe(path, format="LAMMPSDUMP")
ts = universe.trajectory[k]
out = {
    "frames": len(universe.trajectory),
    "atoms": int(universe.atoms.n_atoms),
    "types": [int(t) for t in universe.atoms.types],
    "dimensions": [float(v) for v in ts.dimensions[:3]],
    "position": [float(v) for v in ts.positions.ravel()],
    "velocity": [float(v) for v in ts.velocities.ravel()] if ts.has_velocities else [],
}
print(json.dumps(out))
