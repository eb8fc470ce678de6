// The gallery's viewer library: three.js (pinned in package.json) and its GLTFLoader, bundled by
// `npm run build:gallery` into one classic script (motiongen/gallery/static/three.bundle.js), because
// a page opened from file:// cannot load ES modules. It defines one global, MotiongenThree.
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";

globalThis.MotiongenThree = { THREE, GLTFLoader, REVISION: THREE.REVISION };
