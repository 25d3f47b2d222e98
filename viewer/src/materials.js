// The viewer's two materials, as cheap as software WebGL can draw: a colour per vertex written
// as it is (sRGB bytes), no lighting in the shaders. A face's shading is baked into its colour
// when a colour mode is filled (scene.js, `shade`): a fixed light in the scene's frame, so the
// vertex shader only transforms positions.
import * as THREE from 'three';

const FACES_VERTEX = `
attribute vec4 faceColor;
varying vec3 vColor;
void main() {
  vColor = faceColor.rgb;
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
