#!/usr/bin/env python3
"""meshbench's VTK peers: a distance field from the points, contoured by marching cubes.

  vtk_runner.py unsigned-distance INPUT.ply OUTPUT.ply --cell H [--iso L] [--radius R]
      vtkUnsignedDistance (distance to the nearest point, computed within R, default 2H) on a
      grid of spacing H, vtkMarchingCubes at iso L (default 0.85 H): a two-sided shell around
      the points, the paper's marching-cubes baseline.
  vtk_runner.py signed-distance INPUT.ply OUTPUT.ply --cell H [--k K] [--radius R]
      vtkPCANormalEstimation over the K nearest points (default 10), each normal flipped
      towards its point's sensor, vtkSignedDistance within R (default 2H) on a grid of spacing
      H, vtkExtractSurface (marching cubes that leaves cells the radius did not reach empty).
Common options: --threads N (vtkSMPTools), --repeats N, --budget S, --pad P (grid cells added
around the points' box, default 2), --max-voxels V (refuse larger grids, default 1.5e8).
Timed: the VTK pipeline's Update() calls and the normal flip; copies between numpy and VTK
before and after are not.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peer_common  # noqa: E402
import vtk  # noqa: E402
from vtk.util import numpy_support  # noqa: E402


def polydata(points, normals=None):
    pts = vtk.vtkPoints()
    pts.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=1))
    data = vtk.vtkPolyData()
    data.SetPoints(pts)
    if normals is not None:
        array = numpy_support.numpy_to_vtk(np.ascontiguousarray(normals, dtype=np.float32), deep=1)
        array.SetName("Normals")
        data.GetPointData().SetNormals(array)
    return data


def triangles_of(output):
    n = output.GetNumberOfPoints()
    vertices = numpy_support.vtk_to_numpy(output.GetPoints().GetData()) if n else np.zeros((0, 3))
    cells = output.GetPolys()
    if cells.GetNumberOfCells() == 0:
        return vertices, np.zeros((0, 3), np.int64)
    offsets = numpy_support.vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64)
    ids = numpy_support.vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64)
    if np.all(np.diff(offsets) == 3):
        return vertices, ids.reshape(-1, 3)
    fans = [(ids[a], ids[m], ids[m + 1]) for a, b in zip(offsets[:-1], offsets[1:]) for m in range(a + 1, b - 1)]
    return vertices, np.array(fans, np.int64).reshape(-1, 3)


def grid(points, h, pad, max_voxels):
    lo = points.min(axis=0) - pad * h
    dims = np.ceil((points.max(axis=0) + pad * h - lo) / h).astype(int) + 1
    voxels = float(np.prod(dims))
    if voxels > max_voxels:
        sys.exit("the grid would have %s = %.3g voxels (over --max-voxels %.3g); use a larger voxel size"
                 % (" x ".join(map(str, dims)), voxels, max_voxels))
    hi = lo + (dims - 1) * h
    return dims.tolist(), [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]]


def main():
    options = peer_common.Options(sys.argv, ["unsigned-distance", "signed-distance"])
    h = options.number("cell")
    radius = options.number("radius", 2.0 * h)
    threads = options.integer("threads", 1)
    vtk.vtkSMPTools.Initialize(threads)
    pad = options.integer("pad", 2)
    max_voxels = options.number("max-voxels", 1.5e8)
    library = "VTK " + vtk.vtkVersion.GetVTKVersion()

    if options.method == "unsigned-distance":
        iso = options.number("iso", 0.85 * h)

        def mesh_once(points, sensors, timer):
            dims, bounds = grid(points, h, pad, max_voxels)
            source = polydata(points)
            timer(None)
            distance = vtk.vtkUnsignedDistance()
            distance.SetInputData(source)
            distance.SetRadius(radius)
            distance.SetDimensions(*dims)
            distance.SetBounds(*bounds)
            distance.AdjustBoundsOff()
            distance.CappingOff()
            contour = vtk.vtkMarchingCubes()
            contour.SetInputConnection(distance.GetOutputPort())
            contour.SetValue(0, iso)
            contour.ComputeNormalsOff()
            contour.ComputeGradientsOff()
            contour.ComputeScalarsOff()
            contour.Update()
            timer("mesh")
            vertices, triangles = triangles_of(contour.GetOutput())
            return vertices, triangles, dict(cell=h, grid=dims, radius=radius, iso=iso, threads=threads,
                                             contour="vtkMarchingCubes")
    else:
        k = options.integer("k", 10)

        def mesh_once(points, sensors, timer):
            dims, bounds = grid(points, h, pad, max_voxels)
            source = polydata(points)
            timer(None)
            estimation = vtk.vtkPCANormalEstimation()
            estimation.SetInputData(source)
            estimation.SetSampleSize(k)
            estimation.SetNormalOrientationToAsComputed()
            estimation.Update()
            normals = numpy_support.vtk_to_numpy(estimation.GetOutput().GetPointData().GetNormals()).astype(np.float64)
            normals = peer_common.towards_sensors(points, sensors, normals)
            oriented = polydata(points, normals)
            timer("normals")
            distance = vtk.vtkSignedDistance()
            distance.SetInputData(oriented)
            distance.SetRadius(radius)
            distance.SetDimensions(*dims)
            distance.SetBounds(*bounds)
            surface = vtk.vtkExtractSurface()
            surface.SetInputConnection(distance.GetOutputPort())
            surface.SetRadius(radius)
            surface.HoleFillingOff()
            surface.ComputeNormalsOff()
            surface.ComputeGradientsOff()
            surface.Update()
            timer("mesh")
            vertices, triangles = triangles_of(surface.GetOutput())
            return vertices, triangles, dict(cell=h, grid=dims, radius=radius, normal_k=k, threads=threads,
                                             contour="vtkExtractSurface")

    peer_common.run(options, library, mesh_once)


if __name__ == "__main__":
    main()
