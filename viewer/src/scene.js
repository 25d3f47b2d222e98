// One scene of the page: its meshes side by side, each in a cell of one canvas (one WebGL
// context however many meshes: browsers cap the contexts of a page), one camera per cell,
// linked by default so that moving one moves all.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { decodeScene, slice } from './decode.js';
import { mapColor, categoryColor, gradientCss } from './colors.js';

// The direction the camera looks along at first and after a reset (the harness's renders use it too).
const VIEW_DIR = new THREE.Vector3(-0.55, -0.75, -0.45).normalize();
const NO_VALUE = [150, 150, 150];

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

export class SceneView {
  constructor(root, state) {
    this.root = root;
    this.state = state;
    this.meta = JSON.parse(root.querySelector('.mb-scene-meta').textContent);
    this.views = [];
    this.linked = true;
    this.mode = this.meta.modes[0] ? this.meta.modes[0].id : 'normal';
    this.pending = false;
  }

  async load() {
    const buffer = await decodeScene(this.root.querySelector('.mb-scene-data').textContent);
    this.buildStage();
    this.buildViews(buffer);
    this.buildToolbar();
    this.setMode(this.mode);
    this.reset();
    this.layout();
    window.addEventListener('resize', () => {
      this.layout();
      this.requestRender();
    });
    this.root.querySelector('.mb-status').textContent = '';
    this.root.dataset.ready = 'true';
  }

