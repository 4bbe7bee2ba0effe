#!/usr/bin/python3
"""A picture of one frame of porebox's VTK output, rendered by VTK (python3-vtk9):
the grains as disks coloured by their displacement since shear began, the beads grey,
the contact forces as lines whose width follows the normal force, the platens.
It is what ParaView shows when the .pvd files are opened with a Glyph filter on the
bodies (Sphere, scale by radius) and a Tube filter on the contacts.
Needs a display: on a headless machine run it as  xvfb-run -a tools/vtk_picture.py ...
Usage: vtk_picture.py RUN_DIR OUT.png [FRAME]   (FRAME: index in bodies.pvd, default the last)
"""
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkGlyph3D, vtkThreshold
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkFiltersSources import vtkRegularPolygonSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
                                         vtkWindowToImageFilter)
from vtkmodules.vtkCommonDataModel import vtkDataObject
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL back end)
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text of the colour bar)


def frame_file(run, kind, index):
    entries = ET.parse(os.path.join(run, "vtk", kind + ".pvd")).getroot().find("Collection").findall("DataSet")
    return os.path.join(run, "vtk", entries[index].get("file"))


def read(path, reader):
    r = reader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def main():
    run, out = sys.argv[1], sys.argv[2]
    index = int(sys.argv[3]) if len(sys.argv) > 3 else -1
    bodies = read(frame_file(run, "bodies", index), vtkXMLUnstructuredGridReader)
    contacts = read(frame_file(run, "contacts", index), vtkXMLPolyDataReader)
    walls = read(frame_file(run, "walls", index), vtkXMLPolyDataReader)
    strain = bodies.GetFieldData().GetArray("axial_strain").GetValue(0)

    # Displacement magnitude as the colour, radius as the glyph's scale.
    pd = bodies.GetPointData()
    disp = pd.GetArray("displacement")
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    mag = vtkDoubleArray()
    mag.SetName("displacement_mm")
    for i in range(bodies.GetNumberOfPoints()):
        d = disp.GetTuple3(i)
        mag.InsertNextValue(1e3 * (d[0] ** 2 + d[1] ** 2) ** 0.5)
    pd.AddArray(mag)
    pd.SetActiveScalars("radius")

    disk = vtkRegularPolygonSource()
    disk.SetNumberOfSides(24)
    disk.SetRadius(1.0)

    renderer = vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    lut = vtkLookupTable()
    lut.SetHueRange(0.667, 0.0)
    lut.Build()
    for kind, coloured in ((0, True), (1, False)):
        sel = vtkThreshold()
        sel.SetInputData(bodies)
        sel.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "kind")
        sel.SetLowerThreshold(kind - 0.5)
        sel.SetUpperThreshold(kind + 0.5)
        geo = vtkGeometryFilter()
        geo.SetInputConnection(sel.GetOutputPort())
        geo.Update()
        g = geo.GetOutput()
        g.GetPointData().SetActiveScalars("radius")
        glyph = vtkGlyph3D()
        glyph.SetInputData(g)
        glyph.SetSourceConnection(disk.GetOutputPort())
        glyph.SetScaleModeToScaleByScalar()
        glyph.SetColorModeToColorByScalar()
        glyph.Update()
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(glyph.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        if coloured:
            glyph.GetOutput().GetPointData().SetActiveScalars("displacement_mm")
            mapper.SetScalarModeToUsePointFieldData()
            mapper.SelectColorArray("displacement_mm")
            rng = mag.GetRange()
            mapper.SetScalarRange(rng)
            mapper.SetLookupTable(lut)
            bar = vtkScalarBarActor()
            bar.SetLookupTable(lut)
            bar.SetTitle("displacement (mm)")
            bar.GetTitleTextProperty().SetColor(0, 0, 0)
            bar.GetLabelTextProperty().SetColor(0, 0, 0)
            bar.SetWidth(0.08)
            bar.SetPosition(0.88, 0.1)
            renderer.AddActor2D(bar)
        else:
            mapper.ScalarVisibilityOff()
            actor.GetProperty().SetColor(0.6, 0.6, 0.6)
        renderer.AddActor(actor)

    # Contacts: lines, width by normal force (four classes), dark red, above the disks.
    fn = contacts.GetCellData().GetArray("normal_force")
    fmax = max(fn.GetRange()[1], 1e-12)
    for lo, width in ((0.25, 1.0), (0.5, 2.0), (0.75, 3.5), (1.0, 5.0)):
        sel = vtkThreshold()
        sel.SetInputData(contacts)
        sel.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "normal_force")
        sel.SetLowerThreshold((lo - 0.25) * fmax)
        sel.SetUpperThreshold(lo * fmax)
        geo = vtkGeometryFilter()
        geo.SetInputConnection(sel.GetOutputPort())
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(geo.GetOutputPort())
        mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(0.45, 0.0, 0.0)
        actor.GetProperty().SetLineWidth(width)
        actor.SetPosition(0, 0, 1e-4)
        renderer.AddActor(actor)
    wm = vtkPolyDataMapper()
    wm.SetInputData(walls)
    wm.ScalarVisibilityOff()
    wa = vtkActor()
    wa.SetMapper(wm)
    wa.GetProperty().SetColor(0, 0, 0)
    wa.GetProperty().SetLineWidth(4)
    renderer.AddActor(wa)

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(700, 1000)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Zoom(1.35)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print(f"vtk_picture.py: frame {index} (axial strain {100 * strain:.2f}%) -> {out}")


main()
