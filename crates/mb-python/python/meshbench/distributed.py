"""Meshing surveys larger than a machine on Dask: tiles of a voxel-planes map, meshed apart.

``mesh_tiles(files, out_dir, voxel_size)`` distributes a list of inputs (LAS/LAZ tiles, PLY,
PCD, XYZ, 3DTK folders) over the workers of a ``dask.distributed`` client:

1. one task per input streams it chunk by chunk into a voxel map (``VoxelMap.insert_file``,
   all inputs in the first input's local frame) and cuts the map into tiles
   (``VoxelMap.split_tiles``: each voxel goes to its own tile and to every tile whose halo
   holds it — one block of 8 voxels, ``VoxelMap.halo_blocks``);
2. as each input's pieces come in (in input order), each is added to its tile's running
   sum by a task (``VoxelMap.merged``: exact sums, so the grouping does not matter) and the
   input's map is let go, so a worker holds its tiles' sums and the inputs in flight (one
   more than the workers), not every input's map;
3. per tile, an owner task adds the inputs' global sums to the tile's sum, meshes the tile
   (``VoxelMap.mesh_tile``: exactly the single-process mesh's polygons in the tile) and
   writes ``tile_I_J_K.ply`` (or ``.glb``, ``.obj``, ``.vpz``) atomically with a sidecar
   ``tile_I_J_K.json`` (the inputs' digest, the mesh's SHA-256);
4. ``index.json`` (bounds, voxel/point/triangle counts and map bytes per tile, the inputs
   with their sizes, the parameters, ``"complete": true``) is written last.

Every task is a pure function of its arguments, so when a worker dies Dask recomputes what
it held and the result is the same bytes. A bad input stops the run with
:class:`InputError` naming the file, and the index then says ``"complete": false``. A rerun
with the same inputs and parameters keeps the tiles whose sidecar matches (same digest, file
present with that checksum) and meshes only the others.

The same code runs on a ``LocalCluster`` and on any Dask cluster — pass its ``Client``
(``dask_jobqueue.SLURMCluster``, ``dask_kubernetes``' ``KubeCluster``, ...); the inputs and
``out_dir`` must then be on storage every worker sees (a shared file system).
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from typing import Any, Dict, List, Optional, Sequence, Tuple

from ._native import VoxelMap
from . import read_chunks

__all__ = ["InputError", "mesh_tiles"]

Tile = Tuple[int, int, int]

#: Points per chunk read by the ingest tasks.
CHUNK_POINTS = 1 << 20
#: The index's format version.
INDEX_VERSION = 1
#: The priority of the small tasks on an input's map (its summary, pieces, sums): above the
#: reads queued ahead, which Dask would otherwise run first (earlier submissions go first),
#: so a worker's next free slot takes them and the client is not kept waiting for a summary
#: behind another input's read.
SMALL_FIRST = 10


class InputError(RuntimeError):
    """An input could not be read or ingested; the message names the file."""


def _atomic_write(path: str, data: bytes) -> None:
    """Write ``data`` to ``path`` completely or not at all (temporary file, fsync, rename)."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def _write_json(path: str, doc: Any) -> None:
    _atomic_write(path, (json.dumps(doc, indent=1, sort_keys=True) + "\n").encode())


