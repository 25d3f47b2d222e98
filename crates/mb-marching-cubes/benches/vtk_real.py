#!/usr/bin/env python3
"""Mesh-step time of `meshbench mesh --method marching-cubes` (unsigned field) against VTK 9's
vtkUnsignedDistance + vtkMarchingCubes (the peer `mesh_vtk.py vtk_udist`) on the real clouds,
same points, grid spacing H and iso 0.5 H (the peer's default). Runs are interleaved (VTK, ours
at 2 threads, ours at 1 thread, per cloud, per repeat) and the medians reported.

usage: vtk_real.py [--reps N] [--only NAME,...] [--keep DIR] [--no-vtk]
env:   MESHBENCH (default target/release/meshbench), PEERS (default /work/peers-build),
       POINTS (directory with NAME/points.ply, default /work/tmp/real/baseline),
       BEFORE (optional: an older meshbench binary, also timed at 2 threads in the same rounds)
Ours: the `in X s` of meshbench's report (the sum of the mesher's phases: file I/O excluded).
VTK: the peer's `mesh_s` (the pipeline's Update() only). --keep DIR writes ours' meshes to
DIR/NAME.ply (at 2 threads) for byte comparison across builds.
"""
import json, os, re, statistics, subprocess, sys

CLOUDS = [('3dtk', 0.2), ('kitti', 0.5), ('sunrgbd', 0.1), ('five_people', 0.05),
          ('frame_814', 0.01), ('frame_068', 0.01), ('frame_332', 0.01),
          ('lone_star', 0.2), ('crop_4_6', 2.0)]
MB = os.environ.get('MESHBENCH', 'target/release/meshbench')
BEFORE = os.environ.get('BEFORE')
PEERS = os.environ.get('PEERS', '/work/peers-build')
POINTS = os.environ.get('POINTS', '/work/tmp/real/baseline')
args = sys.argv[1:]
reps = int(args[args.index('--reps') + 1]) if '--reps' in args else 3
only = args[args.index('--only') + 1].split(',') if '--only' in args else None
keep = args[args.index('--keep') + 1] if '--keep' in args else None
vtk = '--no-vtk' not in args
tmp = '/tmp/mb_mc_vtk_real'
os.makedirs(tmp, exist_ok=True)


def ours(pts, h, threads, out, binary=MB):
    r = subprocess.run([binary, 'mesh', pts, '-o', out, '--method', 'marching-cubes',
                        '--voxel-size', str(h), '--iso', repr(0.5 * h), '--threads', str(threads)],
                       capture_output=True, text=True)
    m = re.search(r'(\d+) triangles in ([0-9.]+) s \(([^)]*)\)', r.stderr)
    if r.returncode or not m:
        sys.exit('meshbench failed on %s: %s' % (pts, r.stderr[-800:]))
    return float(m.group(2)), int(m.group(1)), m.group(3)


def peer(pts, h):
    r = subprocess.run([PEERS + '/py', PEERS + '/mesh_vtk.py', 'vtk_udist', pts, tmp + '/vtk.ply',
                        '--cell', str(h)], capture_output=True, text=True)
    line = [l for l in r.stdout.splitlines() if l.startswith('PEER_RESULT')]
    if not line:
        sys.exit('VTK peer failed on %s: %s' % (pts, r.stderr[-800:]))
    j = json.loads(line[0].split(' ', 1)[1])
    return j['mesh_s'], j.get('out_triangles')


times = {}
for rep in range(reps):
    for name, h in CLOUDS:
        if only and name not in only:
            continue
        pts = '%s/%s/points.ply' % (POINTS, name)
        t = times.setdefault(name, {'vtk': [], 'o2': [], 'o1': [], 'b2': []})
        if vtk:
            s, t['vtk_tris'] = peer(pts, h)
            t['vtk'].append(s)
        out = ('%s/%s.ply' % (keep, name)) if keep else tmp + '/ours.ply'
        s, t['tris'], t['phases'] = ours(pts, h, 2, out)
        t['o2'].append(s)
        t['o1'].append(ours(pts, h, 1, tmp + '/ours1.ply')[0])
        if BEFORE:
            t['b2'].append(ours(pts, h, 2, tmp + '/before.ply', BEFORE)[0])
print('load: %s (1, 5, 15 min) at the end; %d rounds' % (open('/proc/loadavg').read().strip(), reps))
print('| cloud | H (m) | points | VTK s | ours s (2 thr) | ours/VTK | ours s (1 thr) | ours1/VTK | tris ours / VTK |%s'
      % (' before s (2 thr) |' if BEFORE else ''))
print('|---|---:|---:|---:|---:|---:|---:|---:|---:|%s' % ('---:|' if BEFORE else ''))
for name, h in CLOUDS:
    if name not in times:
        continue
    t = times[name]
    with open('%s/%s/points.ply' % (POINTS, name), 'rb') as f:
        n = int(re.search(rb'element vertex (\d+)', f.read(400)).group(1))
    v = statistics.median(t['vtk']) if t['vtk'] else float('nan')
    o2, o1 = statistics.median(t['o2']), statistics.median(t['o1'])
    before = (' %.3f |' % statistics.median(t['b2'])) if t['b2'] else ''
    print('| %s | %g | %d | %.3f | %.3f | %.2f | %.3f | %.2f | %s / %s |%s' % (
        name, h, n, v, o2, o2 / v, o1, o1 / v, t['tris'], t.get('vtk_tris'), before))
    print('  phases (last 2-thread run): %s' % t['phases'], file=sys.stderr)
