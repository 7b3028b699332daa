// gltf_three.mjs NODE_MODULES OUT: loads OUT/scene.glb with three.js's
// GLTFLoader (npm `three`, in node: GLTFLoader.parse on the file's bytes) and
// checks it against OUT/trace.json: each agent a SkinnedMesh bound to a
// Skeleton of the body's joints, one AnimationClip per agent as long as the
// story, and the skinned body, posed by its clip, as tall as the agent.
// Prints what it measured; exits 1 on a failed check.
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, out] = process.argv.slice(2);
const THREE = await import(pathToFileURL(path.join(modules, 'three/build/three.module.js')).href);
const { GLTFLoader } = await import(pathToFileURL(path.join(modules, 'three/examples/jsm/loaders/GLTFLoader.js')).href);

const trace = JSON.parse(readFileSync(path.join(out, 'trace.json'), 'utf8'));
const bytes = readFileSync(path.join(out, 'scene.glb'));
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));

let failed = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok' : 'FAILED'}: ${what}`);
  if (!ok) failed = 1;
}
const nameOf = (o) => o.userData.name ?? o.name;
const FACE = ['Jaw', 'LeftEyelid', 'RightEyelid', 'LeftEye', 'RightEye', 'Head', 'LeftHand', 'RightToeBase'];

gltf.scene.updateMatrixWorld(true);
for (const agent of trace.agents) {
  const name = agent.name;
  const skinned = [];
  gltf.scene.traverse((o) => {
    if (!o.isSkinnedMesh) return;
    for (let p = o; p; p = p.parent) if (nameOf(p) === `${name}_body`) { skinned.push(o); break; }
  });
  check(skinned.length > 0, `${name}: ${skinned.length} SkinnedMesh primitives`);
  if (!skinned.length) continue;
  const bones = skinned[0].skeleton.bones.map(nameOf);
  check(bones.length >= 27 && FACE.every((j) => bones.includes(j)),
        `${name}: a Skeleton of ${bones.length} joints with the face's (${bones.slice(-3).join(', ')})`);
  check(skinned.every((m) => m.skeleton === skinned[0].skeleton), `${name}: every primitive shares one skeleton`);
  const hips = skinned[0].skeleton.bones[bones.indexOf('Hips')];
  let root = hips;
  while (root.parent && nameOf(root) !== name) root = root.parent;
  check(nameOf(root) === name, `${name}: the skeleton hangs from the agent's node`);

  const clips = gltf.animations.filter((c) => c.name === name);
  check(clips.length === 1, `${name}: ${clips.length} AnimationClip named after it`);
  if (clips.length !== 1) continue;
  const clip = clips[0];
  const tol = 1.5 / trace.fps;
  check(Math.abs(clip.duration - trace.duration) <= tol,
        `${name}: clip duration ${clip.duration.toFixed(3)} s, story ${trace.duration.toFixed(3)} s`);
  const targets = new Set(clip.tracks.map((t) => t.name.split('.')[0]));
  check(clip.tracks.length >= bones.length + 1, `${name}: ${clip.tracks.length} tracks over ${targets.size} nodes`);

  // Posed at the clip's end: the skinned body's box, crown to soles.
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce);  // as the viewer plays it: held at the end
  action.clampWhenFinished = true;
  action.play();
  mixer.setTime(clip.duration);
  gltf.scene.updateMatrixWorld(true);
  const box = new THREE.Box3();
  for (const m of skinned) {
    m.skeleton.update();
    m.computeBoundingBox();
    box.union(m.boundingBox.clone().applyMatrix4(m.matrixWorld));
  }
  const tall = box.max.y - Math.max(box.min.y, 0);
  check(Math.abs(tall - agent.height) < 0.04,
        `${name}: the posed skinned body stands ${tall.toFixed(3)} m, the agent ${agent.height} m`);
  mixer.stopAllAction();
  mixer.uncacheRoot(gltf.scene);
}
process.exit(failed);
