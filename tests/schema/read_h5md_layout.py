# Reports, with h5py (python3-h5py), what a trajectory says on the H5MD 1.1 points that
# tests/schema/test_h5md_readers.cpp checks: the box dimension's shape and value; for every
# time-dependent element (a group with step and value) whether its step and time are the very
# datasets of /particles/clumps/position (hard links: h5py compares HDF5 object identity), and
# the unit attributes of its value and time; the units of the time-independent datasets; the
# author, creator and H5MD version; the units module. Prints one JSON line.
# Usage: python3 read_h5md_layout.py TRAJ
import json
import sys

import h5py
import numpy


def text(value):
    if value is None:
        return None
    if isinstance(value, (bytes, numpy.bytes_)):
        return value.decode()
    return str(value)


path = sys.argv[1]
out = {"elements": {}, "datasets": {}}
with h5py.File(path, "r") as f:
    box = f["particles/clumps/box"]
    dimension = box.attrs["dimension"]
    out["dimension"] = {"shape": list(numpy.shape(dimension)), "value": int(numpy.ravel(dimension)[0])}
    clock = f["particles/clumps/position"]
    out["position_step_links"] = h5py.h5o.get_info(clock["step"].id).rc

    def visit(name, obj):
        if isinstance(obj, h5py.Group) and "value" in obj and "step" in obj:
            out["elements"]["/" + name] = {
                "step_is_position_step": obj["step"] == clock["step"],
                "time_is_position_time": obj["time"] == clock["time"],
                "value_unit": text(obj["value"].attrs.get("unit")),
                "time_unit": text(obj["time"].attrs.get("unit")),
            }
        elif isinstance(obj, h5py.Dataset) and name.split("/")[-1] not in ("step", "time", "value"):
            out["datasets"]["/" + name] = text(obj.attrs.get("unit"))

    f.visititems(visit)
    out["h5md_version"] = [int(v) for v in f["h5md"].attrs["version"]]
    out["author"] = text(f["h5md/author"].attrs.get("name"))
    out["creator"] = {k: text(v) for k, v in f["h5md/creator"].attrs.items()}
    units = f.get("h5md/modules/units")
    out["units_module"] = None if units is None else {
        k: (text(v) if not isinstance(v, numpy.ndarray) else [int(x) for x in v]) for k, v in units.attrs.items()}
    out["rodflow_module_version"] = [int(v) for v in f["h5md/modules/rodflow"].attrs["version"]]
print(json.dumps(out))
