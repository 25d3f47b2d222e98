// The page's one WebGL renderer (browsers cap a page's contexts, and each costs memory): a
// transparent canvas, fixed under the views' labels and fitted to the views on screen, on which
// each of them is drawn into its element's rectangle (viewport and scissor). The canvas covers
// no more than the views because the browser composites all of it on every frame. It draws on
// demand, when a camera moved, a colour changed, the page scrolled or resized, never in a loop.
import * as THREE from 'three';
import { facesMaterial } from './materials.js';

export class PageRenderer {
  constructor(state) {
    this.state = state;
    this.scenes = [];
    this.pending = false;
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'mb-canvas';
    document.body.append(this.canvas);
    this.renderer = new THREE.WebGLRenderer({ canvas: this.canvas, antialias: false, alpha: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0x000000, 0);
    this.rect = { left: 0, top: 0, width: 0, height: 0 };
    this.renderer.autoClear = false;
    this.pixel = new Uint8Array(4);
    this.resize();
    this.warmUp();
    window.addEventListener('resize', () => {
      this.resize();
      this.request();
    });
    window.addEventListener('scroll', () => this.request(), { passive: true });
  }

  // Draw one triangle with the views' material and vertex layout into one pixel, then clear
  // it: the shader program and the software rasteriser's routines are compiled while the
  // meshes are still decoding, not at the first real draw.
  warmUp() {
    const r = this.renderer;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), 3));
    g.setAttribute('faceColor', new THREE.BufferAttribute(new Uint8Array(12).fill(255), 4, true));
    const material = facesMaterial();
    const scene = new THREE.Scene();
    scene.add(new THREE.Mesh(g, material));
    const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 10);
    camera.position.set(0.3, 0.3, 2);
    r.setViewport(0, 0, 1, 1);
    r.setScissor(0, 0, 1, 1);
    r.setScissorTest(true);
    r.render(scene, camera);
    r.setScissorTest(false);
    r.clear();
    g.dispose();
    material.dispose();
  }

  resize() {
    this.width = document.documentElement.clientWidth;
    this.height = window.innerHeight;
  }

  // Fit the canvas to the union of the `cells`' rectangles (window coordinates, clipped to the
  // window), resizing it only when that changed; returns the canvas's rectangle.
  place(cells) {
    let left = this.width, top = this.height, right = 0, bottom = 0;
    for (const { rect } of cells) {
      left = Math.min(left, Math.floor(rect.left));
      top = Math.min(top, Math.floor(rect.top));
      right = Math.max(right, Math.ceil(rect.right));
      bottom = Math.max(bottom, Math.ceil(rect.bottom));
    }
    left = Math.max(Math.min(left, this.width - 1), 0);
    top = Math.max(Math.min(top, this.height - 1), 0);
    right = Math.max(Math.min(right, this.width), left + 1);
    bottom = Math.max(Math.min(bottom, this.height), top + 1);
    const box = { left, top, width: right - left, height: bottom - top };
    const r = this.rect;
    if (box.left !== r.left || box.top !== r.top || box.width !== r.width || box.height !== r.height) {
      this.rect = box;
      this.canvas.style.left = `${left}px`;
      this.canvas.style.top = `${top}px`;
      this.renderer.setSize(box.width, box.height);
    }
    return box;
  }

  add(scene) {
    this.scenes.push(scene);
  }

  request() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.draw();
    });
  }

  // Draw every view on screen now; returns how many were drawn.
  draw() {
    const r = this.renderer;
    if (document.documentElement.clientWidth !== this.width || window.innerHeight !== this.height) this.resize();
    const cells = [];
    for (const s of this.scenes) s.visibleCells(this.width, this.height, cells);
    const box = this.place(cells);
    r.setScissorTest(false);
    r.clear();
    r.setScissorTest(true);
    let drawn = 0;
    for (const c of cells) {
      c.scene.drawView(r, c.view, c.rect, box);
      drawn += 1;
    }
    r.setScissorTest(false);
    this.state.frames += 1;
    if (drawn > 0 && this.state.firstDrawMs === null) {
      this.finish();
      this.state.firstDrawMs = performance.now();
    }
    return drawn;
  }

  // Wait for the frame to be rasterised (one pixel read back): a timing then counts finished
  // frames, not queued ones.
  finish() {
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.pixel);
  }
}