def _sha256(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _first_chunk(path: str, read_options: Dict[str, Any], shift):
    for chunk in read_chunks(path, 1, shift=shift, **read_options):
        return chunk
    return None


def _local_origin(files: Sequence[str], read_options: Dict[str, Any]):
    """The run's local origin and georef offset: those :func:`meshbench.read` gives the first
    input with a point (the shift decided by its first point, zero below 100 km; the offset
    adds a PLY georef comment). Every input is read in that frame."""
    for f in files:
        auto = _first_chunk(f, read_options, None)
        if auto is None:
            continue
        plain = _first_chunk(f, read_options, (0.0, 0.0, 0.0))
        shift = tuple(float(v) for v in auto.georef_offset - plain.georef_offset)
        return shift, tuple(float(v) for v in auto.georef_offset)
    raise InputError(f"no input has a point: {list(files)}")


def _ingest(
    path: str,
    voxel_size: float,
    params: Dict[str, Any],
    shift: Tuple[float, float, float],
    chunk_points: int,
    tile_blocks: int,
    halo: int,
    read_options: Dict[str, Any],
) -> Dict[str, Any]:
    """Read one input into a map and cut it into tiles (a task)."""
    try:
        m = VoxelMap(voxel_size, **params)
        m.insert_file(path, chunk_points, shift=shift, **read_options)
        return {
            "path": path,
            "bytes": os.path.getsize(path) if os.path.isfile(path) else _folder_bytes(path),
            "points": m.point_count,
            "voxels": len(m),
            "own_tiles": [tuple(t["tile"]) for t in m.tiles(tile_blocks)],
            "pieces": m.split_tiles(tile_blocks, halo),
            "global": m.global_part(),
        }
    except Exception as e:  # the message must name the file whatever failed
        raise InputError(f"{path}: {e}") from e


def _folder_bytes(path: str) -> int:
    return sum(
        os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(path) for f in fs
    )


def _summary(ingested: Dict[str, Any]) -> Dict[str, Any]:
    """What the client needs of an ingest result (small): its counts, the tiles with a voxel
    of it, the tiles it has a piece for (halos included)."""
    out = {k: v for k, v in ingested.items() if k not in ("pieces", "global")}
    out["pieces"] = sorted(ingested["pieces"])
    return out


def _piece(ingested: Dict[str, Any], tile: Tile) -> VoxelMap:
    """One tile's piece of an ingest result (runs where the result is)."""
    return ingested["pieces"][tile]


def _global(ingested: Dict[str, Any]) -> VoxelMap:
    return ingested["global"]


def _accumulate(running: Optional[VoxelMap], piece: VoxelMap) -> VoxelMap:
    """A tile's pieces so far with one more (a task; a new map, the inputs left as they are:
    Dask may hand them to a retry)."""
    return piece if running is None else running.merged(piece)


def _merge_globals(params: Dict[str, Any], *parts: VoxelMap) -> bytes:
    """The inputs' global sums added, as map bytes (small: no voxels)."""
    # A fresh map: the parts are task results Dask may hand to another task or recompute.
    out = VoxelMap.from_bytes(parts[0].to_bytes(), **params)
    for p in parts[1:]:
        out.merge(p)
    return out.to_bytes()


def _tile_name(tile: Tile, fmt: str) -> str:
    return "tile_{}_{}_{}.{}".format(*tile, fmt)


def _mesh_owner(
    tile: Tile,
    tile_blocks: int,
    out_dir: str,
    fmt: str,
    digest: str,
    georef_offset: Tuple[float, float, float],
    params: Dict[str, Any],
    globals_: bytes,
    *pieces: VoxelMap,
) -> Dict[str, Any]:
    """Merge a tile's pieces at its owner, mesh the tile, write it and its sidecar (a task)."""
    # Merged into a fresh map: the pieces are task results that must stay as they are (Dask
    # may pass the same object to a retry of this task).
    owner = VoxelMap.from_bytes(globals_, **params)
    for p in pieces:
        owner.merge(p)
    mesh = owner.mesh_tile(tile, tile_blocks)
    mesh.georef_offset = list(georef_offset)
    name = _tile_name(tile, fmt)
    path = os.path.join(out_dir, name)
    if fmt == "vpz":
        _atomic_write(path, owner.compact_tile(tile, tile_blocks, tuple(georef_offset)))
    else:
        mesh.write(path)
    info = [t for t in owner.tiles(tile_blocks) if tuple(t["tile"]) == tuple(tile)]
    bounds = info[0]["bounds"] if info else None
    entry = {
        "tile": list(tile),
        "file": name,
        "bounds": {"min": list(bounds[0]), "max": list(bounds[1])} if bounds else None,
        "voxels": info[0]["voxels"] if info else 0,
        # The tile's own points (the owner's map counts its halo's too).
        "points": info[0]["points"] if info else 0,
        "triangles": int(len(mesh.triangles)),
        # The owner's map (the tile and its halo): what meshing the tile held.
        "map_bytes": owner.map_bytes,
        "sha256": _sha256(path),
    }
    _write_json(os.path.join(out_dir, _tile_name(tile, "json")), {"digest": digest, **entry})
    return entry


def _done_tile(out_dir: str, tile: Tile, fmt: str, digest: str) -> Optional[Dict[str, Any]]:
    """The sidecar of a tile an earlier run finished with the same inputs, if its mesh is intact."""
    side = os.path.join(out_dir, _tile_name(tile, "json"))
    try:
        with open(side) as f:
            entry = json.load(f)
        if entry.pop("digest") != digest:
            return None
        if _sha256(os.path.join(out_dir, entry["file"])) != entry["sha256"]:
            return None
        return entry
    except (OSError, ValueError, KeyError):
        return None


def _inputs_digest(files: Sequence[str], run: Dict[str, Any]) -> str:
    """A digest of everything a tile's mesh depends on: the inputs (path, size, mtime) and the
    run's parameters."""
    h = hashlib.sha256(json.dumps(run, sort_keys=True).encode())
    for f in files:
        st = os.stat(f)
        h.update(json.dumps([os.path.abspath(f), st.st_size, st.st_mtime_ns]).encode())
    return h.hexdigest()


def _ingest_into_tiles(client, files, to_read, wanted, token, ingest_args):
    """Read the inputs `to_read` and add their pieces to running sums per tile (only the
    tiles in `wanted`, or every tile when it is None). Returns the futures of the sums by
    tile, the ingests' summaries by input and the futures of their global parts.

    One input more than the workers is read at a time; each input's pieces are added in input
    order (so every run adds the same sums in the same order), and the client then lets go of
    the input's map, which Dask frees once its pieces are added."""
    workers = max(len(client.scheduler_info().get("workers", {})), 1)
    ahead = workers + 1
    ingests: Dict[int, Any] = {}

    def submit(pos: int) -> None:
        if pos < len(to_read):
            i = to_read[pos]
            ingests[i] = client.submit(
                _ingest, files[i], *ingest_args, key=f"meshbench-ingest-{i}-{token}", pure=False
            )

    for pos in range(ahead):
        submit(pos)
    sums: Dict[Tile, Any] = {}
    summaries: Dict[int, Dict[str, Any]] = {}
    global_parts = []
    for pos, i in enumerate(to_read):
        done = ingests.pop(i)
        summaries[i] = client.submit(
            _summary, done, key=f"meshbench-summary-{i}-{token}", priority=SMALL_FIRST
        ).result()
        for tile in map(tuple, summaries[i]["pieces"]):
            if wanted is not None and tile not in wanted:
                continue
            piece = client.submit(_piece, done, tile, priority=SMALL_FIRST)
            sums[tile] = client.submit(
                _accumulate,
                sums.get(tile),
                piece,
                key="meshbench-sum-{}_{}_{}-{}-{}".format(*tile, i, token),
                priority=SMALL_FIRST,
            )
        global_parts.append(client.submit(_global, done, priority=SMALL_FIRST))
        del done
        submit(pos + ahead)
    return sums, summaries, global_parts


def mesh_tiles(
    files: Sequence[os.PathLike | str],
    out_dir: os.PathLike | str,
    voxel_size: float,
    client=None,
    tile_blocks: int = 16,
    format: str = "ply",
    chunk_points: int = CHUNK_POINTS,
    read_options: Optional[Dict[str, Any]] = None,
    **params: Any,
) -> Dict[str, Any]:
    """Mesh ``files`` as one ensemble into one mesh per tile on a Dask cluster (see the module
    doc); returns the index (also written to ``out_dir/index.json``).

    ``client`` is a ``dask.distributed.Client`` (default: the current one, or a new
    ``LocalCluster``'s). ``tile_blocks`` is the tile edge in blocks of 8 voxels (16 at 0.1 m:
    12.8 m tiles). ``format`` is ``"ply"`` (binary), ``"glb"`` (glTF binary) or ``"obj"``,
    written by the command line's writers, or ``"vpz"``, the compact map file of the tile's
    planes (``VoxelMap.compact_tile``; the index still counts the mesh's triangles). ``params`` are the voxel-planes
    parameters (``window``, ``fill``, ...), ``read_options`` those of :func:`meshbench.read`.
    The union of the tile meshes is the mesh one process makes of all inputs, polygon for
    polygon.
    """
    from dask.distributed import Client, default_client

    if format not in ("ply", "glb", "obj", "vpz"):
        raise ValueError(f"format must be 'ply', 'glb', 'obj' or 'vpz', not {format!r}")
    files = [os.fspath(f) for f in files]
    if not files:
        raise ValueError("mesh_tiles: give at least one input file")
    out_dir = os.fspath(out_dir)
    os.makedirs(out_dir, exist_ok=True)
    read_options = dict(read_options or {})
    # Check the parameters here, before any task: a bad one fails with the command line's message.
    halo = VoxelMap(voxel_size, **params).halo_blocks
    index_path = os.path.join(out_dir, "index.json")
    run = {
        "voxel_size": voxel_size,
        "tile_blocks": tile_blocks,
        "halo_blocks": halo,
        "format": format,
        "params": {k: params[k] for k in sorted(params)},
        "read_options": read_options,
    }
    for f in files:
        if not os.path.exists(f):
            _write_json(index_path, {"version": INDEX_VERSION, "complete": False, **run})
            raise InputError(f"{f}: no such file or folder")
    digest = _inputs_digest(files, run)
    # No index of an earlier run may claim completeness while this one runs (its plan is
    # kept when it is this run's).
    earlier = _earlier_plan(index_path, digest)
    reset = {"version": INDEX_VERSION, "complete": False, **run}
    _write_json(index_path, {**reset, "plan": earlier} if earlier else reset)
    try:
        shift, georef = _local_origin(files, read_options)
    except InputError:
        raise
    except Exception as e:
        raise InputError(f"{files[0]}: {e}") from e

    if client is None:
        try:
            client = default_client()
        except ValueError:
            client = Client(processes=True)
    # Task keys: this run's (the same inputs into another folder are another run).
    token = hashlib.sha256((digest + os.path.abspath(out_dir)).encode()).hexdigest()[:16]
    plan = _earlier_plan(index_path, digest)
    if plan is None:
        # The first run reads every input and keeps the pieces of every tile.
        to_read, wanted = list(range(len(files))), None
    else:
        # A rerun reads only the inputs of the tiles an earlier run did not finish.
        missing = {
            tuple(t)
            for t, _ in plan["holders"]
            if _done_tile(out_dir, tuple(t), format, digest) is None
        }
        to_read = sorted({i for t, h in plan["holders"] if tuple(t) in missing for i in h})
        wanted = missing
    sums, summaries, global_parts = _ingest_into_tiles(
        client, files, to_read, wanted, token,
        (voxel_size, params, shift, chunk_points, tile_blocks, halo, read_options),
    )
    if plan is None:
        globals_ = client.submit(
            _merge_globals, params, *global_parts, key=f"meshbench-globals-{token}"
        ).result()
        own = sorted({tuple(t) for s in summaries.values() for t in s["own_tiles"]})
        holders = {
            t: [i for i in to_read if t in {tuple(p) for p in summaries[i]["pieces"]}]
            for t in own
        }
        plan = {
            "digest": digest,
            "inputs": [
                {"path": summaries[i]["path"], "bytes": summaries[i]["bytes"],
                 "points": summaries[i]["points"]}
                for i in to_read
            ],
            "holders": [[list(t), h] for t, h in holders.items()],
            "globals": globals_.hex(),
        }
        # The plan lets a rerun after an interruption read only what the missing tiles need.
        _write_json(index_path, {"version": INDEX_VERSION, "complete": False, **run, "plan": plan})
    holders = {tuple(t): h for t, h in plan["holders"]}
    globals_ = bytes.fromhex(plan["globals"])
    entries: Dict[Tile, Dict[str, Any]] = {}
    owners = {}
    for tile in sorted(holders):
        done = _done_tile(out_dir, tile, format, digest)
        if done is not None:
            entries[tile] = done
            continue
        owners[tile] = client.submit(
            _mesh_owner,
            tile,
            tile_blocks,
            out_dir,
            format,
            digest,
            georef,
            params,
            globals_,
            sums[tile],
            key="meshbench-tile-{}_{}_{}-{}".format(*tile, token),
            pure=False,
        )
    del sums
    for tile, entry in zip(owners, client.gather(list(owners.values()))):
        entries[tile] = entry
    tiles = [entries[t] for t in sorted(entries)]
    index = {
        "version": INDEX_VERSION,
        "complete": True,
        **run,
        "georef_offset": list(georef),
        "inputs": plan["inputs"],
        "tiles": tiles,
        "points": sum(i["points"] for i in plan["inputs"]),
        "voxels": sum(e["voxels"] for e in tiles),
        "triangles": sum(e["triangles"] for e in tiles),
        "this_run": {
            "read": sorted(files[i] for i in to_read),
            "meshed_tiles": [list(t) for t in owners],
        },
        "plan": plan,
    }
    _write_json(index_path, index)
    return index


def _earlier_plan(index_path: str, digest: str) -> Optional[Dict[str, Any]]:
    """The plan an earlier run with the same inputs and parameters recorded, if any."""
    try:
        with open(index_path) as f:
            plan = json.load(f).get("plan")
        return plan if plan and plan.get("digest") == digest else None
    except (OSError, ValueError, AttributeError):
        return None
