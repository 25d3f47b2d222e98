// One scene of the page: its meshes side by side, one element (cell) per mesh with its own
// camera and orbit controls, linked by default so that moving one moves all; the page's one
// renderer draws them (renderer.js). Each mesh is decoded on its own, and its view drawn as
// soon as it is ready.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { unpack, slice } from './decode.js';
import { meshFromGlb } from './mesh.js';
import { facesMaterial, pointsMaterial } from './materials.js';
import { mapColor, categoryColor, gradientCss } from './colors.js';

// The direction the camera looks along at first and after a reset (the harness's renders use it too).
const VIEW_DIR = new THREE.Vector3(-0.55, -0.75, -0.45).normalize();
const NO_VALUE = [150, 150, 150];
const AXIS_Z = new THREE.Vector3(0, 0, 1);
// The least height of a view cell (CSS pixels) when a scene has too many views to fit the window.
const MIN_CELL_HEIGHT = 260;
// The light that shades the faces, fixed in the scene's frame: from above and from the side the
// first view looks from.
const LIGHT = new THREE.Vector3(0.55, 0.75, 1.05).normalize();

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

export class SceneView {
  constructor(root, page) {
    this.root = root;
    this.page = page;
    this.meta = JSON.parse(root.querySelector('.mb-scene-meta').textContent);
    this.views = [];
    this.linked = true;
    this.mode = this.meta.modes[0] ? this.meta.modes[0].id : 'normal';
    const b = this.meta.bounds;
    this.center = new THREE.Vector3((b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2);
    this.radius = Math.max(0.5 * Math.hypot(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]), 1e-3);
  }

  // Build the views, then decode the meshes (each view drawn once its mesh is ready).
  async load() {
    this.toolbar = el('div', { class: 'mb-toolbar' });
    this.stage = el('div', { class: 'mb-stage' });
    this.legend = el('div', { class: 'mb-legend' });
    this.root.append(this.toolbar, this.stage, this.legend);
    const data = this.root.querySelectorAll('.mb-mesh-data');
    if (data.length !== this.meta.meshes.length) {
      throw new Error(`${this.meta.meshes.length} meshes described but ${data.length} embedded`);
    }
    // the decompression starts first and runs while the views are built
    const buffers = this.meta.meshes.map((m, i) => (m.triangles > 0 ? unpack(data[i].textContent) : null));
    const pointsData = this.root.querySelector('.mb-points-data');
    const pointsBuffer = this.meta.points && pointsData ? unpack(pointsData.textContent) : null;
    for (const m of this.meta.meshes) this.views.push(this.buildView(m));
    this.buildToolbar();
    this.layout();
    this.reset();
    window.addEventListener('resize', () => this.layout());
    await Promise.all([
      ...this.views.map((v, i) => this.loadMesh(v, buffers[i])),
      pointsBuffer && pointsBuffer.then((b) => {
        this.points = this.buildPoints(b, this.meta.points);
        this.addOverlayControl();
      }),
    ]);
    this.setMode(this.mode);
    this.root.querySelector('.mb-status').textContent = '';
    this.root.dataset.ready = 'true';
  }

  buildView(m) {
    const scene = new THREE.Scene();
    const camera = new THREE.PerspectiveCamera(45, 1.5, this.radius / 1000, this.radius * 100);
    camera.up.copy(AXIS_Z);
    const cell = el('div', { class: 'mb-cell' });
    const label = el('div', {
      class: 'mb-view',
      'data-method': m.name,
      'data-triangles': String(m.triangles),
      'data-full-triangles': String(m.full_triangles),
    });
    const title = el('div', { class: 'mb-view-title' });
    title.append(el('b', {}, m.name), document.createTextNode(` ${m.triangles.toLocaleString('en')} triangles`));
    label.append(title);
    if (m.note) {
      const note = el('div', { class: 'mb-view-note' }, m.note + ' ');
      if (m.full_href) note.append(el('a', { href: m.full_href }, m.full_label || 'full mesh'));
      label.append(note);
    }
    label.append(el('div', { class: 'mb-view-mode' }, m.triangles > 0 ? 'loading…' : '(no triangles)'));
    cell.append(label);
    this.stage.append(cell);
    const controls = new OrbitControls(camera, cell);
    controls.screenSpacePanning = true;
    const view = { meta: m, scene, camera, controls, cell, label, visible: true, object: null, triangles: m.triangles };
    controls.addEventListener('change', () => this.cameraMoved(view));
    return view;
  }

  async loadMesh(view, buffer) {
    if (!buffer) return;
    const mesh = await meshFromGlb(await buffer, view.meta.name);
    this.page.state.meshReadyMs.push(Math.round(performance.now()));
    if (mesh.meshopt) this.page.state.meshoptMeshes += 1;
    const material = facesMaterial();
    view.object = new THREE.Mesh(mesh.geometry, material);
    Object.assign(view, mesh, { material });
    view.scene.add(view.object);
    if (this.points) view.scene.add(this.overlay());
    this.fillView(view, this.modeInfo(this.mode));
    this.page.request();
  }

