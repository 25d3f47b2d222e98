"""Ctrl-C during a long call raises KeyboardInterrupt promptly."""

import _thread
import threading
import time

import pytest

import meshbench
from conftest import tilted_plane


def test_ctrl_c_interrupts_a_long_mesh():
    points = tilted_plane(400_000, seed=5)
    t0 = time.perf_counter()
    meshbench.mesh(points[:100_000], "greedy-projection", voxel_size=0.01)
    quarter = time.perf_counter() - t0  # a quarter of the cloud: the full call takes longer
    # Ctrl-C after 0.2 s, pressed again every 0.2 s until the call gives up (on a loaded
    # machine a simulated interrupt can land between two polls of the call and be taken by
    # the interpreter only at the next one; a user presses again the same way).
    done = threading.Event()

    def press():
        while not done.wait(0.2):
            _thread.interrupt_main()

    presser = threading.Thread(target=press)
    presser.start()
    t0 = time.perf_counter()
    try:
        with pytest.raises(KeyboardInterrupt):
            meshbench.mesh(points, "greedy-projection", voxel_size=0.01)
    finally:
        done.set()
        presser.join()
    waited = time.perf_counter() - t0
    assert waited < max(0.2 + 0.5, quarter), f"interrupt took {waited:.2f} s"
    # A press that landed after the call returned is still pending: take it here.
    try:
        time.sleep(0.05)
    except KeyboardInterrupt:
        pass
    # The module still works afterwards.
    assert len(meshbench.mesh(points[:5_000], voxel_size=0.1).triangles) > 0
