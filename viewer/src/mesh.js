// A mesh of the page: its glTF binary (mb-gltf: POSITION relative to the scene's origin,
// COLOR_0 in linear light, one `_NAME` float attribute per face scalar, the error as `_ERROR`)
// read by three.js's GLTFLoader and laid out three vertices per face, so that every per-face
// value colours its face alone; each face's flat normal is kept for its shading and the normal
// colour mode.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
// Decodes EXT_meshopt_compression (its WebAssembly travels inline: no fetch).
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';

// Where mb-gltf records the scalar name of each custom attribute (primitive extras).
const SCALAR_NAMES = 'meshbench_face_scalars';

const loader = new GLTFLoader();
loader.setMeshoptDecoder(MeshoptDecoder);

function toSrgbByte(linear) {
  const c = Math.min(Math.max(linear, 0), 1);
  return Math.round(255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055));
}

// The face layout of the first triangle mesh of GLB `buffer`: { geometry, faceNormals, attrs,
// triangles, meshopt }, attrs holding one value per face (`color`: three sRGB bytes per face),
// meshopt true when the GLB was coded with EXT_meshopt_compression.
export async function meshFromGlb(buffer, name) {
  const gltf = await new Promise((resolve, reject) => loader.parse(buffer, '', resolve, reject));
  let source = null;
  if (gltf.scene) gltf.scene.traverse((o) => { if (o.isMesh && !source) source = o.geometry; });
  if (!source) throw new Error(`${name}: the glTF holds no triangle mesh`);
  const used = gltf.parser.json.extensionsUsed || [];
  return { ...faceLayout(source, name), meshopt: used.includes('EXT_meshopt_compression') };
}

function faceLayout(g, name) {
  const pos = g.attributes.position;
  const nv = pos.count;
  const index = g.index ? g.index.array : null;
  const nt = Math.floor((index ? index.length : nv) / 3);
  const corner = (i) => (index ? index[i] : i);
  const p = new Float32Array(nt * 9);
  const faceNormals = new Float32Array(nt * 3);
  for (let t = 0; t < nt; t++) {
    const o = t * 9;
    for (let c = 0; c < 3; c++) {
      const v = corner(t * 3 + c);
      if (v >= nv) throw new Error(`${name}: triangle ${t} refers to vertex ${v} of ${nv}`);
      p[o + c * 3] = pos.getX(v);
      p[o + c * 3 + 1] = pos.getY(v);
      p[o + c * 3 + 2] = pos.getZ(v);
    }
    const ux = p[o + 3] - p[o], uy = p[o + 4] - p[o + 1], uz = p[o + 5] - p[o + 2];
    const wx = p[o + 6] - p[o], wy = p[o + 7] - p[o + 1], wz = p[o + 8] - p[o + 2];
    let nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    const len = Math.hypot(nx, ny, nz) || 1;
    nx /= len; ny /= len; nz /= len;
    faceNormals[t * 3] = nx; faceNormals[t * 3 + 1] = ny; faceNormals[t * 3 + 2] = nz;
  }
  // mb-gltf splits vertices where the faces' values differ: a face's first corner carries them.
  const names = (g.userData && g.userData[SCALAR_NAMES]) || {};
  const attrs = {};
  for (const [key, attr] of Object.entries(g.attributes)) {
    if (key === 'position' || key === 'normal') continue;
    if (key === 'color') {
      const rgb = new Uint8Array(nt * 3);
      for (let t = 0; t < nt; t++) {
        const v = corner(t * 3);
        rgb[t * 3] = toSrgbByte(attr.getX(v));
        rgb[t * 3 + 1] = toSrgbByte(attr.getY(v));
        rgb[t * 3 + 2] = toSrgbByte(attr.getZ(v));
      }
      attrs.color = rgb;
      continue;
    }
    const values = new Float32Array(nt);
    for (let t = 0; t < nt; t++) values[t] = attr.getX(corner(t * 3));
    attrs[names[key.toUpperCase()] || key.replace(/^_/, '')] = values;
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(p, 3));
  // RGBA, filled per colour mode: software WebGL (ANGLE on SwiftShader) converts three-byte
  // vertex colours on every draw, which made drawing 2.7 times slower
  geometry.setAttribute('faceColor', new THREE.BufferAttribute(new Uint8Array(nt * 12), 4, true));
  geometry.computeBoundingSphere();
  return { geometry, faceNormals, attrs, triangles: nt };
}
