// Joint world positions of a glb as three.js plays it: GLTFLoader + AnimationMixer (LoopRepeat, the
// default), mixer.setTime(t) for each requested time (times past the clip's end wrap, as a game loop
// plays them). Usage: node threejs_sample.mjs FILE.glb T0 T1 ... -> JSON {names, duration, positions}
// positions: [time][joint][xyz] in meters, the skin's joints in skin order (no skin: the nodes in traversal order).
import { readFileSync } from "node:fs";
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";

const [file, ...timeArgs] = process.argv.slice(2);
const data = readFileSync(file);
const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
new GLTFLoader().parse(buffer, "", (gltf) => {
  const scene = gltf.scene;
  let skinned = null;
  scene.traverse((o) => { if (o.isSkinnedMesh && !skinned) skinned = o; });
  let bones = skinned ? skinned.skeleton.bones : [];
  // no skin (exported without a mesh): the joint nodes are plain Object3Ds, in traversal order
  if (!bones.length) scene.traverse((o) => { if (o !== scene && !o.isMesh && !o.isCamera && !o.isLight) bones.push(o); });
  const clip = gltf.animations[0];
  const mixer = new THREE.AnimationMixer(scene);
  mixer.clipAction(clip).play();
  const v = new THREE.Vector3();
  const positions = timeArgs.map(Number).map((t) => {
    mixer.setTime(t);
    scene.updateMatrixWorld(true);
    return bones.map((b) => b.getWorldPosition(v).toArray());
  });
  process.stdout.write(JSON.stringify({ names: bones.map((b) => b.name), duration: clip.duration, positions }));
}, (err) => { console.error(String(err)); process.exit(1); });
