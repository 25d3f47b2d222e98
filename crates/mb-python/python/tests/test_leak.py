"""No leak: RSS stays flat over 1,000 calls (resident pages from /proc/self/statm)."""

import os
import pathlib

import numpy as np
import pytest

import meshbench
from conftest import tilted_plane

STATM = pathlib.Path("/proc/self/statm")


def rss_bytes():
    return int(STATM.read_text().split()[1]) * os.sysconf("SC_PAGE_SIZE")


@pytest.mark.skipif(not STATM.exists(), reason="/proc/self/statm is Linux only")
def test_rss_flat_over_a_thousand_calls():
    points = tilted_plane(20_000)
    vmap = meshbench.VoxelMap(0.1)

    def one_round(i):
        m = meshbench.mesh(points, voxel_size=0.1)
        _ = m.vertices.sum(), m.face_scalars["planarity"].mean()
        sid = vmap.insert(points + (i % 3) * 0.01, (1, 1, 3))
        d = vmap.update()
        _ = d.changed.vertices, d.deleted
        vmap.remove(sid)
        try:
            meshbench.mesh(np.zeros((3, 2)), voxel_size=0.1)
        except ValueError:
            pass

    for i in range(100):  # warm-up: pools, caches, allocator arenas
        one_round(i)
    before = rss_bytes()
    for i in range(1_000):
        one_round(i)
    grown = rss_bytes() - before
    # One round allocates about 10 MB; a leak of even 1% of it would add 100 MB.
    assert grown < 20 * 2**20, f"RSS grew by {grown / 2**20:.1f} MiB over 1,000 calls"
