// The 3D viewer of a motion.glb (or a posture's glb) with play/pause, speed and a time scrubber.
// It calls onTime(t_s) with the animation's time whenever that changes.

import {
  AnimationMixer, Box3, Color, DirectionalLight, GridHelper, HemisphereLight, PerspectiveCamera,
  Scene, Vector3, WebGLRenderer,
} from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const BACKGROUND = 0xf4f6f8;
const SPEEDS = [0.1, 0.25, 0.5, 1, 2];
const FRAMING_SAMPLES = 24;

/** The bytes of a base64 text. */
export function decodeBase64(text) {
  const binary = atob(text.replace(/\s+/g, ''));
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

function parseGlb(bytes) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(bytes.buffer, '', resolve, reject);
  });
}

function control(tag, attributes, parent) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, String(v));
  parent.appendChild(e);
  return e;
}

export class MotionViewer {
  /** Loads `glbBytes` into `container`; resolves once the first frame is drawn. */
  static async create(container, glbBytes, onTime) {
    const gltf = await parseGlb(glbBytes);
    return new MotionViewer(container, gltf, onTime);
  }

  constructor(container, gltf, onTime) {
    this.onTime = onTime ?? (() => {});
    this.scene = new Scene();
    this.scene.background = new Color(BACKGROUND);
    this.scene.add(new HemisphereLight(0xffffff, 0x8d8d8d, 2.0));
    const sun = new DirectionalLight(0xffffff, 2.0);
    sun.position.set(2, 5, 4);
    this.scene.add(sun);
    this.scene.add(gltf.scene);

    const clip = gltf.animations[0];
    this.duration_s = clip ? clip.duration : 0;
    if (clip) {
      this.mixer = new AnimationMixer(gltf.scene);
      this.mixer.clipAction(clip).play();
    }

    this.canvas = control('canvas', { class: 'motion-canvas' }, container);
    this.renderer = new WebGLRenderer({ canvas: this.canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.camera = new PerspectiveCamera(35, 16 / 9, 0.05, 200);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.frame(gltf.scene);

    this.time_s = 0;
    this.speed = 1;
    this.playing = this.duration_s > 0;
    if (this.duration_s > 0) this.buildControls(container);
    this.resize();
    new ResizeObserver(() => this.resize()).observe(this.canvas);
    this.setTime(0);
    this.last_ms = performance.now();
    const tick = (now_ms) => {
      const dt_s = Math.min(0.1, Math.max(0, (now_ms - this.last_ms) / 1000));
      this.last_ms = now_ms;
      if (this.playing) this.setTime(this.time_s + dt_s * this.speed);
      this.controls.update();
      this.renderer.render(this.scene, this.camera);
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  /**
   * Lays a floor under the whole path of the motion and points the camera at the person from
   * their right, at a distance that shows the whole body; the camera then follows the person
   * (keeping whatever view the user orbits to).
   */
  frame(root) {
    this.root = root;
    const path = new Box3();
    let body = 0;
    const samples = this.mixer ? FRAMING_SAMPLES : 1;
    for (let i = 0; i < samples; ++i) {
      if (this.mixer) this.mixer.setTime((this.duration_s * i) / samples);
      const box = new Box3().setFromObject(root);
      path.union(box);
      body = Math.max(body, box.getSize(new Vector3()).length());
    }
    const middle = path.getCenter(new Vector3());
    const floor = Math.ceil(Math.max(4, 1.5 * path.getSize(new Vector3()).length()));
    const grid = new GridHelper(floor, 2 * floor, 0x9aa3ad, 0xc9d0d6);
    grid.position.set(middle.x, 0, middle.z);
    this.scene.add(grid);
    if (this.mixer) this.mixer.setTime(0);
    const centre = this.bodyCentre();
    this.controls.target.copy(centre);
    this.camera.position.set(centre.x + 0.9 * body, centre.y + 0.4 * body, centre.z + 2.2 * body);
    this.camera.lookAt(centre);
  }

  bodyCentre() {
    return new Box3().setFromObject(this.root).getCenter(new Vector3());
  }

  /** Moves the camera and its target with the person. */
  follow() {
    const centre = this.bodyCentre();
    const shift = centre.clone().sub(this.controls.target);
    this.controls.target.copy(centre);
    this.camera.position.add(shift);
  }

  buildControls(container) {
    const bar = control('div', { class: 'motion-controls' }, container);
    this.playButton = control('button', { type: 'button', class: 'play' }, bar);
    this.playButton.addEventListener('click', () => this.setPlaying(!this.playing));
    const speedLabel = control('label', {}, bar);
    speedLabel.append('speed ');
    this.speedSelect = control('select', { class: 'speed' }, speedLabel);
    for (const s of SPEEDS) {
      const option = control('option', { value: s }, this.speedSelect);
      option.textContent = `${s}x`;
      if (s === 1) option.selected = true;
    }
    this.speedSelect.addEventListener('change', () => { this.speed = Number(this.speedSelect.value); });
    this.scrubber = control('input', {
      type: 'range', class: 'scrubber', min: 0, max: this.duration_s, step: 'any', value: 0,
      'aria-label': 'time',
    }, bar);
    this.scrubber.addEventListener('input', () => {
      this.setPlaying(false);
      this.setTime(Number(this.scrubber.value));
    });
    this.clock = control('span', { class: 'clock' }, bar);
    this.setPlaying(this.playing);
  }

  setPlaying(playing) {
    this.playing = playing && this.duration_s > 0;
    if (this.playButton) this.playButton.textContent = this.playing ? 'pause' : 'play';
  }

  /** Shows the motion at `t_s`, wrapped into the clip's duration. */
  setTime(t_s) {
    const d = this.duration_s;
    this.time_s = d > 0 ? ((t_s % d) + d) % d : 0;
    if (this.mixer) {
      this.mixer.setTime(this.time_s);
      this.follow();
    }
    if (this.scrubber && document.activeElement !== this.scrubber) this.scrubber.value = String(this.time_s);
    if (this.clock) this.clock.textContent = `${this.time_s.toFixed(2)} / ${d.toFixed(2)} s`;
    this.onTime(this.time_s);
  }

  resize() {
    const width = this.canvas.clientWidth;
    const height = this.canvas.clientHeight;
    if (width === 0 || height === 0) return;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
  }
}
