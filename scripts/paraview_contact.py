"""The contact patch of a shaped slider in ParaView: docs/figures/contact_patch.png.

Usage (ParaView's own Python, e.g. Debian's paraview + python3-paraview; headless: xvfb-run):
    xvfb-run -a pvbatch scripts/paraview_contact.py RUN_DIR/snapshots/snapshots.xdmf [PNG]
(pvbatch under xvfb-run at times aborts at its start, SIGABRT: run it again.)

Reads the run's last snapshot (the Xdmf series tribosph writes), keeps the slider (body = 1),
and looks at it from below, through the substrate: every particle a sphere of about a_CG / 2,
the slider grey, its particles with an interface spring (`contact` = 1: the contact patch)
coloured by the z component of their interface force (12).
"""
import sys

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction,
                             GetScalarBar, Render, SaveScreenshot, Show, Threshold, XDMFReader)

series = sys.argv[1]
png = sys.argv[2] if len(sys.argv) > 2 else "docs/figures/contact_patch.png"
reader = XDMFReader(FileNames=[series])
reader.UpdatePipelineInformation()
last = reader.TimestepValues[-1] if reader.TimestepValues else 0.0

slider = Threshold(Input=reader)
slider.Scalars = ["POINTS", "body"]
slider.LowerThreshold, slider.UpperThreshold = 0.5, 1.5

rest = Threshold(Input=slider)
rest.Scalars = ["POINTS", "contact"]
rest.LowerThreshold, rest.UpperThreshold = -0.5, 0.5
patch = Threshold(Input=slider)
patch.Scalars = ["POINTS", "contact"]
patch.LowerThreshold, patch.UpperThreshold = 0.5, 1.5

view = CreateView("RenderView")
view.ViewSize = [1100, 900]
view.ViewTime = last
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]
view.OrientationAxesVisibility = 1
body = Show(rest, view)
body.SetRepresentationType("Point Gaussian")
body.GaussianRadius = 0.855e-6 * 0.42
ColorBy(body, None)
body.AmbientColor = body.DiffuseColor = [0.78, 0.78, 0.8]
shown = Show(patch, view)
shown.SetRepresentationType("Point Gaussian")
shown.GaussianRadius = 0.855e-6 * 0.45
ColorBy(shown, ("POINTS", "interface_force_N", "Z"))
lut = GetColorTransferFunction("interface_force_N")
lut.ApplyPreset("Inferno (matplotlib)", True)
lut.VectorMode = "Component"
lut.VectorComponent = 2
shown.RescaleTransferFunctionToDataRange(False, True)
bar = GetScalarBar(lut, view)
bar.Title = "interface force F_z (N)"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
shown.SetScalarBarVisibility(view, True)

view.ResetCamera()
focal = list(view.CameraFocalPoint)
view.CameraPosition = [focal[0], focal[1] - 3.0e-5, focal[2] - 6.0e-5]  # below, a little aside
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera()
Render(view)
SaveScreenshot(png, view, ImageResolution=[1100, 900])
print(f"wrote {png}")