  buildStage() {
    this.toolbar = el('div', { class: 'mb-toolbar' });
    this.stage = el('div', { class: 'mb-stage' });
    this.legend = el('div', { class: 'mb-legend' });
    this.root.append(this.toolbar, this.stage, this.legend);
    this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xf4f4f4, 1);
    this.canvas = this.renderer.domElement;
    this.canvas.classList.add('mb-canvas');
    this.stage.append(this.canvas);
    const b = this.meta.bounds;
    this.center = new THREE.Vector3((b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2);
    this.radius = Math.max(0.5 * Math.hypot(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]), 1e-3);
  }

  buildViews(buffer) {
    const points = this.meta.points ? this.buildPoints(buffer, this.meta.points) : null;
    this.points = points;
    for (const m of this.meta.meshes) {
      const view = this.buildMesh(buffer, m);
      const scene = new THREE.Scene();
      const camera = new THREE.PerspectiveCamera(45, 1.5, this.radius / 1000, this.radius * 100);
      camera.up.set(0, 0, 1);
      // a headlight that moves with the camera, and a sky/ground fill so every side reads
      const light = new THREE.DirectionalLight(0xffffff, 1.6);
      light.position.set(0.3, 0.5, 1);
      camera.add(light);
      scene.add(camera, new THREE.HemisphereLight(0xffffff, 0x666666, 1.4), view.object);
      if (points) {
        view.overlay = new THREE.Points(points.geometry, points.material);
        view.overlay.visible = false;
        scene.add(view.overlay);
      }
      const label = el('div', {
        class: 'mb-view',
        'data-method': m.name,
        'data-triangles': String(view.triangles),
        'data-full-triangles': String(m.full_triangles),
      });
      const title = el('div', { class: 'mb-view-title' });
      title.append(el('b', {}, m.name), document.createTextNode(` ${view.triangles.toLocaleString('en')} triangles`));
      label.append(title);
      if (m.note) {
        const note = el('div', { class: 'mb-view-note' }, m.note + ' ');
        if (m.full_href) note.append(el('a', { href: m.full_href }, m.full_label || 'full mesh'));
        label.append(note);
      }
      label.append(el('div', { class: 'mb-view-mode' }));
      this.stage.append(label);
      Object.assign(view, { meta: m, scene, camera, target: new THREE.Vector3(), label, visible: true });
      this.views.push(view);
    }
    this.controls = new OrbitControls(this.views[0].camera, this.canvas);
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener('change', () => this.cameraMoved());
    this.active = 0;
    // Before the controls see a press or a wheel turn, hand them the camera of the cell under it.
    const pick = (ev) => this.activate(this.cellAt(ev.clientX, ev.clientY));
    this.stage.addEventListener('pointerdown', pick, true);
    this.stage.addEventListener('wheel', pick, true);
  }

  buildMesh(buffer, m) {
    const nv = m.positions[1];
    const pos = slice(buffer, 'f32', m.positions[0], nv * 3);
    const idx = slice(buffer, 'u32', m.indices[0], m.indices[1] * 3);
    const nt = m.indices[1];
    // Unshared vertices (three per face) so that every per-face value colours its face alone.
    const p = new Float32Array(nt * 9);
    const n = new Float32Array(nt * 9);
    const faceNormals = new Float32Array(nt * 3);
    for (let t = 0; t < nt; t++) {
      for (let c = 0; c < 3; c++) {
        const v = idx[t * 3 + c];
        if (v >= nv) throw new Error(`${m.name}: triangle ${t} refers to vertex ${v} of ${nv}`);
        p[t * 9 + c * 3] = pos[v * 3];
        p[t * 9 + c * 3 + 1] = pos[v * 3 + 1];
        p[t * 9 + c * 3 + 2] = pos[v * 3 + 2];
      }
      const o = t * 9;
      const ux = p[o + 3] - p[o], uy = p[o + 4] - p[o + 1], uz = p[o + 5] - p[o + 2];
      const wx = p[o + 6] - p[o], wy = p[o + 7] - p[o + 1], wz = p[o + 8] - p[o + 2];
      let nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
      const len = Math.hypot(nx, ny, nz) || 1;
      nx /= len; ny /= len; nz /= len;
      faceNormals[t * 3] = nx; faceNormals[t * 3 + 1] = ny; faceNormals[t * 3 + 2] = nz;
      for (let c = 0; c < 3; c++) {
        n[o + c * 3] = nx; n[o + c * 3 + 1] = ny; n[o + c * 3 + 2] = nz;
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(p, 3));
    geometry.setAttribute('normal', new THREE.BufferAttribute(n, 3));
    const colors = new Uint8Array(nt * 9);
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3, true));
    geometry.computeBoundingSphere();
    const material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
    const attrs = {};
    for (const [name, off] of Object.entries(m.attrs || {})) {
      attrs[name] = name === 'color' ? slice(buffer, 'u8', off, nt * 3) : slice(buffer, 'f32', off, nt);
    }
    const object = new THREE.Mesh(geometry, material);
    return { object, geometry, material, colors, faceNormals, attrs, triangles: nt };
  }

  buildPoints(buffer, pm) {
    const count = pm.positions[1];
    const pos = slice(buffer, 'f32', pm.positions[0], count * 3);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    const colors = new Uint8Array(count * 3);
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3, true));
    const material = new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true });
    const attrs = {};
    for (const [name, off] of Object.entries(pm.attrs || {})) {
      attrs[name] = name === 'color' ? slice(buffer, 'u8', off, count * 3) : slice(buffer, 'f32', off, count);
    }
    return { geometry, material, colors, attrs, count };
  }

  buildToolbar() {
    const bar = this.toolbar;
    const group = el('span', { class: 'mb-methods' });
    for (const [i, v] of this.views.entries()) {
      const box = el('input', { type: 'checkbox', class: 'mb-toggle', 'data-method': v.meta.name });
      box.checked = true;
      box.addEventListener('change', () => {
        v.visible = box.checked;
        this.layout();
        this.requestRender();
      });
      const lab = el('label', { title: 'show or hide this mesh' });
      lab.append(box, document.createTextNode(v.meta.name));
      group.append(lab);
      if (i === 0) group.prepend(el('span', { class: 'mb-caption' }, 'meshes:'));
    }
    const mode = el('select', { class: 'mb-mode', title: 'colour mode' });
    for (const m of this.meta.modes) mode.append(el('option', { value: m.id }, m.label));
    mode.value = this.mode;
    mode.addEventListener('change', () => this.setMode(mode.value));
    const modeLabel = el('label', {}, 'colour ');
    modeLabel.append(mode);
    const check = (cls, text, on, fn) => {
      const box = el('input', { type: 'checkbox', class: cls });
      box.checked = on;
      box.addEventListener('change', () => fn(box.checked));
      const l = el('label', {});
      l.append(box, document.createTextNode(text));
      return l;
    };
    const wire = check('mb-wire', 'wireframe', false, (on) => {
      for (const v of this.views) v.material.wireframe = on;
      this.requestRender();
    });
    const link = check('mb-link', 'linked cameras', true, (on) => {
      this.linked = on;
      if (on) this.cameraMoved();
    });
    const reset = el('button', { type: 'button', class: 'mb-reset', title: 'back to the first view' }, 'reset view');
    reset.addEventListener('click', () => this.reset());
    bar.append(group, modeLabel, wire);
    if (this.points) {
      bar.append(check('mb-points', `input points (${this.points.count.toLocaleString('en')})`, false, (on) => {
        for (const v of this.views) if (v.overlay) v.overlay.visible = on;
        this.requestRender();
      }));
    }
    bar.append(link, reset);
    bar.append(el('span', { class: 'mb-help' }, 'drag: orbit · right-drag or shift-drag: pan · wheel: zoom'));
  }

  modeInfo(id) {
    return this.meta.modes.find((m) => m.id === id) || { id: 'normal', label: 'normal' };
  }

  // Fill `out` (three bytes per item, `per` items per value) with the colours of mode `info`.
  fill(out, attrs, normals, info, count, per) {
    const rgb = [0, 0, 0];
    const put = (i, c) => {
      for (let k = 0; k < per; k++) {
        out[(i * per + k) * 3] = c[0]; out[(i * per + k) * 3 + 1] = c[1]; out[(i * per + k) * 3 + 2] = c[2];
      }
    };
    if (info.id === 'normal' && normals) {
      for (let i = 0; i < count; i++) {
        for (let c = 0; c < 3; c++) rgb[c] = (normals[i * 3 + c] * 0.5 + 0.5) * 255;
        put(i, rgb);
      }
      return true;
    }
    if (info.id === 'color' && attrs.color) {
      const a = attrs.color;
      for (let i = 0; i < count; i++) put(i, [a[i * 3], a[i * 3 + 1], a[i * 3 + 2]]);
      return true;
    }
    const values = info.attr ? attrs[info.attr] : null;
    if (!values) {
      for (let i = 0; i < count; i++) put(i, NO_VALUE);
      return false;
    }
    const span = info.max > info.min ? info.max - info.min : 1;
    for (let i = 0; i < count; i++) {
      const v = values[i];
      if (!Number.isFinite(v)) put(i, NO_VALUE);
      else {
        if (info.categorical) categoryColor(Math.round(v), rgb, 0);
        else mapColor(info.map, (v - info.min) / span, rgb, 0);
        put(i, rgb);
      }
    }
    return true;
  }

  setMode(id) {
    this.mode = id;
    const info = this.modeInfo(id);
    for (const v of this.views) {
      const has = this.fill(v.colors, v.attrs, v.faceNormals, info, v.triangles, 3);
      v.geometry.attributes.color.needsUpdate = true;
      v.label.querySelector('.mb-view-mode').textContent = has ? '' : `(no ${info.label} on this mesh)`;
    }
    if (this.points) {
      const p = this.points;
      const has = this.fill(p.colors, p.attrs, null, info, p.count, 1);
      if (!has) p.colors.fill(90);
      p.geometry.attributes.color.needsUpdate = true;
    }
    this.legend.replaceChildren();
    if (info.attr && !info.categorical) {
      const bar = el('span', { class: 'mb-gradient' });
      bar.style.background = gradientCss(info.map);
      this.legend.append(
        el('span', {}, `${info.label}: ${fmt(info.min)} `), bar,
        el('span', {}, ` ${fmt(info.max)} ${info.unit || ''}`),
      );
    }
    if (info.note) this.legend.append(el('div', { class: 'mb-legend-note' }, info.note));
    this.requestRender();
  }

  cellAt(x, y) {
    const r = this.canvas.getBoundingClientRect();
    for (const [i, v] of this.views.entries()) {
      if (!v.visible || !v.cell) continue;
      const c = v.cell;
      if (x - r.left >= c.x && x - r.left < c.x + c.w && y - r.top >= c.y && y - r.top < c.y + c.h) return i;
    }
    return this.active;
  }

  activate(i) {
    if (i === this.active) return;
    this.views[this.active].target.copy(this.controls.target);
    this.active = i;
    this.controls.object = this.views[i].camera;
    this.controls.target.copy(this.views[i].target);
    this.controls.update();
  }

  cameraMoved() {
    const a = this.views[this.active];
    a.target.copy(this.controls.target);
    if (this.linked) {
      for (const v of this.views) {
        if (v === a) continue;
        v.camera.position.copy(a.camera.position);
        v.camera.quaternion.copy(a.camera.quaternion);
        v.target.copy(a.target);
      }
    }
    this.requestRender();
  }

  reset() {
    const dist = (this.radius / Math.sin(THREE.MathUtils.degToRad(45 / 2))) * 0.9;
    for (const v of this.views) {
      v.camera.position.copy(this.center).addScaledVector(VIEW_DIR, -dist);
      v.target.copy(this.center);
      v.camera.lookAt(this.center);
    }
    this.controls.target.copy(this.center);
    this.controls.update();
    this.requestRender();
  }

  layout() {
    const shown = this.views.filter((v) => v.visible);
    const n = Math.max(shown.length, 1);
    const width = Math.max(this.stage.clientWidth, 200);
    const cols = n <= 1 ? 1 : n <= 4 ? 2 : 3;
    const rows = Math.ceil(n / cols);
    const cw = Math.floor(width / cols);
    const ch = Math.floor(Math.min(cw * 0.7, (window.innerHeight * 0.8) / rows));
    this.renderer.setSize(cw * cols, ch * rows);
    this.size = { w: cw * cols, h: ch * rows };
    for (const v of this.views) {
      v.label.style.display = v.visible ? '' : 'none';
      v.cell = null;
    }
    shown.forEach((v, k) => {
      v.cell = { x: (k % cols) * cw, y: Math.floor(k / cols) * ch, w: cw, h: ch };
      v.label.style.left = `${v.cell.x}px`;
      v.label.style.top = `${v.cell.y}px`;
      v.label.style.maxWidth = `${cw}px`;
    });
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.draw();
    });
  }

  draw() {
    const r = this.renderer;
    const { w, h } = this.size;
    r.setScissorTest(false);
    r.clear();
    r.setScissorTest(true);
    for (const v of this.views) {
      if (!v.visible || !v.cell) continue;
      const c = v.cell;
      // WebGL counts rows from the bottom
      r.setViewport(c.x, h - c.y - c.h, c.w, c.h);
      r.setScissor(c.x, h - c.y - c.h, c.w, c.h);
      v.camera.aspect = c.w / c.h;
      v.camera.updateProjectionMatrix();
      r.render(v.scene, v.camera);
    }
    r.setScissorTest(false);
    this.state.frames += 1;
    if (this.state.firstDrawMs === null && w > 0) {
      // read one pixel back so the time is that of a finished frame, not of a queued one
      const gl = r.getContext();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      this.state.firstDrawMs = performance.now();
    }
  }

  // Turn the active camera around the vertical through its target for `seconds`, a step per
  // frame, and count the frames drawn.
  benchOrbit(seconds) {
    return new Promise((resolve) => {
      const t0 = performance.now();
      let frames = 0;
      const step = () => {
        const now = performance.now();
        if (now - t0 >= seconds * 1000) {
          resolve({ frames, seconds: (now - t0) / 1000, fps: frames / ((now - t0) / 1000) });
          return;
        }
        const cam = this.views[this.active].camera;
        const target = this.controls.target;
        cam.position.sub(target).applyAxisAngle(new THREE.Vector3(0, 0, 1), 0.03).add(target);
        cam.lookAt(target);
        this.cameraMoved();
        this.pending = false;
        this.draw();
        // a pixel read per frame: the count is of frames the GPU finished
        const gl = this.renderer.getContext();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
        frames += 1;
        requestAnimationFrame(step);
      };
      requestAnimationFrame(step);
    });
  }
}

function fmt(v) {
  if (!Number.isFinite(v)) return '?';
  const a = Math.abs(v);
  if (a !== 0 && (a < 0.01 || a >= 1e5)) return v.toExponential(2);
  return v.toFixed(a < 1 ? 3 : a < 100 ? 2 : 0);
}
