"""Mesh a real scan with voxel planes, print what it measured, show it in Open3D if present.

    python crates/mb-python/python/examples/mesh_real_cloud.py [PATH] [--voxel-size S] [--no-view]

PATH defaults to the 3DTK sample (../shared/data/3dtk-sample beside the workspace): three
terrestrial laser scans with poses, each meshed from its own sensor origin.
"""

import argparse
import pathlib
import sys
import time

import meshbench

ROOT = pathlib.Path(__file__).resolve().parents[4]
DEFAULT = ROOT.parent / "shared" / "data" / "3dtk-sample"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("path", nargs="?", default=str(DEFAULT), help="a cloud file or 3DTK folder")
    parser.add_argument("--voxel-size", type=float, default=0.1, help="metres (default 0.1)")
    parser.add_argument("--no-view", action="store_true", help="do not open the Open3D viewer")
    args = parser.parse_args()
    if not pathlib.Path(args.path).exists():
        sys.exit(f"{args.path} does not exist: give a point-cloud file or a 3DTK scan folder")

    cloud = meshbench.read(args.path)
    print(f"read {cloud}: {len(cloud.scans)} scan(s), format {cloud.format}")
    t0 = time.perf_counter()
    mesh = meshbench.mesh(cloud, voxel_size=args.voxel_size)
    elapsed = time.perf_counter() - t0
    print(f"{mesh} in {elapsed:.3f} s; phases: "
          + ", ".join(f"{k} {v:.3f} s" for k, v in mesh.timings.items()))
    metrics = meshbench.evaluate(mesh, cloud, voxel_size=args.voxel_size, mesh_samples=100_000)
    print(f"point-to-surface mean {metrics['p2s_mean']:.4f} m, p95 {metrics['p2s_p95']:.4f} m, "
          f"coverage {metrics['coverage']:.3f}, {metrics['compression_bytes']:.1f}x smaller")
    assert len(mesh.triangles) > 0 and metrics["coverage"] > 0.5

    if args.no_view:
        return
    try:
        import open3d as o3d
    except ImportError:
        print("Open3D is not installed (pip install open3d): not showing the mesh")
        return
    o3d_mesh = mesh.to_open3d()
    o3d_mesh.compute_vertex_normals()
    o3d.visualization.draw_geometries([o3d_mesh], window_name=f"meshbench: {args.path}")


if __name__ == "__main__":
    main()
