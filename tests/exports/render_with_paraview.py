"""Opens rubble's VTK exports with ParaView (Debian's pvpython, off-screen) and renders them.
Usage: pvpython render_with_paraview.py STATE.vtp RUN.pvd OUT.png
STATE.vtp is a checkpoint export (100 grains, with velocities); RUN.pvd a 4-frame collection."""
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, GetActiveViewOrCreate, OpenDataFile, Render, SaveScreenshot,
                             Show)
from vtkmodules.vtkIOImage import vtkPNGReader

state_path, pvd_path, png_path = sys.argv[1:4]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


state = OpenDataFile(state_path)
state.UpdatePipeline()
data = servermanager.Fetch(state)
check(data.GetNumberOfPoints() == 100, f"vtp: {data.GetNumberOfPoints()} points")
check(data.GetNumberOfVerts() == 100, f"vtp: {data.GetNumberOfVerts()} vertex cells")
pd = data.GetPointData()
for name, comps in (("radius", 1), ("size_class", 1), ("angle", 1), ("velocity", 3), ("angular_velocity", 1)):
    arr = pd.GetArray(name)
    check(arr is not None and arr.GetNumberOfComponents() == comps, f"vtp: array {name} missing or wrong shape")
radius = pd.GetArray("radius")
size_class = pd.GetArray("size_class")
if radius is not None and size_class is not None:
    large = sum(1 for i in range(100) if size_class.GetValue(i) == 2)
    check(large == 20, f"vtp: {large} large grains, expected 20")
    check(all(0.4 <= radius.GetValue(i) <= 1.2 for i in range(100)), "vtp: radii outside [0.4, 1.2]")
time = data.GetFieldData().GetArray("TimeValue")
check(time is not None, "vtp: no TimeValue")

series = OpenDataFile(pvd_path)
steps = list(series.TimestepValues)
check(len(steps) == 4, f"pvd: {len(steps)} timesteps, expected 4")

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [400, 400]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
shown = Show(state, view)
shown.SetRepresentationType("Point Gaussian")
shown.ScaleByArray = 1
shown.SetScaleArray = ["POINTS", "radius"]
shown.ScaleTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 10.0, 10.0, 0.5, 0.0]
shown.GaussianRadius = 1.0
shown.ShaderPreset = "Plain circle"
ColorBy(shown, ("POINTS", "size_class"))
view.ResetCamera()
Render(view)
SaveScreenshot(png_path, view, ImageResolution=[400, 400])

reader = vtkPNGReader()
reader.SetFileName(png_path)
reader.Update()
img = reader.GetOutput()
nx, ny, _ = img.GetDimensions()
scalars = img.GetPointData().GetScalars()
ncomp = scalars.GetNumberOfComponents()
reddish = bluish = 0
for i in range(nx * ny):
    r, g, b = (scalars.GetComponent(i, c) for c in range(3))
    if r > b + 60:
        reddish += 1
    elif b > r + 60:
        bluish += 1
total = float(nx * ny)
# Coloured by size class (the default map: small blue, large red). The pile, a disc across most
# of the view, covers a good part of the white picture, and the two classes have about the same
# area (20 large of R ~ 1, 80 small of R ~ 0.5): each colour shows.
check(0.2 < (reddish + bluish) / total < 0.9, f"render: grains cover {(reddish + bluish) / total:.2f} of the picture")
check(reddish > 0.05 * total and bluish > 0.05 * total,
      f"render: large {reddish / total:.2f}, small {bluish / total:.2f} of the picture")
print(f"paraview: vtp 100 points, pvd {len(steps)} timesteps, render {nx}x{ny}: "
      f"large {reddish / total:.2f}, small {bluish / total:.2f} of the pixels")
if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("ok")