  buildPoints(buffer, pm) {
    const count = pm.positions[1];
    const pos = slice(buffer, 'f32', pm.positions[0], count * 3);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    // RGBA: software WebGL converts three-byte vertex colours on every draw
    const colors = new Uint8Array(count * 4);
    geometry.setAttribute('faceColor', new THREE.BufferAttribute(colors, 4, true));
    const attrs = {};
    for (const [name, off] of Object.entries(pm.attrs || {})) {
      attrs[name] = name === 'color' ? slice(buffer, 'u8', off, count * 3) : slice(buffer, 'f32', off, count);
    }
    return { geometry, material: pointsMaterial(), colors, attrs, count, shown: false, objects: [] };
  }

  // The overlay's object for one view (all share the geometry and material).
  overlay() {
    const o = new THREE.Points(this.points.geometry, this.points.material);
    o.visible = this.points.shown;
    this.points.objects.push(o);
    return o;
  }

  addOverlayControl() {
    for (const v of this.views) if (v.object) v.scene.add(this.overlay());
    const box = this.checkbox('mb-points', `input points (${this.points.count.toLocaleString('en')})`, false, (on) => {
      this.points.shown = on;
      for (const o of this.points.objects) o.visible = on;
      this.page.request();
    });
    this.toolbar.insertBefore(box, this.linkControl);
  }

  checkbox(cls, text, on, fn) {
    const box = el('input', { type: 'checkbox', class: cls });
    box.checked = on;
    box.addEventListener('change', () => fn(box.checked));
    const l = el('label', {});
    l.append(box, document.createTextNode(text));
    return l;
  }

  buildToolbar() {
    const bar = this.toolbar;
    const group = el('span', { class: 'mb-methods' });
    group.append(el('span', { class: 'mb-caption' }, 'meshes:'));
    for (const v of this.views) {
      const box = el('input', { type: 'checkbox', class: 'mb-toggle', 'data-method': v.meta.name });
      box.checked = true;
      box.addEventListener('change', () => {
        v.visible = box.checked;
        this.layout();
        this.page.request();
      });
      const lab = el('label', { title: 'show or hide this mesh' });
      lab.append(box, document.createTextNode(v.meta.name));
      group.append(lab);
    }
    const mode = el('select', { class: 'mb-mode', title: 'colour mode' });
    for (const m of this.meta.modes) mode.append(el('option', { value: m.id }, m.label));
    mode.value = this.mode;
    mode.addEventListener('change', () => this.setMode(mode.value));
    const modeLabel = el('label', {}, 'colour ');
    modeLabel.append(mode);
    const wire = this.checkbox('mb-wire', 'wireframe', false, (on) => {
      for (const v of this.views) if (v.material) v.material.wireframe = on;
      this.page.request();
    });
    this.linkControl = this.checkbox('mb-link', 'linked cameras', true, (on) => {
      this.linked = on;
      if (on) this.cameraMoved(this.views.find((v) => v.visible) || this.views[0]);
    });
    const reset = el('button', { type: 'button', class: 'mb-reset', title: 'back to the first view' }, 'reset view');
    reset.addEventListener('click', () => this.reset());
    bar.append(group, modeLabel, wire, this.linkControl, reset);
    bar.append(el('span', { class: 'mb-help' }, 'drag: orbit · right-drag or shift-drag: pan · wheel: zoom'));
  }

  modeInfo(id) {
    return this.meta.modes.find((m) => m.id === id) || { id: 'normal', label: 'normal' };
  }

