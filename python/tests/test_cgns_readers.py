# The CGNS output as other tools read it: cgnscheck (the CGNS library's checker) reports no
# error, and VTK's vtkCGNSReader (the reader ParaView opens .cgns files with) loads every
# zone with its points and fields and every fixed side as a boundary patch.
import re
import subprocess

import numpy as np
import pytest
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import segwave
from conftest import SOURCE_DIR

MESH1 = SOURCE_DIR / "cases" / "mesh1" / "mesh1.inp"  # 8 segments round an ellipse, East matched to West


@pytest.fixture
def mesh1_cgns(out_dir):
    grid = segwave.generate_grid(MESH1)
    n = grid.n_segments
    potential = [grid.x(s) + 2 * grid.y(s) for s in range(n)]
    grid.write_cgns(out_dir / "grid.cgns",
                    roles={"body": [(s, "south") for s in range(n)], "outer": [(s, "north") for s in range(n)]},
                    walls=[(s, "north") for s in range(n)], fields={"Potential": potential})
    return grid, out_dir / "grid.cgns", potential


def test_cgnscheck_reports_no_error(mesh1_cgns):
    grid, path, _ = mesh1_cgns
    r = subprocess.run(["cgnscheck", str(path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "checking complete" in r.stdout
    assert not re.search(r"^ERROR", r.stdout, re.MULTILINE), r.stdout
    # The warnings are the two expected kinds: each 1-to-1 donor range is the partner's first
    # interior line (the overlap), not a face; PointKind is the project's own field name.
    warnings = re.findall(r"WARNING:(.*)", r.stdout)
    assert warnings
    for w in warnings:
        assert re.fullmatch(r"\d+ elements are not boundary elements", w) or w == "not a CGNS data-name identifier", w
    interior = [w for w in warnings if "boundary elements" in w]
    assert len(interior) == 2 * grid.n_segments  # one per 1-to-1 record


def test_vtk_cgns_reader_loads_zones_fields_and_patches(mesh1_cgns):
    grid, path, potential = mesh1_cgns
    reader = vtk.vtkCGNSReader()
    reader.SetFileName(str(path))
    reader.UpdateInformation()
    families = sorted(reader.GetFamilyArrayName(i) for i in range(reader.GetNumberOfFamilyArrays()))
    assert families == ["body", "outer"]
    reader.EnableAllPointArrays()
    reader.SetLoadBndPatch(True)
    reader.Update()
    base = reader.GetOutput().GetBlock(0)
    assert reader.GetOutput().GetMetaData(0).Get(vtk.vtkCompositeDataSet.NAME()) == "segwave"
    assert base.GetNumberOfBlocks() == grid.n_segments
    for s in range(grid.n_segments):
        zone = base.GetBlock(s)
        assert base.GetMetaData(s).Get(vtk.vtkCompositeDataSet.NAME()) == f"segment{s + 1}"
        internal = zone.GetBlock(0)
        ni, nj = grid.shape(s)
        assert internal.GetDimensions() == (ni, nj, 1)
        pts = vtk_to_numpy(internal.GetPoints().GetData())
        assert np.array_equal(pts[:, 0], grid.x(s).ravel(order="F"))
        assert np.array_equal(pts[:, 1], grid.y(s).ravel(order="F"))
        assert np.array_equal(vtk_to_numpy(internal.GetPointData().GetArray("Potential")), potential[s].ravel(order="F"))
        assert np.array_equal(vtk_to_numpy(internal.GetPointData().GetArray("PointKind")),
                              grid.point_kinds(s).ravel(order="F"))
        patches = zone.GetBlock(1)
        names = {patches.GetMetaData(k).Get(vtk.vtkCompositeDataSet.NAME()): patches.GetBlock(k)
                 for k in range(patches.GetNumberOfBlocks())}
        assert sorted(names) == ["body", "outer"]
        body = vtk_to_numpy(names["body"].GetPoints().GetData())
        assert body.shape[0] == ni
        assert np.array_equal(body[:, 0], grid.x(s)[:, 0]) and np.array_equal(body[:, 1], grid.y(s)[:, 0])
