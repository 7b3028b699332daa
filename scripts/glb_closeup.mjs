// glb_closeup.mjs GLB OUT.png [QUERY]: a close look at a body of a scene.glb,
// drawn by three.js in Debian's chromium (headless, SwiftShader), as the live
// view draws it: the glb's animations at time t, the camera `d` metres from
// joint `j` of the first agent that has it, `a` radians round from its facing,
// `up` metres above it. QUERY defaults to "j=Head&d=0.5&a=0.5&t=0&up=0.05".
// For looking at the skinned body (docs/images/body-*.png); not a test.
//   node scripts/glb_closeup.mjs OUT/scene.glb face.png "j=Head&t=2"
import http from 'node:http';
import {readFileSync, existsSync} from 'node:fs';
import {createRequire} from 'node:module';
import {resolve} from 'node:path';

const [glb, out, query = 'j=Head&d=0.5&a=0.5&t=0&up=0.05'] = process.argv.slice(2);
const modules = resolve(process.env.VH_NPM_DIR || 'build/npm', 'node_modules');
const page = `<!doctype html><html><body style="margin:0">
<script type="importmap">{"imports":{"three":"/nm/three/build/three.module.js","three/addons/":"/nm/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from 'three';
import {GLTFLoader} from 'three/addons/loaders/GLTFLoader.js';
const q = new URLSearchParams(location.search);
const renderer = new THREE.WebGLRenderer({antialias: true});
renderer.setSize(900, 600);
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x777777);
scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 2.0);
sun.position.set(2, 4, 5);
scene.add(sun);
const gltf = await new GLTFLoader().loadAsync('/glb');
scene.add(gltf.scene);
const mixer = new THREE.AnimationMixer(gltf.scene);
for (const clip of gltf.animations) {
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce);
  action.clampWhenFinished = true;
  action.play();
}
mixer.setTime(Number(q.get('t') ?? 0));
gltf.scene.traverse((o) => { if (o.isSkinnedMesh) o.frustumCulled = false; });
gltf.scene.updateMatrixWorld(true);
let joint = null;
gltf.scene.traverse((o) => { if (!joint && (o.userData.name ?? o.name) === q.get('j')) joint = o; });
const at = joint.getWorldPosition(new THREE.Vector3());
const facing = new THREE.Vector3(0, 0, 1).applyQuaternion(joint.getWorldQuaternion(new THREE.Quaternion()));
facing.y = 0;
facing.normalize();
const side = new THREE.Vector3(0, 1, 0).cross(facing);
const d = Number(q.get('d') ?? 0.5), a = Number(q.get('a') ?? 0.5);
const camera = new THREE.PerspectiveCamera(30, 1.5, 0.01, 100);
camera.position.copy(at).addScaledVector(facing, d * Math.cos(a)).addScaledVector(side, d * Math.sin(a));
camera.position.y += Number(q.get('up') ?? 0.05);
camera.lookAt(at);
renderer.render(scene, camera);
window.done = true;
</script></body></html>`;

const server = http.createServer((req, res) => {
  const path = new URL(req.url, 'http://localhost').pathname;
  const file = path === '/glb' ? glb : path.startsWith('/nm/') ? modules + path.slice(3) : null;
  if (path === '/') {
    res.writeHead(200, {'content-type': 'text/html'});
    return res.end(page);
  }
  if (!file || !existsSync(file)) {
    res.writeHead(404);
    return res.end();
  }
  res.writeHead(200, {'content-type': file.endsWith('.js') ? 'text/javascript' : 'model/gltf-binary'});
  res.end(readFileSync(file));
}).listen(0, '127.0.0.1');
await new Promise((r) => server.on('listening', r));
const {chromium} = createRequire(modules + '/')('playwright-core');
const browser = await chromium.launch({
  executablePath: process.env.VH_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const tab = await browser.newPage({viewport: {width: 900, height: 600}});
  tab.on('pageerror', (e) => console.error(String(e)));
  await tab.goto(`http://127.0.0.1:${server.address().port}/?${query}`);
  await tab.waitForFunction(() => window.done, null, {timeout: 60000});
  await tab.screenshot({path: out});
} finally {
  await browser.close();
  server.close();
}
