// The page's one WebGL renderer (browsers cap a page's contexts, and each costs memory): a
// canvas fixed over the window, transparent, under the views' labels, on which every view on
// screen is drawn into its element's rectangle (viewport and scissor). It draws on demand,
// when a camera moved, a colour changed, the page scrolled or resized, never in a loop.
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
    g.setAttribute('normal', new THREE.BufferAttribute(new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]), 3));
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
    this.renderer.setSize(this.width, this.height);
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
    r.setScissorTest(false);
    r.clear();
    r.setScissorTest(true);
    let drawn = 0;
    for (const s of this.scenes) drawn += s.drawViews(r, this.width, this.height);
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
