#!/usr/bin/env python3
"""meshbench's Open3D peer: screened Poisson reconstruction (Kazhdan & Hoppe 2013).

  open3d_runner.py poisson INPUT.ply OUTPUT.ply --cell H [--k K] [--depth D] [--scale S]
      PCA normals over the K nearest points (default 20), each flipped towards its point's
      sensor, then create_from_point_cloud_poisson(depth D, width 0, scale S = 1.1, no linear
      fit). D defaults to the smallest depth whose octree leaf, S x the largest extent / 2^D, is
      at most H. Poisson closes the surface, also where there are no points: vertices farther
      than --trim R (default 2 H; 0 keeps them all) from every input point are removed.
Common options: --threads N, --repeats N, --budget S.
Timed: normals, the flip, the reconstruction and the trim; copies in and out of Open3D are not.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peer_common  # noqa: E402
import open3d as o3d  # noqa: E402


def main():
    options = peer_common.Options(sys.argv, ["poisson"])
    h = options.number("cell")
    k = options.integer("k", 20)
    scale = options.number("scale", 1.1)
    threads = options.integer("threads", 1)
    trim = options.number("trim", 2.0 * h)
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)

    def mesh_once(points, sensors, timer):
        extent = float((points.max(axis=0) - points.min(axis=0)).max())
        depth = options.integer("depth", max(1, int(math.ceil(math.log2(max(scale * extent / h, 1.0))))))
        cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
        timer(None)
        cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(knn=k))
        normals = peer_common.towards_sensors(points, sensors, np.asarray(cloud.normals).copy())
        cloud.normals = o3d.utility.Vector3dVector(normals)
        timer("normals")
        mesh, _density = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(
            cloud, depth=depth, width=0, scale=scale, linear_fit=False, n_threads=threads)
        timer("mesh")
        if trim > 0:
            far = np.asarray(o3d.geometry.PointCloud(mesh.vertices).compute_point_cloud_distance(cloud)) > trim
            mesh.remove_vertices_by_mask(far)
            timer("trim")
        return (np.asarray(mesh.vertices), np.asarray(mesh.triangles),
                dict(cell=h, normal_k=k, depth=depth, scale=scale, leaf=scale * extent / 2 ** depth,
                     threads=threads, trim=trim))

    peer_common.run(options, "Open3D " + o3d.__version__, mesh_once)


if __name__ == "__main__":
    main()
