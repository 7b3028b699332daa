// The live view: the scene from /scene.glb, posed by the frames streamed on
// /api/stream (stream.js interpolates them), the gaze lines, task labels, the
// narration log and the instruction box. window.vhState is the page's state
// for tests and for a look from the browser's console (docs/viewer.md).
import * as THREE from 'three';
import {GLTFLoader} from 'three/addons/loaders/GLTFLoader.js';
import {OrbitControls} from 'three/addons/controls/OrbitControls.js';
import {CSS2DRenderer, CSS2DObject} from 'three/addons/renderers/CSS2DRenderer.js';
import {PoseBuffer} from './stream.js';
import {describeEvent, frameAt, gazeMarks} from './replay.js';

// Log lines kept on the page.
const MAX_LOG = 500;
// Gaze lines are this long when nothing is fixated (metres).
const GAZE_LENGTH = 2.5;
// Label height above the root (metres, over a head).
const LABEL_HEIGHT = 2.05;

const state = {
  mode: 'live',      // or 'replay': a finished run (vhuman serve --replay)
  ready: false,      // the scene is loaded and a frame drawn
  connected: false,
  frames: 0,         // frames received
  t: 0,              // simulated time drawn
  paused: false,
  speed: 1,
  agents: {},        // by name: {root, tasks, target} as drawn
  meshes: {},        // by agent name: meshes in its body
  skinned: {},       // by agent name: its skinned body's meshes (SkinnedMesh, one per material)
  objects: {},       // by name: [x, y, z] of its base centre as drawn
  log: [],           // {kind, t, agent, text}
  errors: [],
};
window.vhState = state;

const $ = (id) => document.getElementById(id);
const view = $('view');

