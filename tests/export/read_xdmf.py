# Opens a rodflow XDMF export with ParaView (pvpython), prints what frame K holds as JSON (per
# block: point count, positions and the point arrays) and renders that frame to a PNG (1600 x 1000).
# For tests/export/test_export_readers.cpp; also the demo of docs/export.md.
# Usage: pvpython read_xdmf.py FILE.xdmf K OUT.png (without a display: tests/export/with_xvfb.sh pvpython ...;
# Debian's ParaView renders through X)
import json
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, GetActiveCamera, GetActiveViewOrCreate, Render, ResetCamera, SaveScreenshot,
                             Show, XDMFReader)
from paraview.vtk.numpy_interface import dataset_adapter as dsa

path, k, png = sys.argv[1], int(sys.argv[2]), sys.argv[3]
reader = XDMFReader(FileNames=[path])
reader.UpdatePipelineInformation()
times = [float(t) for t in reader.TimestepValues]
time = times[k]
reader.UpdatePipeline(time)
data = dsa.WrapDataObject(servermanager.Fetch(reader))


def leaves(obj, name="grid"):
    """The point sets of a data object: itself, or the leaves of a multiblock with their names."""
    if obj.IsA("vtkMultiBlockDataSet"):
        for i in range(obj.GetNumberOfBlocks()):
            child_name = obj.GetMetaData(i).Get(obj.NAME()) if obj.HasMetaData(i) else str(i)
            yield from leaves(obj.GetBlock(i), child_name)
    elif obj is not None:
        yield name, obj


blocks = []
for name, block in leaves(data.VTKObject):
    wrapped = dsa.WrapDataObject(block)
    arrays = {a: [float(v) for v in wrapped.PointData[a].ravel()] for a in wrapped.PointData.keys()}
    blocks.append({"name": name, "points": int(block.GetNumberOfPoints()),
                   "position": [float(v) for v in wrapped.Points.ravel()], "arrays": arrays,
                   "components": {a: int(block.GetPointData().GetArray(a).GetNumberOfComponents())
                                  for a in wrapped.PointData.keys()}})

print(json.dumps({"times": times, "blocks": blocks}), flush=True)

view = GetActiveViewOrCreate("RenderView")
view.ViewTime = time
view.ViewSize = [1600, 1000]
display = Show(reader, view)
display.SetRepresentationType("Point Gaussian")
display.GaussianRadius = 0.5
ColorBy(display, ("POINTS", "velocity", "X"))
display.RescaleTransferFunctionToDataRange(True, False)
view.CameraPosition = [0, -60, 10]
view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
GetActiveCamera().Dolly(0.95)  # the whole cell, walls included
display.SetScalarBarVisibility(view, True)
Render(view)
SaveScreenshot(png, view, ImageResolution=[1600, 1000])
