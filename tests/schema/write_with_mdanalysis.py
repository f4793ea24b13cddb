# H5MD files written by MDAnalysis's H5MDWriter (python3-mdanalysis), for
# tests/schema/test_h5md_readers.cpp, from a rodflow trajectory loaded by the documented call
# (mdanalysis_call.py):
#   OUT/mdanalysis.h5   every frame's body positions and velocities, written back without units
#                       (MDAnalysis cannot name rodflow's reduced units);
#   OUT/angstrom.h5     frame 0's positions written in MDAnalysis's own units (Angstrom, ps);
#   OUT/completed.h5    mdanalysis.h5 with the trajectory's /templates and orientation copied in
#                       by h5py: what rodflow needs besides the positions.
# Usage: python3 write_with_mdanalysis.py DOC TRAJ OUT
import pathlib
import shutil
import sys
import warnings

warnings.simplefilter("ignore")
import h5py
import MDAnalysis as mda

import mdanalysis_call

doc, path, out = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
u = mdanalysis_call.load(doc, path)
u.trajectory.units = dict.fromkeys(u.trajectory.units)  # no units to write
with mda.Writer(str(out / "mdanalysis.h5"), n_atoms=u.atoms.n_atoms, format="H5MD", convert_units=False) as w:
    for _ in u.trajectory:
        w.write(u.atoms)

physical = mda.Universe.empty(u.atoms.n_atoms, trajectory=True)
u.trajectory[0]
physical.atoms.positions = u.atoms.positions
physical.dimensions = u.dimensions
with mda.Writer(str(out / "angstrom.h5"), n_atoms=u.atoms.n_atoms, format="H5MD", lengthunit="Angstrom",
                timeunit="ps") as w:
    w.write(physical.atoms)

shutil.copy(out / "mdanalysis.h5", out / "completed.h5")
with h5py.File(path, "r") as src, h5py.File(out / "completed.h5", "r+") as dst:
    src.copy(src["templates"], dst, name="templates")
    src.copy(src["particles/clumps/orientation"], dst["particles/trajectory"], name="orientation")