const renderer = new THREE.WebGLRenderer({antialias: true});
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
view.appendChild(renderer.domElement);
const labels = new CSS2DRenderer();
labels.domElement.style.position = 'absolute';
labels.domElement.style.top = '0';
labels.domElement.style.pointerEvents = 'none';
view.appendChild(labels.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0x2b3036);
scene.add(new THREE.HemisphereLight(0xffffff, 0x445566, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(3, 8, 4);
scene.add(sun);

const camera = new THREE.PerspectiveCamera(50, 1, 0.05, 200);
camera.position.set(0, 9, 7.5);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0.8, 0);
controls.update();

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  labels.setSize(w, h);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

// What the page knows of each agent: its nodes in the glb, its gaze line and label.
const bodies = new Map();
const objects = new Map();
const buffer = new PoseBuffer();
let joints = [];

function addLog(entry) {
  state.log.push(entry);
  if (state.log.length > MAX_LOG) state.log.shift();
  const log = $('log');
  const li = document.createElement('li');
  const said = entry.kind === 'narration' && entry.text.startsWith('"');
  li.className = said ? 'say' : entry.kind;
  if (entry.t !== undefined) {
    const t = document.createElement('span');
    t.className = 't';
    t.textContent = Number(entry.t).toFixed(2) + 's';
    li.appendChild(t);
  }
  if (entry.agent) {
    const a = document.createElement('span');
    a.className = 'agent';
    a.textContent = entry.agent + ': ';
    li.appendChild(a);
  }
  li.appendChild(document.createTextNode(entry.text));
  log.appendChild(li);
  while (log.children.length > MAX_LOG) log.removeChild(log.firstChild);
  log.scrollTop = log.scrollHeight;
}

// GLTFLoader makes node names unique ("Hips", "Hips_1", ...) and keeps the
// glb's own in userData.name: nodes are found by that.
function gltfName(node) {
  return node.userData.name ?? node.name;
}

function byGltfName(root, name) {
  let found = null;
  root.traverse((node) => { if (!found && gltfName(node) === name) found = node; });
  return found;
}

// A body's joint nodes, in the order the frames list the joints.
function findJoints(root) {
  const found = new Array(joints.length).fill(null);
  root.traverse((node) => {
    const i = joints.indexOf(gltfName(node));
    if (i >= 0 && !found[i]) found[i] = node;
  });
  return found;
}

// skin: the agent's skinned body (the glb's NAME_body, posed by the joints
// under node), or null.
function addBody(name, node, skin = null) {
  const material = new THREE.LineBasicMaterial({color: 0xffe066});
  const geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
  const gaze = new THREE.Line(geometry, material);
  gaze.frustumCulled = false;
  scene.add(gaze);
  const div = document.createElement('div');
  div.className = 'label';
  const label = new CSS2DObject(div);
  scene.add(label);
  let meshes = 0, skinned = 0;
  node.traverse((n) => { if (n.isMesh) ++meshes; });
  skin?.traverse((n) => {
    if (!n.isSkinnedMesh) return;
    ++meshes;
    ++skinned;
    // Its bounds are the bind pose's: a body that walks away would be culled.
    n.frustumCulled = false;
  });
  state.meshes[name] = meshes;
  state.skinned[name] = skinned;
  bodies.set(name, {node, joints: findJoints(node), gaze, label, div, text: ''});
  for (const select of [$('agent'), $('camera')]) {
    const o = document.createElement('option');
    o.value = o.textContent = name;
    select.appendChild(o);
  }
}

function poseBody(body, a) {
  const [hips] = body.joints;
  if (hips) hips.position.set(a.hips[0], a.hips[1], a.hips[2]);
  for (let j = 0; j < body.joints.length; ++j) {
    const node = body.joints[j];
    if (node && a.pose.length >= 4 * (j + 1))
      node.quaternion.set(a.pose[4 * j], a.pose[4 * j + 1], a.pose[4 * j + 2], a.pose[4 * j + 3]);
  }
  drawOverlay(body, a);
}

// The gaze line, the label and the page's state for an agent: a = {name,
// root, eye, gaze, target, tasks}.
function drawOverlay(body, a) {
  body.gaze.visible = body.label.visible = true;
  const eye = new THREE.Vector3(...a.eye);
  let end = eye.clone().addScaledVector(new THREE.Vector3(...a.gaze), GAZE_LENGTH);
  // A person looked at: the point between the eyes (a skinned body's own
  // bounds stay those of its bind pose).
  const person = a.target && !objects.has(a.target) ? bodies.get(a.target) : null;
  const face = person && !person.standIn ? eyesOf(person) : null;
  const target = a.target && (objects.get(a.target) || person?.node);
  if (face) end = face;
  else if (target) {
    const box = new THREE.Box3().setFromObject(target);
    if (!box.isEmpty()) end = box.getCenter(new THREE.Vector3());
  }
  body.gaze.geometry.setFromPoints([eye, end]);
  body.label.position.set(a.root[0], a.root[1] + LABEL_HEIGHT, a.root[2]);
  const text = a.name + (a.tasks.length ? ': ' + a.tasks.map((t) => t.replaceAll('_', ' ')).join(', ') : '');
  if (text !== body.text) {
    body.text = text;
    body.div.textContent = text;
  }
  state.agents[a.name] = {root: a.root, tasks: a.tasks, target: a.target};
}

// An agent the glb does not have (one a story brings in later) is drawn as
// a capsule of its height at its root.
function addStandIn(a) {
  const height = Math.max(a.eye[1] + 0.1, 0.5);
  const geometry = new THREE.CapsuleGeometry(0.2, height - 0.4, 4, 12);
  geometry.translate(0, height / 2, 0);
  const node = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({color: 0x8899aa}));
  node.name = a.name;
  scene.add(node);
  addBody(a.name, node);
  bodies.get(a.name).standIn = true;
}

// The replay: the glb's own animation, scrubbed; the trace's frames for the
// gaze, tasks and roots, and its events for the log.
let replay = null;
let lastNow = 0;

