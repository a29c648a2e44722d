// The 3D scene: ground, lights, an orbit camera, and one urdf-loader robot per model of the
// world, posed from the stream (root link pose + joint positions). ROS frames: Z up, metres.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';

const BACKGROUND = 0xeef1f5;

// The WebGL renderer's name, and whether it draws in software (no GPU: SwiftShader, llvmpipe).
export function glRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return { name: 'none', software: true };
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return { name, software: /swiftshader|llvmpipe|softpipe|software/i.test(name) };
}

// A grid on z = 0 made of cell-long segments: a software renderer may drop a whole line that
// crosses the camera's near plane instead of clipping it, so no segment is long.
function groundGrid(size, cell) {
  const n = Math.round(size / cell);
  const half = size / 2;
  const points = [];
  for (let i = 0; i <= n; i += 1) {
    const c = -half + i * cell;
    for (let k = 0; k < n; k += 1) {
      const a = -half + k * cell;
      points.push(a, c, 0, a + cell, c, 0, c, a, 0, c, a + cell, 0);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0x5d646d }));
}

export class SceneView {
  constructor(container) {
    this.container = container;
    // Antialiasing costs a software renderer about as much as the rest of a frame (bench/web.py,
    // headless chromium: 71 ms of CPU per frame with it, 31-32 ms without): off there, unless the
    // address says ?antialias=1 (or =0 to turn it off on a GPU).
    this.gl = glRenderer();
    const asked = new URLSearchParams(location.search).get('antialias');
    this.antialias = asked === null ? !this.gl.software : asked === '1';
    this.renderer = new THREE.WebGLRenderer({ antialias: this.antialias });
    // ?scale=0.5 draws fewer pixels (scaled up by the browser); measured on a software renderer,
    // 0.75 saved only ~13 % of the CPU per frame (bench/web.py), so full resolution is the default.
    const scale = Number(new URLSearchParams(location.search).get('scale'));
    this.scale = scale >= 0.25 && scale <= 2 ? scale : window.devicePixelRatio || 1;
    this.renderer.setPixelRatio(this.scale);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 200);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(0.34, -0.34, 0.24);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 0.06);
    this.controls.update();

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, -1.5, 3);
    this.scene.add(sun);
    // Gazebo's ground_plane: z = 0, flat colour (cheap for a software renderer), a 0.1 m grid
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(40, 40),
      new THREE.MeshBasicMaterial({ color: 0x9aa1a9, polygonOffset: true, polygonOffsetFactor: 1,
        polygonOffsetUnits: 1 }));
    this.scene.add(ground);
    this.scene.add(groundGrid(4, 0.1));

    this.models = new Map();      // name -> {robot, joints, urdf, loaded, errors}
    this.order = [];              // scene order (as in the state messages)
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    const size = this.renderer.getSize(new THREE.Vector2());
    if (size.x === w && size.y === h) return;
    this.renderer.setSize(w, h);     // clears the picture: draw again at once
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  // scene: the server's scene message; models no longer there are removed, new ones loaded.
  setScene(scene) {
    const wanted = new Map(scene.models.map((m) => [m.name, m]));
    for (const [name, entry] of this.models) {
      const m = wanted.get(name);
      if (!m || m.urdf !== entry.urdf) {
        this.scene.remove(entry.robot);
        this.models.delete(name);
      }
    }
    for (const m of scene.models) {
      if (!this.models.has(m.name)) this.models.set(m.name, this.load(m));
    }
    this.order = scene.models.map((m) => m.name);
  }

  load(model) {
    const manager = new THREE.LoadingManager();
    const entry = { robot: null, joints: model.joints, urdf: model.urdf, loaded: false, errors: [] };
    manager.onLoad = () => { entry.loaded = true; };
    manager.onError = (url) => { entry.errors.push(url); };
    const loader = new URDFLoader(manager);
    loader.loadMeshCb = (path, mgr, material, done) => {
      loader.defaultMeshLoader(path, mgr, material, (object, err) => {
        // ColladaLoader turns a Z_UP asset to three's Y up (-90 deg about X); in this Z-up world a
        // Z_UP mesh needs no turn and a Y_UP one +90 deg, as Gazebo and rviz show them.
        if (object && /\.dae$/i.test(path)) object.rotation.x += Math.PI / 2;
        done(object, err);
      });
    };
    entry.robot = loader.parse(model.urdf);
    entry.robot.name = model.name;
    this.scene.add(entry.robot);
    if (!/<mesh\b/.test(model.urdf)) entry.loaded = true;   // nothing to wait for
    return entry;
  }

  get loaded() {
    return this.order.length > 0 && this.order.every((n) => this.models.get(n)?.loaded);
  }

  // state: the server's state message (same scene version)
  apply(state) {
    state.m.forEach((values, i) => {
      const entry = this.models.get(this.order[i]);
      if (!entry || values.slice(0, 7).some((v) => v === null)) return;
      const r = entry.robot;
      r.position.set(values[0], values[1], values[2]);
      r.quaternion.set(values[3], values[4], values[5], values[6]);
      entry.joints.forEach((name, k) => {
        const v = values[7 + k];
        if (v !== null && r.joints[name]) r.joints[name].setJointValue(v);
      });
    });
  }

  follow(name) {
    const entry = this.models.get(name);
    if (!entry) return;
    const p = entry.robot.position;
    const delta = new THREE.Vector3(p.x, p.y, p.z).sub(this.controls.target);
    this.controls.target.add(delta);
    this.camera.position.add(delta);
  }

  setModelsVisible(visible) {
    for (const entry of this.models.values()) entry.robot.visible = visible;
  }

  render() {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }
}
