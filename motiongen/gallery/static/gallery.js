/* motiongen review gallery: plays every clip of a batch, offline, from file:// or any static server.
 *
 * A classic script (file:// pages cannot import ES modules). It needs window.MotiongenThree (three.js
 * and GLTFLoader, gallery/three.bundle.js) and is fed by gallery/data.js (MotiongenGallery.load) and
 * one script per clip (MotiongenGallery.receive), loaded when its tile scrolls into view.
 *
 * Rendering: one page-sized WebGL canvas (the "stage") lies behind the page, fixed to the window;
 * each frame draws every visible tile's clip into the rectangle of that tile's view, which is a
 * transparent window in the page (browsers allow only a few WebGL contexts: thousands of tiles share
 * one, and one canvas composites far faster than one per tile). Tiles out of view are not drawn.
 * All text from the manifest goes through textContent, never innerHTML. World units are meters, +Y up (as in the assets).
 */
(function () {
  "use strict";

  const { THREE, GLTFLoader } = window.MotiongenThree;
  const MAX_LOADING = 32;              // payload scripts in flight at once (about a screenful)
  const MAX_PARSED = 160;              // parsed clips kept; the least recently seen are disposed
  const BACKGROUND = 0x20242b;
  const STORAGE_PREFIX = "motiongen-review:";

  const state = {
    data: null, tiles: [], byKey: new Map(), visible: new Set(), rejected: new Set(),
    queue: [], loading: 0, parsedOrder: [], errors: [], viewerScriptMs: performance.now(),
    // timings, ms since navigation started (performance.now()'s origin)
    dataMs: null, tilesBuiltMs: null, firstTileMs: null, allVisibleMs: null, initialVisible: null, viewer: null, frameCount: 0,
    tileDraws: 0, received: new Set(),
  };

  // ------------------------------------------------------------------------------------------------
  // small DOM helpers (text only)

  function el(tag, className, text) {
    const e = document.createElement(tag);
    if (className) e.className = className;
    if (text !== undefined && text !== null) e.textContent = String(text);
    return e;
  }

  function fmt(value, digits) {
    return value === null || value === undefined ? "–" : Number(value).toFixed(digits);
  }

  function reportError(message) {
    state.errors.push(String(message));
    const bar = document.getElementById("errors");
    if (bar) {
      bar.hidden = false;
      bar.textContent = state.errors.slice(-3).join(" · ");
    }
  }

  // ------------------------------------------------------------------------------------------------
  // clips: a glTF scene with its animation, or read-back joint positions, behind one interface:
  //   root (Object3D added to the scene while drawn), duration (s), setTime(t), joints() -> Float32Array
  //   (J*3 world positions after setTime), names, parents, height (m), dispose()

  const boneGeometry = new THREE.CylinderGeometry(0.018, 0.018, 1, 6, 1).translate(0, 0.5, 0);
  const jointGeometry = new THREE.SphereGeometry(0.03, 8, 6);
  const stickMaterial = new THREE.MeshStandardMaterial({ color: 0xcfcfcf, roughness: 0.7 });   // the grey of the body mesh
  const UP = new THREE.Vector3(0, 1, 0);

  function makeSticks(parents) {
    // One cylinder per bone and one sphere per joint, placed from world positions each frame.
    const group = new THREE.Group();
    const bones = parents.map((p) => {
      if (p < 0) return null;
      const m = new THREE.Mesh(boneGeometry, stickMaterial);
      group.add(m);
      return m;
    });
    const joints = parents.map(() => {
      const m = new THREE.Mesh(jointGeometry, stickMaterial);
      group.add(m);
      return m;
    });
    const a = new THREE.Vector3(), b = new THREE.Vector3(), d = new THREE.Vector3();
    group.userData.place = function (pos) {
      for (let j = 0; j < parents.length; j++) {
        a.set(pos[3 * j], pos[3 * j + 1], pos[3 * j + 2]);
        joints[j].position.copy(a);
        const p = parents[j];
        if (p < 0) continue;
        b.set(pos[3 * p], pos[3 * p + 1], pos[3 * p + 2]);
        d.subVectors(a, b);
        const len = d.length();
        const m = bones[j];
        m.position.copy(b);
        m.scale.set(1, Math.max(len, 1e-6), 1);
        if (len > 1e-9) m.quaternion.setFromUnitVectors(UP, d.divideScalar(len));
      }
    };
    return group;
  }

  function gltfClip(gltf) {
    const scene = gltf.scene;
    const parser = gltf.parser;
    const json = parser.json;
    const byNode = new Map();
    scene.traverse((o) => {
      const a = parser.associations.get(o);
      if (a && a.nodes !== undefined && !o.isMesh && !byNode.has(a.nodes)) byNode.set(a.nodes, o);
    });
    let jointNodes;
    if (json.skins && json.skins.length) jointNodes = json.skins[0].joints.slice();
    else jointNodes = [...byNode.keys()].filter((n) => json.nodes[n].mesh === undefined).sort((x, y) => x - y);
    const joints = jointNodes.map((n) => byNode.get(n));
    const index = new Map(joints.map((o, i) => [o, i]));
    const parents = joints.map((o) => (o.parent && index.has(o.parent) ? index.get(o.parent) : -1));
    const names = jointNodes.map((n) => json.nodes[n].name || "node" + n);
    let hasMesh = false;
    scene.traverse((o) => { if (o.isSkinnedMesh || o.isMesh) { hasMesh = true; o.frustumCulled = false; } });
    const root = new THREE.Group();
    root.add(scene);
    const sticks = hasMesh ? null : makeSticks(parents);
    if (sticks) root.add(sticks);
    const mixer = new THREE.AnimationMixer(scene);
    const animation = gltf.animations[0];
    const duration = animation ? animation.duration : 0;
    if (animation) mixer.clipAction(animation).play();
    const out = new Float32Array(joints.length * 3);
    const v = new THREE.Vector3();
    const clip = {
      root, duration, names, parents,
      setTime(t) {
        if (animation) mixer.setTime(duration > 0 ? t % duration : 0);
        scene.updateMatrixWorld(true);
        for (let j = 0; j < joints.length; j++) {
          joints[j].getWorldPosition(v);
          out[3 * j] = v.x; out[3 * j + 1] = v.y; out[3 * j + 2] = v.z;
        }
        if (sticks) sticks.userData.place(out);
      },
      // exact joint positions at a time (no wrap at the end: the last key of a loop is its closing key)
      jointsAt(t) {
        if (animation) mixer.setTime(t);
        scene.updateMatrixWorld(true);
        const r = [];
        for (let j = 0; j < joints.length; j++) { joints[j].getWorldPosition(v); r.push([v.x, v.y, v.z]); }
        return r;
      },
      joints() { return out; },
      dispose() {
        mixer.stopAllAction();
        scene.traverse((o) => {
          if (o.geometry) o.geometry.dispose();
          if (o.material) [].concat(o.material).forEach((m) => { for (const k in m) if (m[k] && m[k].isTexture) m[k].dispose(); m.dispose(); });
        });
      },
    };
    clip.height = clipHeight(clip);
    return clip;
  }

  function positionsClip(payload) {
    const bytes = decodeBase64(payload.data);
    const frames = payload.frames, J = payload.joints, fps = payload.fps;
    const data = new Float32Array(bytes.buffer, bytes.byteOffset, frames * J * 3);
    const root = new THREE.Group();
    const sticks = makeSticks(payload.parents);
    root.add(sticks);
    const out = new Float32Array(J * 3);
    const duration = frames > 1 ? (frames - 1) / fps : 0;
    function sample(t, target) {
      const f = Math.min(Math.max(t * fps, 0), frames - 1);
      const f0 = Math.floor(f), f1 = Math.min(f0 + 1, frames - 1), w = f - f0;
      for (let i = 0; i < J * 3; i++) target[i] = data[f0 * J * 3 + i] * (1 - w) + data[f1 * J * 3 + i] * w;
    }
    const clip = {
      root, duration, names: payload.names, parents: payload.parents,
      setTime(t) { sample(duration > 0 ? t % duration : 0, out); sticks.userData.place(out); },
      jointsAt(t) { const r = new Float32Array(J * 3); sample(t, r); const a = []; for (let j = 0; j < J; j++) a.push([r[3 * j], r[3 * j + 1], r[3 * j + 2]]); return a; },
      joints() { return out; },
      dispose() {},
    };
    clip.height = clipHeight(clip);
    return clip;
  }

  function clipHeight(clip) {
    // the figure's standing height, for framing: the tallest of a few instants (a clip may start crouched)
    let h = 0.5;
    for (let i = 0; i <= 8; i++) {
      clip.setTime(clip.duration * i / 8 * 0.999);
      h = Math.max(h, heightOf(clip.joints()));
    }
    clip.setTime(0);
    return h;
  }

  function heightOf(pos) {
    let lo = Infinity, hi = -Infinity;
    for (let i = 1; i < pos.length; i += 3) { lo = Math.min(lo, pos[i]); hi = Math.max(hi, pos[i]); }
    return Number.isFinite(hi - lo) ? Math.max(hi - lo, 0.5) : 1.8;
  }

  function decodeBase64(text) {
    if (typeof Uint8Array.fromBase64 === "function") return Uint8Array.fromBase64(text);   // native where the browser has it
    const bin = atob(text);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return bytes;
  }

  function hipsOf(clip, target) {
    const p = clip.joints();
    // the first root joint whose parent is not a joint: the hips (or the rig's root above them)
    let j = clip.parents.findIndex((q) => q < 0);
    if (j < 0) j = 0;
    // a rig's separate root stays on the floor: follow its first child instead
    const child = clip.parents.indexOf(j);
    if (child >= 0 && p[3 * j + 1] < 0.3 && p[3 * child + 1] > p[3 * j + 1]) j = child;
    return target.set(p[3 * j], p[3 * j + 1], p[3 * j + 2]);
  }

  // ------------------------------------------------------------------------------------------------
  // payload loading (script tags: allowed from file://, unlike fetch)

  const loader = new GLTFLoader();

  function requestPayload(tile) {
    if (!tile.payload || tile.clip || tile.requested) return;
    tile.requested = true;
    state.queue.push(tile);
    pump();
  }

  function pump() {
    while (state.loading < MAX_LOADING && state.queue.length) {
      const tile = state.queue.shift();
      if (tile.clip) continue;
      state.loading++;
      const s = document.createElement("script");
      s.src = "gallery/" + tile.payload;
      s.onerror = () => { state.loading--; markFailed(tile, "could not load " + tile.payload); reportError(tile.failed); s.remove(); pump(); };
      s.onload = () => {
        s.remove();
        if (!state.received.has(tile.key)) {   // a script that did not hand over its clip (damaged file)
          state.loading = Math.max(0, state.loading - 1);
          markFailed(tile, tile.payload + " did not deliver its clip");
          reportError(tile.failed);
          pump();
        }
      };
      document.head.appendChild(s);
    }
  }

  function receive(key, payload) {
    state.received.add(key);
    const tiles = state.byKey.get(key) || [];
    const done = (clip) => {
      state.loading = Math.max(0, state.loading - 1);
      for (const tile of tiles) attachClip(tile, clip);
      pump();
    };
    const fail = (err) => {
      state.loading = Math.max(0, state.loading - 1);
      for (const tile of tiles) markFailed(tile, String(err && err.message ? err.message : err));
      reportError("clip " + key + ": " + (err && err.message ? err.message : err));
      pump();
    };
    try {
      if (payload.type === "glb") loader.parse(decodeBase64(payload.data).buffer, "", (g) => done(gltfClip(g)), fail);
      else if (payload.type === "gltf") loader.parse(payload.data, "", (g) => done(gltfClip(g)), fail);
      else if (payload.type === "positions") done(positionsClip(payload));
      else fail("unknown payload type " + payload.type);
    } catch (e) { fail(e); }
  }

  function markFailed(tile, message) {
    // a tile with nothing to play says why, as text, where its picture would be
    tile.failed = message;
    if (tile.view) tile.view.replaceChildren(el("div", "tile-error", "cannot play: " + message));
  }

  function attachClip(tile, clip) {
    if (state.firstClipMs === undefined) state.firstClipMs = performance.now();
    state.lastClipMs = performance.now();
    tile.clip = clip;
    tile.t0 = performance.now();
    state.parsedOrder.push(tile);
    while (state.parsedOrder.length > MAX_PARSED) {
      const old = state.parsedOrder.find((x) => !state.visible.has(x) && x !== (state.viewer && state.viewer.tile));
      if (!old) break;
      state.parsedOrder.splice(state.parsedOrder.indexOf(old), 1);
      old.clip.dispose();
      old.clip = null;
      old.requested = false;
    }
  }

  // ------------------------------------------------------------------------------------------------
  // the shared renderer and scene

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  scene.fog = new THREE.Fog(BACKGROUND, 8, 22);   // the floor fades out instead of ending in a hard edge
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444a55, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, 6, 4);
  scene.add(sun);
  const grid = makeFloor();
  scene.add(grid);
  const pathGroup = new THREE.Group();   // the large view's root path
  scene.add(pathGroup);

  function makeFloor() {
    // A 40 x 40 m floor of 1-m cells: a textured plane, not line segments (lines that reach behind the
    // camera are dropped whole by some GL implementations, SwiftShader among them; triangles are clipped).
    // The cell texture is made from bytes, not drawn on a 2D canvas: the first 2D canvas of a page can
    // take a few hundred ms to set up on software GL, before anything else can run.
    const N = 64, px = new Uint8Array(N * N * 4);
    for (let y = 0; y < N; y++) {
      for (let x = 0; x < N; x++) {
        const line = x < 2 || x >= N - 2 || y < 2 || y >= N - 2;
        const i = 4 * (y * N + x);
        px[i] = line ? 0x73 : 0x26; px[i + 1] = line ? 0x7c : 0x2a; px[i + 2] = line ? 0x8e : 0x32; px[i + 3] = 255;
      }
    }
    const texture = new THREE.DataTexture(px, N, N);
    texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
    texture.repeat.set(40, 40);
    texture.magFilter = THREE.LinearFilter;
    texture.minFilter = THREE.LinearMipmapLinearFilter;
    texture.generateMipmaps = true;
    texture.colorSpace = THREE.SRGBColorSpace;
    texture.needsUpdate = true;
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(40, 40).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ map: texture }));
    floor.renderOrder = -1;
    return floor;
  }

  let stageRenderer = null;
  function stage() {
    if (!stageRenderer) {
      const canvas = document.getElementById("stage");
      // No MSAA: at tile size it costs more than it shows (software GL on review machines without a GPU).
      // The drawing buffer is kept so what a frame drew can be read back (tests, screenshots).
      stageRenderer = new THREE.WebGLRenderer({ canvas, antialias: false, alpha: true, preserveDrawingBuffer: true });
      stageRenderer.setPixelRatio(1);
      stageRenderer.autoClear = false;
      stageRenderer.setScissorTest(true);
    }
    return stageRenderer;
  }

  const camera = new THREE.PerspectiveCamera(35, 1, 0.05, 200);
  const hips = new THREE.Vector3();

  function frameCamera(cam, clip, target) {
    const d = clip.height * 2.1 + 0.6;
    cam.position.set(target.x + d * 0.55, clip.height * 0.55 + d * 0.22, target.z + d * 0.83);
    cam.lookAt(target.x, clip.height * 0.45, target.z);
  }

  function drawClip(r, cam, clip, t, follow) {
    clip.setTime(t);
    hipsOf(clip, hips);
    if (follow) {
      frameCamera(cam, clip, hips);
      grid.position.set(Math.round(hips.x), 0, Math.round(hips.z));   // whole cells: the floor seems endless
    }
    scene.add(clip.root);
    r.render(scene, cam);
    scene.remove(clip.root);
  }

  // ------------------------------------------------------------------------------------------------
  // tiles

  function tileTime(tile, now) {
    return ((now - tile.t0) / 1000) % Math.max(tile.clip.duration, 1e-3);
  }

  function showTile(tile) {
    fillTile(tile);
    state.visible.add(tile);
  }

  function hideTile(tile) {
    state.visible.delete(tile);
  }

  function buildTile(t) {
    // Only the tile's box: its content is made when it first comes into view (fillTile), so a page of
    // thousands of clips does not build tens of thousands of elements before it can draw.
    const root = el("article", "tile");
    root.tabIndex = 0;
    t.element = root;
    root.dataset.id = String(t.id);
    return root;
  }

  function fillTile(t) {
    if (t.view) return;
    const root = t.element;
    const view = el("div", "tile-view");   // transparent: the stage shows through
    const name = el("div", "tile-name", t.name);
    name.title = t.files.map((f) => f.path).join("\n");
    // seed and length first: a long model or kind list is what gets cut with an ellipsis, never the seed
    const line1 = el("div", "tile-line", ["seed " + t.seed, t.seconds.toFixed(1) + " s", t.model, t.kinds.join("+") || "any"].join(" · "));
    line1.title = line1.textContent;
    const figures = el("div", "tile-line tile-figures",
      "IK " + fmt(t.ik_max_mm, 1) + " mm max · skating " + fmt(t.skating, 3));
    figures.title = "IK residual: the largest distance (mm) of a solved joint from the generated target; mean " +
      fmt(t.ik_mean_mm, 2) + " mm.\nFoot skating: share of low foot frames sliding (before the cleanup " + fmt(t.skating_before, 3) + ").";
    const formats = el("div", "tile-line tile-formats", t.files.map((f) => f.format).join(" ") + (t.loop ? " · loop" : "") + (t.rig ? " · rig " + t.rig : ""));
    const reject = el("button", "tile-reject", "reject");
    reject.type = "button";
    reject.title = "Mark this clip rejected (saved in review.json; motiongen run JOB --redo review.json remakes it with a new seed)";
    root.append(view, name, line1, figures, formats, reject);
    t.view = view;
    t.rejectButton = reject;
    if (t.error || t.failed) markFailed(t, t.failed || t.error);
    if (state.rejected.has(reviewKey(t))) markRejected(t, true);
  }

  function reviewKey(t) { return t.group + "/" + t.index + "/" + t.seed; }

  function markRejected(t, on) {
    t.element.classList.toggle("rejected", on);
    if (t.rejectButton) t.rejectButton.textContent = on ? "rejected ✕" : "reject";
  }

  function toggleReject(t, value) {
    const k = reviewKey(t);
    const on = value === undefined ? !state.rejected.has(k) : value;
    if (on) state.rejected.add(k); else state.rejected.delete(k);
    markRejected(t, on);
    saveLocal();
    updateCounts();
    if (state.viewer && state.viewer.tile === t) updateViewerInfo();
  }

  function storageKey() { return STORAGE_PREFIX + (state.data.job_sha256 || state.data.title); }

  function saveLocal() {
    try { localStorage.setItem(storageKey(), JSON.stringify([...state.rejected])); } catch (e) { /* storage off */ }
  }

  function loadLocal() {
    try { return JSON.parse(localStorage.getItem(storageKey()) || "[]"); } catch (e) { return []; }
  }

  function review() {
    const rejected = state.tiles.filter((t) => state.rejected.has(reviewKey(t))).map((t) => ({
      group: t.group, index: t.index, seed: t.seed, paths: t.files.map((f) => f.path), note: "",
    }));
    return { format: "motiongen-review", version: 1, job_sha256: state.data.job_sha256 || null, rejected };
  }

  function downloadReview() {
    const blob = new Blob([JSON.stringify(review(), null, 1) + "\n"], { type: "application/json" });
    const a = el("a");
    a.href = URL.createObjectURL(blob);
    a.download = "review.json";
    document.body.appendChild(a);
    a.click();
    setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
  }

  // ------------------------------------------------------------------------------------------------
  // filters and sorting

  const SORTS = {
    order: (a, b) => a.id - b.id,
    name: (a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : a.id - b.id),
    seed: (a, b) => a.seed - b.seed || a.id - b.id,
    seconds: (a, b) => b.seconds - a.seconds || a.id - b.id,
    ik: (a, b) => b.ik_max_mm - a.ik_max_mm || a.id - b.id,
    skating: (a, b) => (b.skating || 0) - (a.skating || 0) || a.id - b.id,
  };

  function controls() {
    return {
      search: document.getElementById("search"), kind: document.getElementById("kind"),
      model: document.getElementById("model"), group: document.getElementById("group"),
      review: document.getElementById("review"), sort: document.getElementById("sort"),
      maxIk: document.getElementById("max-ik"), maxSkating: document.getElementById("max-skating"),
    };
  }

  function fillSelect(select, values, allLabel) {
    select.replaceChildren();
    const all = el("option", null, allLabel);
    all.value = "";
    select.appendChild(all);
    for (const v of values) {
      const o = el("option", null, v);
      o.value = v;
      select.appendChild(o);
    }
  }

  function matches(t, c) {
    const q = c.search.value.trim().toLowerCase();
    if (q && !(t.name.toLowerCase().includes(q) || t.group.toLowerCase().includes(q) || String(t.seed) === q)) return false;
    if (c.kind.value && !t.kinds.includes(c.kind.value)) return false;
    if (c.model.value && t.model !== c.model.value) return false;
    if (c.group.value && t.group !== c.group.value) return false;
    const rejected = state.rejected.has(reviewKey(t));
    if (c.review.value === "rejected" && !rejected) return false;
    if (c.review.value === "kept" && rejected) return false;
    const maxIk = parseFloat(c.maxIk.value);
    if (Number.isFinite(maxIk) && t.ik_max_mm > maxIk) return false;
    const maxSk = parseFloat(c.maxSkating.value);
    if (Number.isFinite(maxSk) && (t.skating || 0) > maxSk) return false;
    return true;
  }

  function applyFilters() {
    const c = controls();
    const shown = state.tiles.filter((t) => matches(t, c)).sort(SORTS[c.sort.value] || SORTS.order);
    const shownSet = new Set(shown);
    const grid = document.getElementById("grid");
    for (const t of state.tiles) {
      t.shown = shownSet.has(t);
      t.element.hidden = !t.shown;
      if (!t.shown && state.visible.has(t)) hideTile(t);
    }
    const frag = document.createDocumentFragment();
    for (const t of shown) frag.appendChild(t.element);
    for (const t of state.tiles) if (!t.shown) frag.appendChild(t.element);
    grid.appendChild(frag);
    state.shownCount = shown.length;
    state.shownOrder = shown;
    updateCounts();
  }

  function updateCounts() {
    document.getElementById("counts").textContent =
      state.shownCount + " of " + state.tiles.length + " clips shown · " + state.rejected.size + " rejected";
  }

  // ------------------------------------------------------------------------------------------------
  // the large view

  let viewerRenderer = null;
  const viewerCamera = new THREE.PerspectiveCamera(35, 16 / 9, 0.05, 500);

  function openViewer(t) {
    const box = document.getElementById("viewer");
    box.hidden = false;
    const canvas = document.getElementById("viewer-canvas");
    if (!viewerRenderer) {
      viewerRenderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });  // readable for checks and screenshots
      viewerRenderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    }
    state.viewer = { tile: t, playing: true, time: 0, last: performance.now(), path: null, follow: false };
    document.getElementById("viewer-play").textContent = "pause";
    document.getElementById("viewer-camera").textContent = "camera: whole path";
    requestPayload(t);
    updateViewerInfo();
    resizeViewer();
  }

  function closeViewer() {
    document.getElementById("viewer").hidden = true;
    pathGroup.clear();
    state.viewer = null;
  }

  function resizeViewer() {
    const canvas = document.getElementById("viewer-canvas");
    const w = canvas.clientWidth || 960, h = canvas.clientHeight || 540;
    viewerRenderer.setSize(w, h, false);
    viewerCamera.aspect = w / h;
    viewerCamera.updateProjectionMatrix();
  }

  function buildPath(v) {
    // the root's path over the whole clip, drawn on the floor, and the camera that frames it
    const clip = v.tile.clip;
    const fps = v.tile.fps || 30;
    const n = Math.max(2, Math.round(clip.duration * fps) + 1);
    const pts = [];
    const box = new THREE.Box3();
    for (let i = 0; i < n; i++) {
      clip.setTime(Math.min(i / fps, clip.duration - 1e-6));
      hipsOf(clip, hips);
      const p = new THREE.Vector3(hips.x, 0.01, hips.z);
      pts.push(p);
      box.expandByPoint(p);
    }
    pathGroup.clear();
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0xffb347 }));
    pathGroup.add(line);
    if (v.tile.path) {
      // the path the clip was asked to follow (corners rounded as it followed them), under the root's own
      const asked = v.tile.path.curve.map(([x, z]) => new THREE.Vector3(x, 0.005, z));
      asked.forEach((p) => box.expandByPoint(p));
      pathGroup.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(asked), new THREE.LineBasicMaterial({ color: 0x5ab4ff })));
      const end = new THREE.Mesh(new THREE.RingGeometry(0.06, 0.1, 20).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0x5ab4ff }));
      end.position.copy(asked[asked.length - 1]);
      pathGroup.add(end);
    }
    const start = new THREE.Mesh(new THREE.RingGeometry(0.06, 0.1, 20).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0x7cd67c }));
    start.position.copy(pts[0]);
    pathGroup.add(start);
    const center = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3());
    v.path = { center, span: Math.max(size.x, size.z, clip.height * 1.5) };
  }

  function drawViewer(now) {
    const v = state.viewer;
    if (!v) return;
    const t = v.tile;
    const clip = t.clip;
    const status = document.getElementById("viewer-time");
    if (!clip) { status.textContent = t.failed ? "error: " + t.failed : "loading…"; return; }
    if (!v.path) buildPath(v);
    const scrub = document.getElementById("viewer-scrub");
    scrub.max = String(clip.duration);
    if (v.playing) {
      v.time = (v.time + (now - v.last) / 1000) % Math.max(clip.duration, 1e-3);
      scrub.value = String(v.time);
    }
    v.last = now;
    if (v.follow) {
      clip.setTime(v.time);
      hipsOf(clip, hips);
      const d = clip.height * 1.9 + 0.5;
      viewerCamera.position.set(hips.x + d * 0.55, clip.height * 0.55 + d * 0.2, hips.z + d * 0.83);
      viewerCamera.lookAt(hips.x, clip.height * 0.45, hips.z);
      grid.position.set(Math.round(hips.x), 0, Math.round(hips.z));
      scene.fog.near = d * 1.5; scene.fog.far = d * 4;
    } else {
      const span = v.path.span;
      const c = v.path.center;
      const d = span * 1.05 + clip.height * 1.8;
      viewerCamera.position.set(c.x + d * 0.5, clip.height * 0.5 + d * 0.42, c.z + d * 0.75);
      viewerCamera.lookAt(c.x, clip.height * 0.3, c.z);
      grid.position.set(Math.round(c.x), 0, Math.round(c.z));
      scene.fog.near = d * 1.5; scene.fog.far = d * 4;
    }
    drawClip(viewerRenderer, viewerCamera, clip, v.time, false);
    scene.fog.near = 8; scene.fog.far = 22;
    status.textContent = v.time.toFixed(2) + " / " + clip.duration.toFixed(2) + " s · frame " + Math.round(v.time * (t.fps || 30));
  }

  function updateViewerInfo() {
    const v = state.viewer;
    if (!v) return;
    const t = v.tile;
    document.getElementById("viewer-title").textContent = t.name;
    const rows = [
      ["group", t.group], ["clip", String(t.index)], ["seed", String(t.seed)], ["model", t.model],
      ["kind", (t.kinds.join(" + ") || "any") + (t.kind_requested ? "" : " (of its main take)")],
      ["length", t.seconds.toFixed(2) + " s, " + t.frames + " frames at " + t.fps + " fps"],
      ["playing", (t.play_format || "–") + (t.loop ? " (seamless loop)" : "")],
      ["IK residual", fmt(t.ik_max_mm, 1) + " mm max, " + fmt(t.ik_mean_mm, 2) + " mm mean"],
      ["foot skating", fmt(t.skating_before, 3) + " → " + fmt(t.skating, 3)],
    ];
    if (t.rig) rows.push(["rig", t.rig]);
    if (t.path) {
      const f = t.path.figures || {};
      rows.push(["path", t.path.source + " · " + fmt(t.path.length_m, 2) + " m (blue; the root's own in orange)"]);
      rows.push(["off the path", fmt(f.mean_distance_m, 3) + " m mean, " + fmt(f.max_distance_m, 2) + " m max, end " +
                 fmt(f.end_distance_m, 2) + " m"]);
      rows.push(["facing vs path", fmt(f.facing_error_median_deg, 1) + "° median · pace " + fmt(f.pace_mps, 2) + " m/s"]);
    }
    for (const s of t.segments) rows.push(["segment " + s.name, fmt(s.start_s, 2) + "–" + fmt(s.end_s, 2) + " s"]);
    for (const s of t.sources) rows.push(["take " + s.trial, (s.tags || "") + " · " + Math.round((s.share || 0) * 100) + " %"]);
    for (const [k, value] of t.extra) rows.push([k, value]);
    for (const f of t.files) rows.push(["file", f.path + " (" + (f.bytes / 1024).toFixed(0) + " KiB)"]);
    rows.push(["review", state.rejected.has(reviewKey(t)) ? "rejected" : "kept"]);
    const table = document.getElementById("viewer-info");
    table.replaceChildren(...rows.map(([k, value]) => {
      const tr = el("tr");
      tr.append(el("th", null, k), el("td", null, value));
      return tr;
    }));
    document.getElementById("viewer-reject").textContent = state.rejected.has(reviewKey(t)) ? "rejected ✕ (undo)" : "reject";
  }

  // ------------------------------------------------------------------------------------------------
  // the animation loop: only visible tiles animate

  function frame(now) {
    requestAnimationFrame(frame);
    state.frameCount++;
    if (state.viewer) { drawViewer(now); return; }   // the large view has the GPU to itself
    // The WebGL context is made at the first frame, while the visible tiles' scripts are still being read.
    const r = stage();
    const W = window.innerWidth, H = window.innerHeight;
    if (r.domElement.width !== W || r.domElement.height !== H) r.setSize(W, H, false);
    r.setScissor(0, 0, W, H);
    r.setClearColor(0x000000, 0);
    r.clear();
    // tiles under the sticky header are cut at its edge
    const top = Math.max(0, document.querySelector("header").getBoundingClientRect().bottom);
    for (const t of state.visible) {
      if (!t.clip || !t.view) continue;
      const rect = t.view.getBoundingClientRect();
      const y0 = Math.max(rect.top, top), y1 = Math.min(rect.bottom, H);
      const x0 = Math.max(rect.left, 0), x1 = Math.min(rect.right, W);
      if (y1 <= y0 || x1 <= x0) {   // in the observer's margin, not on screen: nothing to draw yet
        t.offscreen = true;
        continue;
      }
      t.offscreen = false;
      r.setViewport(rect.left, H - rect.bottom, rect.width, rect.height);
      r.setScissor(x0, H - y1, x1 - x0, y1 - y0);
      r.setClearColor(BACKGROUND, 1);
      r.clear();
      camera.aspect = rect.width / rect.height;
      camera.updateProjectionMatrix();
      drawClip(r, camera, t.clip, tileTime(t, now), true);
      state.tileDraws++;
      if (!t.drawn) {
        t.drawn = true;
        if (state.firstTileMs === null) state.firstTileMs = performance.now();
      }
    }
    if (state.allVisibleMs === null && state.initialVisible && state.initialVisible.length &&
        state.initialVisible.every((t) => t.drawn || t.failed || t.offscreen)) {
      state.allVisibleMs = performance.now();
    }
  }

  // ------------------------------------------------------------------------------------------------
  // entry points

  function load(data) {
    state.dataMs = performance.now();
    state.data = data;
    document.title = data.title;
    document.getElementById("title").textContent = data.title;
    document.getElementById("version").textContent = "motiongen " + data.motiongen_version + " · three.js r" + window.MotiongenThree.REVISION;
    state.tiles = data.tiles;
    for (const t of state.tiles) {
      if (!t.key) continue;
      if (!state.byKey.has(t.key)) state.byKey.set(t.key, []);
      state.byKey.get(t.key).push(t);
    }
    for (const k of loadLocal()) state.rejected.add(k);
    const c = controls();
    const kinds = [...new Set(state.tiles.flatMap((t) => t.kinds))].sort();
    fillSelect(c.kind, kinds, "all kinds");
    fillSelect(c.model, [...new Set(state.tiles.map((t) => t.model))].sort(), "all models");
    fillSelect(c.group, [...new Set(state.tiles.map((t) => t.group))].sort(), "all groups");
    const gridEl = document.getElementById("grid");
    // one listener for every tile (thousands of tiles, not thousands of listeners)
    const tileOf = (ev) => { const e = ev.target.closest(".tile"); return e ? state.tiles[Number(e.dataset.id)] : null; };
    gridEl.addEventListener("click", (ev) => {
      const t = tileOf(ev);
      if (!t) return;
      if (ev.target.closest(".tile-reject")) toggleReject(t); else openViewer(t);
    });
    gridEl.addEventListener("keydown", (ev) => { const t = tileOf(ev); if (t && ev.key === "Enter") openViewer(t); });
    const frag = document.createDocumentFragment();
    for (const t of state.tiles) frag.appendChild(buildTile(t));
    gridEl.appendChild(frag);
    for (const t of state.tiles) if (state.rejected.has(reviewKey(t))) markRejected(t, true);
    for (const input of Object.values(c)) input.addEventListener("input", applyFilters);
    document.getElementById("save-review").addEventListener("click", downloadReview);
    document.getElementById("clear-review").addEventListener("click", () => {
      for (const t of state.tiles) if (state.rejected.has(reviewKey(t))) toggleReject(t, false);
    });
    document.getElementById("viewer-close").addEventListener("click", closeViewer);
    document.getElementById("viewer-play").addEventListener("click", () => {
      const v = state.viewer;
      if (!v) return;
      v.playing = !v.playing;
      document.getElementById("viewer-play").textContent = v.playing ? "pause" : "play";
    });
    document.getElementById("viewer-scrub").addEventListener("input", (ev) => {
      const v = state.viewer;
      if (!v) return;
      v.playing = false;
      document.getElementById("viewer-play").textContent = "play";
      v.time = parseFloat(ev.target.value) || 0;
    });
    document.getElementById("viewer-camera").addEventListener("click", () => {
      const v = state.viewer;
      if (!v) return;
      v.follow = !v.follow;
      document.getElementById("viewer-camera").textContent = v.follow ? "camera: follow" : "camera: whole path";
    });
    document.getElementById("viewer-reject").addEventListener("click", () => { if (state.viewer) toggleReject(state.viewer.tile); });
    document.addEventListener("keydown", (ev) => {
      if (!state.viewer) return;
      if (ev.key === "Escape") closeViewer();
      if (ev.key === " ") { ev.preventDefault(); document.getElementById("viewer-play").click(); }
    });
    window.addEventListener("resize", () => { if (state.viewer) resizeViewer(); });
    applyFilters();
    const observer = new IntersectionObserver((entries) => {
      for (const e of entries) {
        const t = state.tiles[Number(e.target.dataset.id)];
        if (e.isIntersecting && t.shown) {
          showTile(t);
          requestPayload(t);
          if (t.clip) t.t0 = performance.now();
        } else {
          hideTile(t);
        }
      }
      if (state.initialVisible === null) state.initialVisible = [...state.visible];
    }, { rootMargin: "100px" });
    for (const t of state.tiles) observer.observe(t.element);
    // The first screenful asks for its clips now: the observer's first report comes only after the
    // first frame (and the WebGL context made in it), and the scripts can be read meanwhile.
    const margin = 100, bottom = window.innerHeight + margin;
    for (const t of state.shownOrder) {
      const r = t.element.getBoundingClientRect();
      if (r.top > bottom) break;
      if (r.bottom >= -margin) {
        showTile(t);
        requestPayload(t);
      }
    }
    state.tilesBuiltMs = performance.now();
    requestAnimationFrame(frame);
  }

  window.addEventListener("error", (ev) => reportError(ev.message));

  window.MotiongenGallery = {
    load, receive, review,
    // for tests and benchmarks: what the page has done so far
    status() {
      return {
        tiles: state.tiles.length, shown: state.shownCount, visible: state.visible.size,
        loaded: state.tiles.filter((t) => t.clip).length,
        drawnVisible: [...state.visible].filter((t) => t.drawn || t.offscreen).length,   // (the observer's margin is not on screen)
        errors: state.errors.slice(), viewerScriptMs: state.viewerScriptMs, dataMs: state.dataMs, tilesBuiltMs: state.tilesBuiltMs,
        firstClipMs: state.firstClipMs, lastClipMs: state.lastClipMs, firstTileMs: state.firstTileMs, allVisibleMs: state.allVisibleMs,
        initialVisible: state.initialVisible ? state.initialVisible.length : null, frames: state.frameCount, tileDraws: state.tileDraws,
      };
    },
    // joint names and world positions (m) that three.js computes for a tile's clip at time t (s)
    jointPositions(id, t) {
      const tile = state.tiles[id];
      if (!tile || !tile.clip) return null;
      const positions = tile.clip.jointsAt(t);
      tile.clip.setTime(0);
      return { names: tile.clip.names, parents: tile.clip.parents, positions, duration: tile.clip.duration };
    },
    // what the stage shows in a tile's view now: pixels that differ from the background, and a hash
    tilePixels(id) {
      const t = state.tiles[id];
      if (!t || !t.view || !stageRenderer) return null;
      const rect = t.view.getBoundingClientRect();
      const w = Math.round(rect.width), h = Math.round(rect.height);
      const px = new Uint8Array(w * h * 4);
      const gl = stageRenderer.getContext();
      gl.readPixels(Math.round(rect.left), Math.round(window.innerHeight - rect.bottom), w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      const bg = new THREE.Color(BACKGROUND);
      const b = [bg.r, bg.g, bg.b].map((c) => Math.round(c * 255));
      // "figure" pixels: bright and neutral grey, as motiongen's body mesh is; the floor and the
      // background are dark and bluish, so these are the character (for a colourful rig, use nonblank)
      let differs = 0, hash = 0, figure = 0, figureHash = 0;
      for (let i = 0; i < px.length; i += 4) {
        if (Math.abs(px[i] - b[0]) + Math.abs(px[i + 1] - b[1]) + Math.abs(px[i + 2] - b[2]) > 24) differs++;
        hash = (hash * 31 + px[i] * 7 + px[i + 1] * 3 + px[i + 2]) >>> 0;
        const hi = Math.max(px[i], px[i + 1], px[i + 2]), lo = Math.min(px[i], px[i + 1], px[i + 2]);
        if (hi - lo < 14 && (px[i] + px[i + 1] + px[i + 2]) / 3 > 95) {
          figure++;
          figureHash = (figureHash * 31 + i) >>> 0;
        }
      }
      return { id, nonblank: differs, hash, figure, figureHash, width: w, height: h };
    },
    visibleIds() { return [...state.visible].map((t) => t.id).sort((a, b) => a - b); },
    open(id) { openViewer(state.tiles[id]); },
    close: closeViewer,
  };
})();