function startReplay(gltf, trace) {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  for (const clip of gltf.animations) {
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce);
    action.clampWhenFinished = true;
    action.play();
  }
  replay = {mixer, trace, time: 0, playing: false, speed: 1, shown: 0};
  state.mode = 'replay';
  state.duration = trace.duration;
  state.paused = true;
  $('instruct').hidden = true;
  $('timeline').hidden = false;
  const scrub = $('scrub');
  scrub.max = String(trace.duration);
  scrub.step = String(1 / trace.fps);
  scrub.addEventListener('input', () => { replay.time = Number(scrub.value); });
  // An address ending in #t=SECONDS (what `vhuman test` prints for a failed
  // expectation) opens the run at that time.
  const at = /(?:^#|&)t=([0-9]+(?:\.[0-9]+)?)/.exec(location.hash);
  if (at) replay.time = Math.min(Number(at[1]), trace.duration);
  const marks = $('marks');
  for (const m of gazeMarks(trace.events, trace.duration)) {
    const span = document.createElement('span');
    span.className = m.level;
    span.style.left = (100 * m.at).toFixed(3) + '%';
    span.title = `${m.t.toFixed(2)} s ${m.agent}`;
    marks.appendChild(span);
  }
  state.marks = marks.children.length;
  showStatus();
}

function eyesOf(body) {
  const left = body.joints[joints.indexOf('LeftEye')], right = body.joints[joints.indexOf('RightEye')];
  if (!left || !right) return null;
  return left.getWorldPosition(new THREE.Vector3()).add(right.getWorldPosition(new THREE.Vector3())).multiplyScalar(0.5);
}

function renderReplay(now) {
  const dt = Math.min((now - lastNow) / 1000, 0.1);
  if (replay.playing) {
    replay.time = Math.min(replay.time + dt * replay.speed, replay.trace.duration);
    if (replay.time >= replay.trace.duration) {
      replay.playing = false;
      state.paused = true;
      showStatus();
    }
    $('scrub').value = String(replay.time);
  }
  replay.mixer.setTime(replay.time);
  scene.updateMatrixWorld(true);
  const frame = frameAt(replay.trace.frames, replay.time);
  for (const [name, body] of bodies) {
    const a = frame && frame.agents[name];
    const eye = a && eyesOf(body);
    if (!a || !eye) {
      body.gaze.visible = body.label.visible = false;
      continue;
    }
    drawOverlay(body, {name, root: a.root, eye: eye.toArray(), gaze: a.gaze_dir, target: a.gaze_target, tasks: a.tasks});
  }
  // The log holds the events up to the time shown; scrubbing back starts it again.
  const events = replay.trace.events;
  if (replay.shown > 0 && events[replay.shown - 1].t > replay.time) {
    replay.shown = 0;
    state.log = [];
    $('log').replaceChildren();
  }
  while (replay.shown < events.length && events[replay.shown].t <= replay.time) {
    const line = describeEvent(events[replay.shown++], [...bodies.keys()]);
    if (line) addLog(line);
  }
  state.t = replay.time;
  state.ready = true;
  $('clock').textContent = `${replay.time.toFixed(2)} / ${replay.trace.duration.toFixed(2)} s`;
}

function render(now) {
  if (replay) renderReplay(now);
  lastNow = now;
  const s = replay ? null : buffer.sample(now);
  if (s) {
    for (const a of s.agents) {
      if (!bodies.has(a.name)) addStandIn(a);
      const body = bodies.get(a.name);
      if (body.standIn) body.node.position.set(a.root[0], a.root[1], a.root[2]);
      poseBody(body, a);
    }
    for (const o of s.objects) {
      const node = objects.get(o.name);
      if (!node) continue;
      node.visible = !o.gone;
      if (!o.gone) {
        node.position.set(o.position[0], o.position[1], o.position[2]);
        node.quaternion.setFromAxisAngle(new THREE.Vector3(0, 1, 0), o.yaw);
        state.objects[o.name] = o.position;
      } else {
        delete state.objects[o.name];
      }
    }
    state.t = s.t;
    state.ready = true;
    const follow = state.agents[$('camera').value];
    if (follow) {
      // The camera keeps its offset from the followed agent, a metre above its root.
      const at = new THREE.Vector3(follow.root[0], follow.root[1] + 0.9, follow.root[2]);
      camera.position.add(at.clone().sub(controls.target));
      controls.target.copy(at);
    }
  }
  controls.update();
  renderer.render(scene, camera);
  labels.render(scene, camera);
}

function showStatus() {
  const s = state.mode === 'replay' ? `replay · ×${state.speed}${state.paused ? ' · paused' : ''}`
      : state.connected ? `t ${state.t.toFixed(1)} s · ×${state.speed}${state.paused ? ' · paused' : ''}` : 'reconnecting…';
  $('status').textContent = s;
  $('pause').textContent = state.paused ? (state.mode === 'replay' ? 'Play' : 'Resume') : 'Pause';
}