  // Fill `out` (RGBA bytes, `per` items per value) with the colours of mode `info`.
  fill(out, attrs, normals, info, count, per) {
    const rgb = [0, 0, 0];
    const put = (i, c) => {
      for (let k = 0; k < per; k++) {
        const o = (i * per + k) * 4;
        out[o] = c[0]; out[o + 1] = c[1]; out[o + 2] = c[2]; out[o + 3] = 255;
      }
    };
    if (info.id === 'normal' && normals) {
      for (let i = 0; i < count; i++) {
        // Either side of a face alike (the methods' windings differ, and a wall whose faces
        // alternate would look striped): the normal turned so its largest component is positive.
        const x = normals[i * 3], y = normals[i * 3 + 1], z = normals[i * 3 + 2];
        const big = Math.abs(x) >= Math.abs(y) && Math.abs(x) >= Math.abs(z) ? x : Math.abs(y) >= Math.abs(z) ? y : z;
        const sign = big < 0 ? -1 : 1;
        rgb[0] = (sign * x * 0.5 + 0.5) * 255;
        rgb[1] = (sign * y * 0.5 + 0.5) * 255;
        rgb[2] = (sign * z * 0.5 + 0.5) * 255;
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

  // Shade the face colours `out` (RGBA bytes, three corners a face) by the light: |n · l|, so a
  // face seen from behind is lit as from the front (open surfaces, either winding).
  shade(out, normals, count) {
    for (let i = 0; i < count; i++) {
      const d = normals[i * 3] * LIGHT.x + normals[i * 3 + 1] * LIGHT.y + normals[i * 3 + 2] * LIGHT.z;
      const lit = 0.38 + 0.62 * Math.abs(d);
      for (let k = i * 12; k < i * 12 + 12; k += 4) {
        out[k] *= lit; out[k + 1] *= lit; out[k + 2] *= lit;
      }
    }
  }

  fillView(v, info) {
    const colors = v.geometry.attributes.faceColor;
    const has = this.fill(colors.array, v.attrs, v.faceNormals, info, v.triangles, 3);
    this.shade(colors.array, v.faceNormals, v.triangles);
    colors.needsUpdate = true;
    v.label.querySelector('.mb-view-mode').textContent = has ? '' : `(no ${info.label} on this mesh)`;
  }

  setMode(id) {
    this.mode = id;
    const info = this.modeInfo(id);
    for (const v of this.views) if (v.object) this.fillView(v, info);
    if (this.points) {
      const p = this.points;
      const has = this.fill(p.colors, p.attrs, null, info, p.count, 1);
      if (!has) p.colors.fill(90);
      p.geometry.attributes.faceColor.needsUpdate = true;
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
    this.page.request();
  }

  // View `from`'s camera moved: the others follow when linked.
  cameraMoved(from) {
    if (this.linked) {
      for (const v of this.views) {
        if (v === from) continue;
        v.camera.position.copy(from.camera.position);
        v.camera.quaternion.copy(from.camera.quaternion);
        v.controls.target.copy(from.controls.target);
      }
    }
    this.page.request();
  }

  reset() {
    const dist = (this.radius / Math.sin(THREE.MathUtils.degToRad(45 / 2))) * 0.9;
    for (const v of this.views) {
      v.camera.position.copy(this.center).addScaledVector(VIEW_DIR, -dist);
      v.controls.target.copy(this.center);
      v.camera.lookAt(this.center);
      v.controls.update();
    }
    this.page.request();
  }

  layout() {
    const shown = this.views.filter((v) => v.visible);
    const n = Math.max(shown.length, 1);
    const width = Math.max(this.stage.clientWidth, 200);
    const cols = n <= 1 ? 1 : n <= 4 ? 2 : 3;
    const rows = Math.ceil(n / cols);
    // Every view fits 80 % of the window where it can; with many views (a suite with its
    // peers) a cell keeps at least MIN_CELL_HEIGHT and the scene scrolls, since a view under
    // its title and note would show little of its mesh.
    const fit = Math.max((window.innerHeight * 0.8) / rows, MIN_CELL_HEIGHT);
    const ch = Math.floor(Math.min((width / cols) * 0.7, fit));
    this.stage.style.gridTemplateColumns = `repeat(${cols}, 1fr)`;
    for (const v of this.views) {
      v.cell.style.display = v.visible ? '' : 'none';
      v.cell.style.height = `${ch}px`;
    }
  }

  // Push this scene's views with a mesh that are on screen (a `w` × `h` window) to `out`, each
  // with its cell's rectangle.
  visibleCells(w, h, out) {
    for (const v of this.views) {
      if (!v.visible || !v.object) continue;
      const rect = v.cell.getBoundingClientRect();
      if (rect.bottom <= 0 || rect.top >= h || rect.right <= 0 || rect.left >= w || rect.width < 1 || rect.height < 1) continue;
      out.push({ scene: this, view: v, rect });
    }
  }

  // Draw view `v` into its cell's rectangle `b` on the canvas at `box` (both in window
  // coordinates).
  drawView(r, v, b, box) {
    // WebGL counts rows from the bottom
    const x = b.left - box.left;
    const y = box.top + box.height - b.bottom;
    r.setViewport(x, y, b.width, b.height);
    r.setScissor(x, y, b.width, b.height);
    const aspect = b.width / b.height;
    if (v.camera.aspect !== aspect) {
      v.camera.aspect = aspect;
      v.camera.updateProjectionMatrix();
    }
    r.render(v.scene, v.camera);
  }

  // Turn the first view's camera around the vertical through its target for `seconds`, a step
  // per frame (all views drawn, a pixel read back), and count the frames.
  benchOrbit(seconds) {
    const v = this.views.find((x) => x.visible) || this.views[0];
    return new Promise((resolve) => {
      const t0 = performance.now();
      let frames = 0;
      const step = () => {
        const now = performance.now();
        if (now - t0 >= seconds * 1000) {
          resolve({ frames, seconds: (now - t0) / 1000, fps: frames / ((now - t0) / 1000) });
          return;
        }
        const target = v.controls.target;
        v.camera.position.sub(target).applyAxisAngle(AXIS_Z, 0.03).add(target);
        v.camera.lookAt(target);
        // as a drag does: the camera moves and the page draws once (the draw this move
        // requests is the one drawn here, not another on the next frame)
        this.page.pending = true;
        this.cameraMoved(v);
        this.page.pending = false;
        this.page.draw();
        this.page.finish();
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
