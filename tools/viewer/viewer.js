// Viewer of a morph written by isometric-morph --viewer (index.html beside it).
//
// A classic script, not a module, and no fetch: Chromium blocks both on file:// pages, and the page must open
// from the file system with no network. The data come from morph-data.js as window.ISOMETRIC_MORPH_DATA:
//   { title, error_scale, morphs: [ { method, vertices, faces, glb, error, frames: [ { t, ... } ] } ], up (optional) }
// with glb the base64 of the morph's GLB asset and error the base64 of a little-endian Float32Array of
// frames x vertices (per-vertex relative edge-length error). The GLB holds frame 0 as POSITION, one morph
// target per frame k with the displacements frame k - frame 0, and an animation whose sampler input holds the
// frame times; frame k's positions are POSITION + target k.
//
// Query parameters: frame=K (frame at load), play=1, ghosts=1, unlit=1 (colours without lighting and without
// antialiasing, so that a test can read the colour map from the pixels), ui=0 (no overlays), up=x|y|z|-x|-y|-z,
// probe=1 (the drawn positions and colours as JSON in <pre id="probe">).
// When the first frame is drawn, document.title ends with " [ready]" and window.viewerReady is true (on an
// error: " [error]" and window.viewerError); window.viewer then gives the state to tests.
(function () {
  'use strict';

  const params = new URLSearchParams(window.location.search);
  const flag = (name) => { const v = params.get(name); return v !== null && v !== '0' && v !== 'false'; };
  const $ = (id) => document.getElementById(id);

  // ---------------------------------------------------------------------------------------------------- errors

  let failed = false;
  function fail(message) {
    if (failed) return;
    failed = true;
    console.error('isometric-morph viewer: ' + message);
    const box = $('message');
    box.textContent = 'The morph cannot be shown:\n' + message;
    box.className = 'box error';
    document.title = document.title + ' [error]';
    window.viewerError = message;
  }
  // Errors thrown later (in event handlers or the animation loop) are shown too.
  window.addEventListener('error', (e) => fail(e.message || String(e)));

  // ------------------------------------------------------------------------------------------ colour map

  // Viridis (perceptually uniform, readable in grey and by most colour-blind people), as the polynomial fit of
  // the matplotlib table by M. Zucker (error below 0.5 %); the values are sRGB.
  const VIRIDIS = [
    [0.2777273272234177, 0.005407344544966578, 0.3340998053353061],
    [0.1050930431085774, 1.404613529898575, 1.384590162594685],
    [-0.3308618287255563, 0.214847559468213, 0.09509516302823659],
    [-4.634230498983486, -5.799100973351585, -19.33244095627987],
    [6.228269936347081, 14.17993336680509, 56.69055260068105],
    [4.776384997670288, -13.74514537774601, -65.35303263337234],
    [-5.435455855934631, 4.645852612178535, 26.3124352495832],
  ];
  function viridisSrgb(x) {
    const rgb = [0, 0, 0];
    for (let c = 0; c < 3; ++c) {
      let v = 0;
      for (let i = VIRIDIS.length - 1; i >= 0; --i) v = v * x + VIRIDIS[i][c];
      rgb[c] = Math.min(1, Math.max(0, v));
    }
    return rgb;
  }
  const srgbToLinear = (c) => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
  const LUT_SIZE = 256;
  // Linear-light colours for the vertices: the renderer converts its output to sRGB, so a vertex of error e
  // is drawn (unlit) with exactly the sRGB colour of the legend.
  const LUT = new Float32Array(LUT_SIZE * 3);
  for (let i = 0; i < LUT_SIZE; ++i) {
    const rgb = viridisSrgb(i / (LUT_SIZE - 1));
    for (let c = 0; c < 3; ++c) LUT[3 * i + c] = srgbToLinear(rgb[c]);
  }

  function drawLegend(scale) {
    const bar = $('legendBar');
    const ctx = bar.getContext('2d');
    const img = ctx.createImageData(1, LUT_SIZE);
    for (let y = 0; y < LUT_SIZE; ++y) {
      // Top = error_scale; with a scale of 0 every vertex has the colour of 0, and so has the whole bar.
      const rgb = viridisSrgb(scale > 0 ? 1 - y / (LUT_SIZE - 1) : 0);
      for (let c = 0; c < 3; ++c) img.data[4 * y + c] = Math.round(255 * rgb[c]);
      img.data[4 * y + 3] = 255;
    }
    ctx.putImageData(img, 0, 0);
    $('legendMin').textContent = '0';
    $('legendMid').textContent = scale > 0 ? formatNumber(scale / 2) : '';
    $('legendMax').textContent = scale > 0 ? formatNumber(scale) : '';
    $('legendNote').textContent = scale > 0 ? 'clamped above' : 'all errors are 0';
  }

  function formatNumber(v) {
    if (typeof v !== 'number') return String(v);
    if (!Number.isFinite(v)) return String(v);
    if (Number.isInteger(v) && Math.abs(v) < 1e9) return String(v);
    const a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential(3);
    return String(Number(v.toPrecision(4)));
  }

  // ------------------------------------------------------------------------------------------ data decoding

  function decodeBase64(text, what) {
    if (typeof text !== 'string' || text.length === 0) throw new Error(what + ' is missing (expected a base64 string)');
    let binary;
    try {
      binary = window.atob(text);
    } catch (e) {
      throw new Error(what + ' is not valid base64');
    }
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
    return bytes;
  }

  // The little-endian float32 values of `bytes` (copied through a DataView on a big-endian machine).
  const LITTLE_ENDIAN = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;
  function float32Values(bytes, byteOffset, count) {
    const start = bytes.byteOffset + byteOffset;
    if (LITTLE_ENDIAN && start % 4 === 0) return new Float32Array(bytes.buffer, start, count);
    const dv = new DataView(bytes.buffer, start, count * 4);
    const out = new Float32Array(count);
    for (let i = 0; i < count; ++i) out[i] = dv.getFloat32(4 * i, true);
    return out;
  }

  // A minimal GLB reader: the 12-byte header, then chunks of (length, type, data); JSON first, BIN second.
  function parseGlb(bytes, what) {
    const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (bytes.byteLength < 20 || dv.getUint32(0, true) !== 0x46546c67) throw new Error(what + ' is not a GLB asset (no glTF header)');
    if (dv.getUint32(4, true) !== 2) throw new Error(what + ': GLB version ' + dv.getUint32(4, true) + ', expected 2');
    const length = dv.getUint32(8, true);
    if (length > bytes.byteLength) throw new Error(what + ' is truncated (' + bytes.byteLength + ' of ' + length + ' bytes)');
    let json = null;
    let bin = null;
    for (let offset = 12; offset + 8 <= length;) {
      const chunkLength = dv.getUint32(offset, true);
      const chunkType = dv.getUint32(offset + 4, true);
      if (offset + 8 + chunkLength > length) throw new Error(what + ': a GLB chunk runs past the end of the asset');
      const data = bytes.subarray(offset + 8, offset + 8 + chunkLength);
      if (chunkType === 0x4e4f534a && json === null) json = JSON.parse(new TextDecoder('utf-8').decode(data));
      else if (chunkType === 0x004e4942 && bin === null) bin = data;
      offset += 8 + chunkLength;
    }
    if (json === null) throw new Error(what + ': the GLB has no JSON chunk');
    return { json: json, bin: bin };
  }

  const COMPONENTS = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };
  const COMPONENT_TYPES = { 5121: Uint8Array, 5123: Uint16Array, 5125: Uint32Array, 5126: Float32Array };

  // The values of accessor `index` as a typed array of count x components (a view where possible).
  function readAccessor(gltf, index, type, what) {
    const json = gltf.json;
    const accessor = json.accessors && json.accessors[index];
    if (!accessor) throw new Error(what + ': accessor ' + index + ' is missing');
    if (accessor.type !== type) throw new Error(what + ': accessor ' + index + ' is ' + accessor.type + ', expected ' + type);
    if (accessor.sparse) throw new Error(what + ': sparse accessors are not supported');
    const Type = COMPONENT_TYPES[accessor.componentType];
    if (!Type) throw new Error(what + ': accessor ' + index + ' has the unsupported component type ' + accessor.componentType);
    const n = COMPONENTS[type];
    const count = accessor.count;
    const view = json.bufferViews && json.bufferViews[accessor.bufferView];
    if (!view) throw new Error(what + ': accessor ' + index + ' has no buffer view');
    if ((view.buffer || 0) !== 0 || !gltf.bin) throw new Error(what + ': the data must be in the GLB BIN chunk');
    const size = Type.BYTES_PER_ELEMENT;
    const stride = view.byteStride || n * size;
    const start = (view.byteOffset || 0) + (accessor.byteOffset || 0);
    if (start + (count - 1) * stride + n * size > gltf.bin.byteLength || (view.byteOffset || 0) + view.byteLength > gltf.bin.byteLength) {
      throw new Error(what + ': accessor ' + index + ' runs past the end of the BIN chunk');
    }
    if (Type === Float32Array && stride === n * size) return float32Values(gltf.bin, start, count * n);
    // Strided, unaligned or integer data: copy element by element, little-endian.
    const dv = new DataView(gltf.bin.buffer, gltf.bin.byteOffset, gltf.bin.byteLength);
    const out = new Type(count * n);
    const get = { 1: (o) => dv.getUint8(o), 2: (o) => dv.getUint16(o, true), 4: Type === Float32Array ? (o) => dv.getFloat32(o, true) : (o) => dv.getUint32(o, true) }[size];
    for (let i = 0; i < count; ++i) {
      for (let c = 0; c < n; ++c) out[i * n + c] = get(start + i * stride + c * size);
    }
    return out;
  }

  // One morph of the data: its asset decoded to frame 0, per-frame displacements, times, errors and metrics.
  function loadMorph(m, index) {
    const what = 'morph ' + (index + 1) + (m && m.method ? ' (' + m.method + ')' : '');
    if (!m || typeof m !== 'object') throw new Error(what + ' is not an object');
    const gltf = parseGlb(decodeBase64(m.glb, what + ': glb'), what + ': glb');
    const mesh = gltf.json.meshes && gltf.json.meshes[0];
    const primitive = mesh && mesh.primitives && mesh.primitives[0];
    if (!primitive || primitive.attributes.POSITION === undefined) throw new Error(what + ': the asset has no mesh with POSITION');
    if (primitive.mode !== undefined && primitive.mode !== 4) throw new Error(what + ': the primitive is not made of triangles');
    const base = readAccessor(gltf, primitive.attributes.POSITION, 'VEC3', what);
    const vertexCount = base.length / 3;
    let indices;
    if (primitive.indices !== undefined) {
      indices = readAccessor(gltf, primitive.indices, 'SCALAR', what);
      if (!(indices instanceof Uint32Array)) indices = Uint32Array.from(indices);
    } else {
      indices = new Uint32Array(vertexCount);
      for (let i = 0; i < vertexCount; ++i) indices[i] = i;
    }
    if (indices.length % 3 !== 0) throw new Error(what + ': the index count is not a multiple of 3');
    for (let i = 0; i < indices.length; ++i) {
      if (indices[i] >= vertexCount) throw new Error(what + ': index ' + indices[i] + ' is not below the vertex count ' + vertexCount);
    }
    const targets = (primitive.targets || []).map((target, k) => {
      if (target.POSITION === undefined) throw new Error(what + ': morph target ' + k + ' has no POSITION');
      const d = readAccessor(gltf, target.POSITION, 'VEC3', what);
      if (d.length !== base.length) throw new Error(what + ': morph target ' + k + ' has ' + d.length / 3 + ' vertices, POSITION ' + vertexCount);
      return d;
    });
    const frameCount = targets.length;
    if (frameCount < 1) throw new Error(what + ': the asset has no morph target (one per frame expected)');

    // Frame times: the input of the animation sampler that drives the weights (frame k at key k).
    let times = null;
    const animation = gltf.json.animations && gltf.json.animations[0];
    if (animation) {
      const channel = (animation.channels || []).find((c) => c.target && c.target.path === 'weights');
      const sampler = channel && animation.samplers[channel.sampler];
      if (sampler) times = Float64Array.from(readAccessor(gltf, sampler.input, 'SCALAR', what));
    }
    if (!times) times = Float64Array.from({ length: frameCount }, (_, k) => k);  // no animation: one unit per frame
    if (times.length !== frameCount) throw new Error(what + ': the animation has ' + times.length + ' key times for ' + frameCount + ' frames');
    for (let k = 1; k < frameCount; ++k) {
      if (!(times[k] > times[k - 1])) throw new Error(what + ': the key times do not increase at frame ' + k);
    }

    if (m.vertices !== undefined && m.vertices !== vertexCount) throw new Error(what + ': vertices is ' + m.vertices + ' but the asset has ' + vertexCount);
    const frames = m.frames;
    if (!Array.isArray(frames) || frames.length !== frameCount) {
      throw new Error(what + ': frames has ' + (Array.isArray(frames) ? frames.length : 'no') + ' entries, the asset ' + frameCount + ' frames');
    }
    let errors = null;
    if (m.error !== undefined && m.error !== null) {
      const bytes = decodeBase64(m.error, what + ': error');
      if (bytes.byteLength !== 4 * frameCount * vertexCount) {
        throw new Error(what + ': error has ' + bytes.byteLength + ' bytes, expected 4 x ' + frameCount + ' frames x ' + vertexCount + ' vertices = ' + 4 * frameCount * vertexCount);
      }
      errors = float32Values(bytes, 0, frameCount * vertexCount);
    }
    return {
      method: String(m.method !== undefined ? m.method : 'morph ' + (index + 1)),
      faces: m.faces, vertexCount: vertexCount, triangleCount: indices.length / 3,
      base: base, targets: targets, indices: indices, times: times, frames: frames, errors: errors,
    };
  }

  // ------------------------------------------------------------------------------------------ frame state

  // Time `time` as the frame k before it and the blend a in [0, 1) towards frame k + 1 (a = 0 at a key time,
  // so that the frame drawn at a frame's time is exactly that frame).
  function frameAt(times, time) {
    const last = times.length - 1;
    if (!(time > times[0])) return { k: 0, a: 0 };
    if (time >= times[last]) return { k: last, a: 0 };
    let lo = 0;
    let hi = last;  // times[lo] <= time < times[hi]
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= time) lo = mid; else hi = mid;
    }
    return { k: lo, a: (time - times[lo]) / (times[lo + 1] - times[lo]) };
  }

  function framePositions(morph, k, a, out) {
    const base = morph.base;
    const d0 = morph.targets[k];
    if (a === 0) {
      for (let i = 0; i < out.length; ++i) out[i] = base[i] + d0[i];
    } else {
      const d1 = morph.targets[k + 1];
      for (let i = 0; i < out.length; ++i) out[i] = base[i] + (1 - a) * d0[i] + a * d1[i];
    }
  }

  function frameColours(morph, k, a, scale, out) {
    const n = morph.vertexCount;
    const e = morph.errors;
    const off0 = k * n;
    const off1 = (k + 1) * n;
    for (let i = 0; i < n; ++i) {
      let x = 0;
      if (e && scale > 0) {
        const err = a === 0 ? e[off0 + i] : (1 - a) * e[off0 + i] + a * e[off1 + i];
        x = err / scale;
        x = x >= 0 ? (x < 1 ? x : 1) : (x < 0 ? 0 : 1);  // clamp above; NaN is shown as the top colour
      }
      const j = 3 * Math.round(x * (LUT_SIZE - 1));
      out[3 * i] = LUT[j];
      out[3 * i + 1] = LUT[j + 1];
      out[3 * i + 2] = LUT[j + 2];
    }
  }

  // ------------------------------------------------------------------------------------------ page

  function main() {
    if (typeof window.THREE === 'undefined') throw new Error('three.min.js did not load (it must be beside index.html)');
    if (typeof THREE.OrbitControls === 'undefined') throw new Error('OrbitControls.js did not load (it must be beside index.html)');
    const data = window.ISOMETRIC_MORPH_DATA;
    if (!data || typeof data !== 'object') throw new Error('morph-data.js did not load or did not set window.ISOMETRIC_MORPH_DATA');
    if (!Array.isArray(data.morphs) || data.morphs.length < 1) throw new Error('morph-data.js has no morphs');
    const scale = Number(data.error_scale || 0);
    if (!Number.isFinite(scale) || scale < 0) throw new Error('error_scale must be a finite number of at least 0, not ' + data.error_scale);

    const morphs = data.morphs.map(loadMorph);
    const times = morphs[0].times;
    const frameCount = times.length;
    for (const m of morphs.slice(1)) {
      if (m.vertexCount !== morphs[0].vertexCount || m.times.length !== frameCount) {
        throw new Error('the morphs to compare differ in vertex or frame count (' + m.method + ': ' + m.vertexCount + ' vertices, ' + m.times.length + ' frames)');
      }
      if (m.times.some((t, k) => t !== times[k])) throw new Error('the morphs to compare have different frame times (' + m.method + ')');
    }

    const unlit = flag('unlit');
    const title = data.title ? String(data.title) : 'morph';
    document.title = title + ' \u2014 isometric-morph viewer';
    $('title').textContent = title;
    if (params.get('ui') === '0') document.body.classList.add('no-ui');
    drawLegend(scale);

    // One canvas, one camera and one OrbitControls for every view (a scissor viewport per morph): the views
    // are synchronised by construction.
    const canvas = $('canvas');
    let renderer;
    let reason = '';  // the browser's own reason, when it gives one
    canvas.addEventListener('webglcontextcreationerror', (e) => { reason = e.statusMessage || ''; });
    try {
      // No antialiasing when unlit: edge pixels would mix the model's colours with the background's.
      renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: !unlit, preserveDrawingBuffer: true });
    } catch (e) {
      throw new Error('WebGL is not available in this browser (' + e.message + (reason ? ' ' + reason : '') + ')');
    }
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.outputEncoding = THREE.sRGBEncoding;
    const background = new THREE.Color(0xa3a8ae);  // neutral grey: both ends of viridis stand out on it
    renderer.setClearColor(background, 1);
    renderer.setScissorTest(true);

    // Bounding box of all frames of all morphs, once, so that the camera never needs to move.
    const box = new THREE.Box3();
    const p = new THREE.Vector3();
    for (const m of morphs) {
      for (let k = 0; k < frameCount; ++k) {
        const d = m.targets[k];
        for (let i = 0; i < m.base.length; i += 3) box.expandByPoint(p.set(m.base[i] + d[i], m.base[i + 1] + d[i + 1], m.base[i + 2] + d[i + 2]));
      }
    }
    if (box.isEmpty()) throw new Error('the morph has no vertices');
    const center = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-9);

    // Up axis (y by default, as in glTF) and a three-quarter view from the front.
    const axes = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
    const upName = String(params.get('up') || data.up || 'y').toLowerCase();
    const upAxis = axes[upName.replace('-', '')];
    if (!upAxis) throw new Error('up must be x, y, z, -x, -y or -z, not ' + upName);
    const up = new THREE.Vector3().fromArray(upAxis).multiplyScalar(upName[0] === '-' ? -1 : 1);
    const front = upName.replace('-', '') === 'z' ? new THREE.Vector3(0, -1, 0) : new THREE.Vector3(0, 0, 1);
    const right = new THREE.Vector3().crossVectors(up, front);
    const viewDir = front.clone().addScaledVector(right, 0.55).addScaledVector(up, 0.4).normalize();

    const camera = new THREE.PerspectiveCamera(35, 1, radius * 0.01, radius * 60);
    camera.up.copy(up);
    const controls = new THREE.OrbitControls(camera, canvas);
    controls.target.copy(center);
    controls.minDistance = radius * 0.05;
    controls.maxDistance = radius * 20;

    function viewAspect() {
      return Math.max(canvas.clientWidth / morphs.length, 1) / Math.max(canvas.clientHeight, 1);
    }
    function fitCamera() {
      const vfov = THREE.MathUtils.degToRad(camera.fov);
      const hfov = 2 * Math.atan(Math.tan(vfov / 2) * viewAspect());
      const distance = 1.2 * radius / Math.sin(Math.min(vfov, hfov) / 2);
      camera.position.copy(center).addScaledVector(viewDir, distance);
      camera.lookAt(center);
      controls.update();
    }

    // Where a ghost meets the current frame (the parts that do not move) it would z-fight with it: its vertices
    // are moved away from the camera along their view rays by 0.3 % of their distance, which keeps them in
    // place on the screen but behind the current frame's surface there, at any zoom.
    function pushBack(shader) {
      shader.vertexShader = shader.vertexShader.replace('#include <project_vertex>',
        '#include <project_vertex>\n\tmvPosition.xyz *= 1.003;\n\tgl_Position = projectionMatrix * mvPosition;');
    }

    // A scene per morph: the morphing mesh (error colours) and the two ghosts (source and target, translucent).
    const views = morphs.map((m) => {
      const scene = new THREE.Scene();
      const index = new THREE.BufferAttribute(m.indices, 1);
      const geometry = new THREE.BufferGeometry();
      const position = new THREE.BufferAttribute(new Float32Array(m.base.length), 3).setUsage(THREE.DynamicDrawUsage);
      const colour = new THREE.BufferAttribute(new Float32Array(m.base.length), 3).setUsage(THREE.DynamicDrawUsage);
      geometry.setAttribute('position', position);
      geometry.setAttribute('color', colour);
      geometry.setIndex(index);
      // flatShading computes face normals in the fragment shader: right for every frame, no normals to update.
      const material = unlit
        ? new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide })
        : new THREE.MeshStandardMaterial({ vertexColors: true, side: THREE.DoubleSide, flatShading: true, metalness: 0, roughness: 0.75 });
      const mesh = new THREE.Mesh(geometry, material);
      mesh.frustumCulled = false;  // the positions change every frame; the camera sees the whole box anyway
      scene.add(mesh);

      const ghosts = new THREE.Group();
      [[0, 0x9bb8ff], [frameCount - 1, 0xffc38a]].forEach(([k, tint]) => {
        const g = new THREE.BufferGeometry();
        const positions = new Float32Array(m.base.length);
        framePositions(m, k, 0, positions);
        g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
        g.setIndex(index);
        const options = { color: tint, transparent: true, opacity: 0.28, depthWrite: false, side: THREE.DoubleSide };
        const mat = unlit ? new THREE.MeshBasicMaterial(options) : new THREE.MeshLambertMaterial(Object.assign({ flatShading: true }, options));
        mat.onBeforeCompile = pushBack;
        const ghost = new THREE.Mesh(g, mat);
        ghost.renderOrder = 1;
        ghost.frustumCulled = false;
        ghosts.add(ghost);
      });
      ghosts.visible = false;
      scene.add(ghosts);

      // A head light that follows the camera, and a sky/ground fill so that no side is black.
      scene.add(new THREE.HemisphereLight(0xffffff, 0x50555c, 0.55));
      const light = new THREE.DirectionalLight(0xffffff, 0.75);
      scene.add(light, light.target);
      return { morph: m, scene: scene, position: position, colour: colour, ghosts: ghosts, light: light, info: null };
    });

    // Per-view overlays: method, counts and the current frame's metrics (every key of frames[k]).
    const viewsBox = $('views');
    for (const v of views) {
      const div = document.createElement('div');
      div.className = 'view';
      const info = document.createElement('div');
      info.className = 'info box';
      const name = document.createElement('div');
      name.className = 'method';
      name.textContent = v.morph.method;
      const table = document.createElement('table');
      info.append(name, table);
      div.append(info);
      viewsBox.append(div);
      v.info = table;
    }
    function setRows(table, rows) {
      table.textContent = '';
      for (const [key, value, sep] of rows) {
        const tr = table.insertRow();
        if (sep) tr.className = 'sep';
        const a = tr.insertCell();
        a.className = 'k';
        a.textContent = key;
        const b = tr.insertCell();
        b.className = 'v';
        b.textContent = typeof value === 'number' ? formatNumber(value) : String(value);
      }
    }

    // ---------------------------------------------------------------- state, drawing, controls
    const slider = $('slider');
    slider.min = String(times[0]);
    slider.max = String(times[frameCount - 1]);
    const state = { time: times[0], playing: false, ghosts: flag('ghosts'), lastClock: 0 };
    const startFrame = params.has('frame') ? Number(params.get('frame')) : 0;
    if (!Number.isInteger(startFrame) || startFrame < 0 || startFrame >= frameCount) {
      throw new Error('frame must be an integer from 0 to ' + (frameCount - 1) + ', not ' + params.get('frame'));
    }
    state.time = times[startFrame];

    function updateFrame() {
      const { k, a } = frameAt(times, state.time);
      const nearest = a < 0.5 ? k : k + 1;
      for (const v of views) {
        framePositions(v.morph, k, a, v.position.array);
        frameColours(v.morph, k, a, scale, v.colour.array);
        v.position.needsUpdate = true;
        v.colour.needsUpdate = true;
        v.ghosts.visible = state.ghosts;
        const m = v.morph;
        const rows = [['vertices', m.vertexCount], ['faces', m.faces !== undefined ? m.faces : m.triangleCount]];
        if (m.faces !== undefined && m.faces !== m.triangleCount) rows.push(['triangles', m.triangleCount]);
        const record = m.frames[nearest] || {};
        let first = true;
        for (const key of Object.keys(record)) {
          rows.push([key, record[key], first]);
          first = false;
        }
        setRows(v.info, rows);
      }
      const blend = a === 0 ? '' : ' (' + Math.round(100 * a) + '% from ' + k + ' to ' + (k + 1) + ')';
      $('frameInfo').textContent = 'frame ' + nearest + ' / ' + (frameCount - 1) + blend + ' \u00b7 ' + frameCount + ' frames \u00b7 time ' +
        formatNumber(state.time) + ' s of ' + formatNumber(times[frameCount - 1]) + (a === 0 ? '' : ' \u00b7 metrics of frame ' + nearest);
      $('frameLabel').textContent = 'frame ' + nearest + ' / ' + (frameCount - 1);
      slider.value = String(state.time);
      $('play').textContent = state.playing ? 'Pause' : 'Play';
      $('ghosts').checked = state.ghosts;
    }

    function render() {
      const width = canvas.clientWidth;
      const height = canvas.clientHeight;
      if (canvas.width !== Math.floor(width * renderer.getPixelRatio()) || canvas.height !== Math.floor(height * renderer.getPixelRatio())) {
        renderer.setSize(width, height, false);
      }
      camera.aspect = viewAspect();
      camera.updateProjectionMatrix();
      const w = width / views.length;
      views.forEach((v, i) => {
        const x = Math.round(i * w);
        const wi = Math.round((i + 1) * w) - x;
        renderer.setViewport(x, 0, wi, height);
        renderer.setScissor(x, 0, wi, height);
        v.light.position.copy(camera.position);
        v.light.target.position.copy(controls.target);
        renderer.render(v.scene, camera);
      });
    }

    let pending = false;
    function requestRender() {
      if (pending) return;
      pending = true;
      window.requestAnimationFrame(tick);
    }
    function tick(clock) {
      pending = false;
      if (failed) return;
      if (state.playing) {
        const dt = state.lastClock ? (clock - state.lastClock) / 1000 : 0;
        state.lastClock = clock;
        let t = state.time + dt;
        if (t > times[frameCount - 1]) t = times[0];  // loop: the last frame, then the first again
        state.time = t;
        updateFrame();
        requestRender();
      }
      render();
    }

    function setTime(t) {
      state.time = Math.min(times[frameCount - 1], Math.max(times[0], t));
      updateFrame();
      requestRender();
    }
    function setPlaying(on) {
      state.playing = on;
      state.lastClock = 0;
      if (on && state.time >= times[frameCount - 1]) state.time = times[0];
      updateFrame();
      requestRender();
    }
    function stepFrame(direction) {
      const { k, a } = frameAt(times, state.time);
      const target = direction > 0 ? k + 1 : (a === 0 ? k - 1 : k);
      state.playing = false;
      setTime(times[Math.min(frameCount - 1, Math.max(0, target))]);
    }
    function setGhosts(on) {
      state.ghosts = on;
      updateFrame();
      requestRender();
    }

    slider.addEventListener('input', () => { state.playing = false; setTime(Number(slider.value)); });
    $('play').addEventListener('click', (e) => { e.currentTarget.blur(); setPlaying(!state.playing); });
    $('ghosts').addEventListener('change', (e) => { e.currentTarget.blur(); setGhosts(e.currentTarget.checked); });
    document.addEventListener('keydown', (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      if (e.key === ' ' || e.code === 'Space') setPlaying(!state.playing);
      else if (e.key === 'ArrowRight') stepFrame(1);
      else if (e.key === 'ArrowLeft') stepFrame(-1);
      else if (e.key === 'g' || e.key === 'G') setGhosts(!state.ghosts);
      else return;
      e.preventDefault();  // no page scroll, no second step by a focused slider
    });
    controls.addEventListener('change', requestRender);
    window.addEventListener('resize', requestRender);

    // First frame drawn synchronously, so that a screenshot taken at load shows it; then the ready marks.
    fitCamera();
    updateFrame();
    render();
    if (flag('play')) setPlaying(true);
    // For tests and the console: the state, and the drawn positions of view i.
    window.viewer = {
      frameCount: frameCount,
      times: Array.from(times),
      state: () => Object.assign({ time: state.time, playing: state.playing, ghosts: state.ghosts }, frameAt(times, state.time)),
      positions: (i) => Array.from(views[i].position.array),
      colours: (i) => Array.from(views[i].colour.array),
      setTime: setTime, stepFrame: stepFrame, setPlaying: setPlaying, setGhosts: setGhosts,
    };
    // probe=1: the drawn positions and colours of view 0, in the page itself, for a test that reads the DOM.
    if (flag('probe')) {
      const probe = document.createElement('pre');
      probe.id = 'probe';
      probe.hidden = true;
      probe.textContent = JSON.stringify({ frame: window.viewer.state(), positions: window.viewer.positions(0),
                                           colours: window.viewer.colours(0) });
      document.body.appendChild(probe);
    }
    document.title = document.title + ' [ready]';
    window.viewerReady = true;
  }

  function start() {
    try {
      main();
    } catch (e) {
      fail(e && e.message ? e.message : String(e));
    }
  }
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