async function post(path, body) {
  const res = await fetch(path, {method: 'POST', headers: {'Content-Type': 'application/json'}, body: JSON.stringify(body)});
  const json = await res.json().catch(() => ({error: `HTTP ${res.status}`}));
  return {ok: res.ok, json};
}

$('instruct').addEventListener('submit', async (e) => {
  e.preventDefault();
  const text = $('text').value.trim();
  if (!text) return;
  $('text').value = '';
  const {ok, json} = await post('/api/instruct', {text, agent: $('agent').value});
  if (!ok) addLog({kind: 'error', text: json.error});
  else if (json.reply) addLog({kind: 'reply', text: json.reply.trimEnd()});
});
$('pause').addEventListener('click', () => {
  if (!replay) return post('/api/control', {paused: !state.paused});
  // At the end, play starts again from the beginning.
  if (!replay.playing && replay.time >= replay.trace.duration) replay.time = 0;
  replay.playing = !replay.playing;
  state.paused = !replay.playing;
  showStatus();
});
$('speed').addEventListener('change', () => {
  if (!replay) return post('/api/control', {speed: Number($('speed').value)});
  replay.speed = state.speed = Number($('speed').value);
  showStatus();
});

function connect() {
  const source = new EventSource('/api/stream');
  source.addEventListener('open', () => { state.connected = true; showStatus(); });
  // The browser reconnects by itself (the server asks for a second's wait).
  source.addEventListener('error', () => { state.connected = false; showStatus(); });
  source.addEventListener('log', (e) => addLog(JSON.parse(e.data)));
  source.addEventListener('frame', (e) => {
    const frame = JSON.parse(e.data);
    buffer.push(frame, performance.now());
    ++state.frames;
    if (frame.paused !== state.paused || frame.speed !== state.speed) {
      state.paused = frame.paused;
      state.speed = frame.speed;
      $('speed').value = String(frame.speed);
    }
    showStatus();
  });
}

// For tests that check the rendered image itself: where an agent's Hips are
// on the canvas (device pixels from the top left), and the median colour of
// the 5 × 5 pixels around a point of a frame drawn now (read straight after
// drawing, while the drawing buffer still holds it; the median, so an edge or
// a gaze line across the patch does not shift it).
function screenOf(name) {
  const body = bodies.get(name);
  if (!body) return null;
  const p = (body.joints[0] ?? body.node).getWorldPosition(new THREE.Vector3()).project(camera);
  const {width, height} = renderer.domElement;
  return [Math.round(((p.x + 1) / 2) * width), Math.round(((1 - p.y) / 2) * height)];
}

function pixelAt([x, y]) {
  renderer.render(scene, camera);
  const gl = renderer.getContext();
  const px = new Uint8Array(4 * 25);
  gl.readPixels(x - 2, gl.drawingBufferHeight - 1 - y - 2, 5, 5, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return [0, 1, 2].map((c) => Array.from({length: 25}, (_, i) => px[4 * i + c]).sort((a, b) => a - b)[12]);
}
window.vhProbe = {screenOf, pixelAt};

async function start() {
  const info = await (await fetch('/api/state')).json();
  joints = info.joints;
  const gltf = await new GLTFLoader().loadAsync('/scene.glb');
  scene.add(gltf.scene);
  for (const name of info.agents) {
    const node = byGltfName(gltf.scene, name);
    if (node) addBody(name, node, byGltfName(gltf.scene, name + '_body'));
  }
  for (const name of info.objects) {
    const node = byGltfName(gltf.scene, name);
    if (!node) continue;
    objects.set(name, node);
    state.objects[name] = node.position.toArray();
  }
  state.paused = info.paused;
  state.speed = info.speed;
  $('speed').value = String(info.speed);
  if (info.mode === 'replay') startReplay(gltf, await (await fetch('/api/trace')).json());
  else connect();
  renderer.setAnimationLoop(render);
}

start().catch((err) => {
  state.errors.push(String(err));
  addLog({kind: 'error', text: 'the view could not start: ' + err.message});
});
