// The gallery's viewer library: the parts of three.js (pinned in package.json) that
// motiongen/gallery/static/gallery.js uses, and its GLTFLoader, bundled by `npm run build:gallery` into
// one classic script (motiongen/gallery/static/three.bundle.js), because a page opened from file://
// cannot load ES modules. Named imports let esbuild leave out the rest of three.js. One global:
// MotiongenThree.
import {
  AnimationMixer, Box3, BufferGeometry, Color, CylinderGeometry, DataTexture, DirectionalLight, Fog, Group,
  HemisphereLight, LinearFilter, LinearMipmapLinearFilter, Line, LineBasicMaterial, Mesh, MeshBasicMaterial, MeshStandardMaterial, PerspectiveCamera,
  PlaneGeometry, REVISION, RepeatWrapping, RingGeometry, SRGBColorSpace, Scene, SphereGeometry, Vector3, WebGLRenderer,
} from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";

const THREE = {
  AnimationMixer, Box3, BufferGeometry, Color, CylinderGeometry, DataTexture, DirectionalLight, Fog, Group,
  HemisphereLight, LinearFilter, LinearMipmapLinearFilter, Line, LineBasicMaterial, Mesh, MeshBasicMaterial, MeshStandardMaterial, PerspectiveCamera,
  PlaneGeometry, REVISION, RepeatWrapping, RingGeometry, SRGBColorSpace, Scene, SphereGeometry, Vector3, WebGLRenderer,
};
globalThis.MotiongenThree = { THREE, GLTFLoader, REVISION };
