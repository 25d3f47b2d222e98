"""Ctrl-C during a long call raises KeyboardInterrupt promptly."""

import _thread
import signal
import threading
import time

import pytest

import meshbench
from conftest import tilted_plane


def test_ctrl_c_interrupts_a_long_mesh():
    # A process started in the background (`cmd &`, as CI may run us) inherits SIGINT ignored,
    # and then Python installs no handler and a simulated Ctrl-C does nothing: install
    # Python's own handler for this test, as an interactive session has it.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        _interrupt_a_long_mesh()
    finally:
        signal.signal(signal.SIGINT, previous)


def _interrupt_a_long_mesh():
    points = tilted_plane(400_000, seed=5)
    t0 = time.perf_counter()
    meshbench.mesh(points[:100_000], "greedy-projection", voxel_size=0.01)
    quarter = time.perf_counter() - t0  # a quarter of the cloud: the full call takes longer
    timer = threading.Timer(0.2, _thread.interrupt_main)
    timer.start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        meshbench.mesh(points, "greedy-projection", voxel_size=0.01)
    waited = time.perf_counter() - t0
    timer.join()
    assert waited < max(0.2 + 0.5, quarter), f"interrupt took {waited:.2f} s"
    # The module still works afterwards.
    assert len(meshbench.mesh(points[:5_000], voxel_size=0.1).triangles) > 0
