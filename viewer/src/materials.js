// The viewer's two materials, as cheap as software WebGL can draw: the colour of a face times
// a fixed light from the upper front in view space, computed per vertex (the normal is the
// face's, so the shading is flat), both sides alike; no shadows, no per-pixel lighting. The
// colours are sRGB bytes written as they are.
import * as THREE from 'three';

const FACES_VERTEX = `
attribute vec4 faceColor;
varying vec3 vColor;
void main() {
  vec3 n = normalize(normalMatrix * normal);
  // |n . l|: a face seen from behind is lit as from the front (open surfaces, either winding)
  float lit = 0.38 + 0.62 * abs(dot(n, normalize(vec3(0.3, 0.5, 1.0))));
  vColor = faceColor.rgb * lit;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;

const POINTS_VERTEX = `
attribute vec4 faceColor;
varying vec3 vColor;
void main() {
  vColor = faceColor.rgb;
  gl_PointSize = 2.0;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;

const FRAGMENT = `
varying vec3 vColor;
void main() {
  gl_FragColor = vec4(vColor, 1.0);
}`;

export function facesMaterial() {
  return new THREE.ShaderMaterial({ vertexShader: FACES_VERTEX, fragmentShader: FRAGMENT, side: THREE.DoubleSide });
}

export function pointsMaterial() {
  return new THREE.ShaderMaterial({ vertexShader: POINTS_VERTEX, fragmentShader: FRAGMENT });
}
