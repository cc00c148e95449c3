// steadfast studio (docs/studio.md). Runs inside the module script after
// wasm-bindgen's glue, whose initSync, analyze, parse_scenario and
// export_scenario are in scope. The page computes nothing about stability:
// every answer is the engine's (crates/steadfast-studio), in WebAssembly.
// The state is a static scenario (the schema of scenario files), so an
// export is a real scenario file.
const T = window.THREE;
const $ = (id) => document.getElementById(id);

const wasmText = $('sts-wasm').textContent.trim();
initSync({ module: Uint8Array.from(atob(wasmText), (c) => c.charCodeAt(0)) });

const clone = (o) => JSON.parse(JSON.stringify(o));
const fmt = (x, d) => (x == null || !isFinite(x) ? '—' : Number(x).toFixed(d === undefined ? 6 : d));
const vecText = (v, d) => '(' + v.map((x) => fmt(x, d === undefined ? 4 : d)).join(', ') + ')';

// ---------- state, history, URL fragment ----------
let state = clone(JSON.parse($('sts-start').textContent));
const fromHash = readHash();
if (fromHash) state = fromHash;
const hist = [JSON.stringify(state)];
let hpos = 0;
let last = null; // the last answer
let selected = -1; // selected contact
const timings = []; // { analyze_ms, total_ms } per answer
let waiters = [];

function readHash() {
  const m = /^#state=(.*)$/.exec(location.hash);
  if (!m) return null;
  try { return JSON.parse(decodeURIComponent(m[1])); } catch (e) { return null; }
}
function writeHash() {
  try { history.replaceState(null, '', '#state=' + encodeURIComponent(JSON.stringify(state))); } catch (e) { /* some file:// hosts refuse */ }
}

// Sets the state; `record` adds an undo step (a drag records once, at its
// end, and its moves are drawn once per frame).
function apply(next, record, perFrame) {
  const editAt = performance.now();
  state = next;
  if (record) {
    const s = JSON.stringify(state);
    if (s !== hist[hpos]) { hist.splice(hpos + 1); hist.push(s); hpos = hist.length - 1; }
  }
  writeHash();
  return schedule(editAt, perFrame);
}

let pending = null;
// An edit is analysed and drawn at once (a microtask: the edits of one
// script run make one analysis); a drag's moves are coalesced per frame, so
// a slow analysis (Monte Carlo PS) never queues up behind the pointer.
function schedule(editAt, perFrame) {
  const p = new Promise((resolve) => waiters.push(resolve));
  if (pending === null) {
    pending = editAt;
    const run = () => { const at = pending; pending = null; compute(at); };
    if (perFrame) requestAnimationFrame(run); else queueMicrotask(run);
  }
  return p;
}

function compute(editAt) {
  const t0 = performance.now();
  const res = JSON.parse(analyze(JSON.stringify(state)));
  const t1 = performance.now();
  last = res;
  panel();
  drawScene(res);
  answerText(res);
  renderer.render(scene, camera);
  const t2 = performance.now();
  // wait: edit to the frame that draws it; analyze: the engine (JSON in and
  // out included); draw: panel, scene and WebGL calls.
  timings.push({ wait_ms: t0 - editAt, analyze_ms: t1 - t0, draw_ms: t2 - t1, total_ms: t2 - editAt });
  const w = waiters; waiters = [];
  w.forEach((r) => r(res));
}

function undo() { if (hpos > 0) { hpos--; return apply(JSON.parse(hist[hpos]), false); } return schedule(performance.now()); }
function redo() { if (hpos < hist.length - 1) { hpos++; return apply(JSON.parse(hist[hpos]), false); } return schedule(performance.now()); }
function edit(f) { const s = clone(state); f(s); return apply(s, true); }

// ---------- the panel ----------
const num = (v) => (v === '' ? NaN : Number(v));
function numInput(value, onchange, label, step) {
  const i = document.createElement('input');
  i.type = 'number'; i.step = step || '0.001'; i.value = value == null ? '' : String(value);
  if (label) i.setAttribute('aria-label', label);
  i.addEventListener('change', () => onchange(i.value));
  return i;
}
function button(text, f, label) {
  const b = document.createElement('button');
  b.type = 'button'; b.textContent = text; b.addEventListener('click', f);
  if (label) b.setAttribute('aria-label', label);
  return b;
}
function cell(tr, child) { const td = document.createElement('td'); if (child) td.append(child); tr.append(td); return td; }
function vec3Inputs(v, onchange, label) {
  const span = document.createElement('span');
  [0, 1, 2].forEach((k) => span.append(numInput(v[k], (x) => onchange(k, num(x)), label + ' ' + 'xyz'[k])));
  return span;
}

function panel() {
  $('sts-name').value = state.name || '';
  $('sts-friction').value = state.friction || 'pyramid:4';
  $('sts-mu').value = state.mu;
  const loads = state.loads;
  $('sts-mass').value = loads && loads.mass != null ? loads.mass : '';
  $('sts-weight').value = loads && loads.weight != null ? loads.weight : '';
  ['x', 'y', 'z'].forEach((a, k) => { $('sts-com-' + a).value = loads ? loads.center_of_mass[k] : ''; });
  const tb = $('sts-contacts').tBodies[0];
  tb.replaceChildren();
  state.contacts.forEach((c, i) => {
    const tr = document.createElement('tr');
    if (i === selected) tr.className = 'sts-selected';
    cell(tr).textContent = 'P' + (i + 1);
    [0, 1, 2].forEach((k) => cell(tr, numInput(c.position[k], (x) => edit((s) => { s.contacts[i].position[k] = num(x); }), 'P' + (i + 1) + ' ' + 'xyz'[k])));
    cell(tr, numInput(c.mu, (x) => edit((s) => { if (x === '') delete s.contacts[i].mu; else s.contacts[i].mu = num(x); }), 'P' + (i + 1) + ' μ', '0.01')).title = 'empty: the common μ';
    cell(tr, button('×', () => removeContact(i), 'delete P' + (i + 1)));
    tr.addEventListener('click', (e) => { if (e.target.tagName !== 'INPUT' && e.target.tagName !== 'BUTTON') { selected = i; schedule(performance.now()); } });
    tb.append(tr);
  });
  const fb = $('sts-forces').tBodies[0];
  fb.replaceChildren();
  ((loads && loads.forces) || []).forEach((f, i) => {
    const tr = document.createElement('tr');
    cell(tr, vec3Inputs(f.force, (k, x) => edit((s) => { s.loads.forces[i].force[k] = x; }), 'force ' + (i + 1)));
    cell(tr, vec3Inputs(f.point, (k, x) => edit((s) => { s.loads.forces[i].point[k] = x; }), 'point ' + (i + 1)));
    cell(tr, button('×', () => edit((s) => { s.loads.forces.splice(i, 1); }), 'delete force ' + (i + 1)));
    fb.append(tr);
  });
  const mb = $('sts-moments').tBodies[0];
  mb.replaceChildren();
  ((loads && loads.moments) || []).forEach((m, i) => {
    const tr = document.createElement('tr');
    cell(tr, vec3Inputs(m, (k, x) => edit((s) => { s.loads.moments[i][k] = x; }), 'moment ' + (i + 1)));
    cell(tr, button('×', () => edit((s) => { s.loads.moments.splice(i, 1); }), 'delete moment ' + (i + 1)));
    mb.append(tr);
  });
  $('sts-undo').disabled = hpos === 0;
  $('sts-redo').disabled = hpos >= hist.length - 1;
}

function ensureLoads(s) {
  if (!s.loads) {
    delete s.reaction;
    s.loads = { mass: 1, center_of_mass: centroid(s.contacts, 0.05) };
  }
  return s.loads;
}
function centroid(contacts, up) {
  if (!contacts.length) return [0, 0, up];
  const c = [0, 0, 0];
  contacts.forEach((p) => { for (let k = 0; k < 3; k++) c[k] += p.position[k] / contacts.length; });
  c[2] += up;
  return c;
}
function removeContact(i) {
  if (selected === i) selected = -1; else if (selected > i) selected--;
  return edit((s) => { s.contacts.splice(i, 1); });
}
function addContact(at) {
  return edit((s) => {
    const p = at || (s.contacts.length ? s.contacts[s.contacts.length - 1].position.map((x, k) => x + (k === 0 ? 0.02 : 0)) : [0, 0, 0]);
    s.contacts.push({ position: p, normal: [0, 0, 1] });
    selected = s.contacts.length - 1;
  });
}

$('sts-name').addEventListener('change', (e) => edit((s) => { if (e.target.value) s.name = e.target.value; else delete s.name; }));
$('sts-friction').addEventListener('change', (e) => edit((s) => { s.friction = e.target.value.trim(); }));
$('sts-mu').addEventListener('change', (e) => edit((s) => { s.mu = num(e.target.value); }));
// Mass and weight exclude each other in a scenario: setting one drops the other.
$('sts-mass').addEventListener('change', (e) => edit((s) => { const l = ensureLoads(s); delete l.weight; l.mass = num(e.target.value); }));
$('sts-weight').addEventListener('change', (e) => edit((s) => { const l = ensureLoads(s); delete l.mass; l.weight = num(e.target.value); }));
['x', 'y', 'z'].forEach((a, k) => $('sts-com-' + a).addEventListener('change', (e) => edit((s) => { ensureLoads(s).center_of_mass[k] = num(e.target.value); })));
$('sts-add-contact').addEventListener('click', () => addContact(null));
$('sts-add-force').addEventListener('click', () => edit((s) => { const l = ensureLoads(s); (l.forces = l.forces || []).push({ force: [0.1, 0, 0], point: l.center_of_mass.slice() }); }));
$('sts-add-moment').addEventListener('click', () => edit((s) => { const l = ensureLoads(s); (l.moments = l.moments || []).push([0, 0, 0.01]); }));
$('sts-undo').addEventListener('click', undo);
$('sts-redo').addEventListener('click', redo);
$('sts-export-toml').addEventListener('click', () => download('toml'));
$('sts-export-json').addEventListener('click', () => download('json'));
$('sts-open').addEventListener('change', (e) => { const f = e.target.files[0]; if (f) f.text().then((t) => openText(t, f.name).catch(showError)); });
document.addEventListener('dragover', (e) => e.preventDefault());
document.addEventListener('drop', (e) => {
  e.preventDefault();
  const f = e.dataTransfer.files[0];
  if (f) f.text().then((t) => openText(t, f.name).catch(showError));
});
document.addEventListener('keydown', (e) => {
  if (e.target.tagName === 'INPUT') return;
  if ((e.ctrlKey || e.metaKey) && e.key === 'z') { e.preventDefault(); undo(); }
  if ((e.ctrlKey || e.metaKey) && (e.key === 'y' || e.key === 'Z')) { e.preventDefault(); redo(); }
  if ((e.key === 'Delete' || e.key === 'Backspace') && selected >= 0) removeContact(selected);
});

function exportText(format) {
  const r = JSON.parse(export_scenario(JSON.stringify(state), format));
  if (!r.ok) throw new Error(r.error.message);
  return r.text;
}
function download(format) {
  let text;
  try { text = exportText(format); } catch (e) { showError(e); return; }
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
  a.download = (state.name || 'scenario').replace(/[^A-Za-z0-9._-]+/g, '-').slice(0, 60) + '.' + format;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
function openText(text, name) {
  const r = JSON.parse(parse_scenario(text, name || 'scenario.toml'));
  if (!r.ok) return Promise.reject(new Error(r.error.message));
  selected = -1;
  $('sts-status').textContent = '';
  const p = apply(r.scenario, true);
  fitCamera();
  return p;
}
function showError(e) { $('sts-status').textContent = String(e.message || e); }

// ---------- the answer, in words ----------
function classOf(res) {
  if (!res.ok) return 'error';
  const v = res.report.potential.verdict;
  if (v === 'unstable') return 'unstable';
  if (v !== 'stable') return 'unknown';
  const g = res.report.guaranteed;
  return g && g.verdict === true ? 'guaranteed' : 'partial';
}
const COLOURS = { unstable: 0xd62828, partial: 0xf08c00, guaranteed: 0x2b9348, unknown: 0x888888, error: 0x888888 };

function answerText(res) {
  const el = $('sts-answer');
  el.replaceChildren();
  const line = (k, v, cls) => {
    const d = document.createElement('div');
    const b = document.createElement('b'); b.textContent = k + ' ';
    const s = document.createElement('span'); s.textContent = v; if (cls) s.className = cls;
    d.append(b, s); el.append(d); return s;
  };
  if (!res.ok) {
    line('error', res.error.message, 'sts-error').dataset.field = res.error.field;
    return;
  }
  const r = res.report;
  const cls = classOf(res);
  const verdict = { stable: 'potentially stable', unstable: 'NOT potentially stable', unknown: 'unknown' }[r.potential.verdict] || r.potential.verdict;
  line('verdict', verdict + ' under ' + r.potential.friction + (cls === 'guaranteed' ? ' · guaranteed' : cls === 'partial' ? ' · partial' : ''), 'sts-class-' + cls).id = 'sts-verdict';
  const p = r.percentage;
  line('PS', p ? (p.value == null ? 'unknown' : fmt(p.value, 4) + ' % (' + p.method + ', n_z = ' + p.dimension + ')') : (r.percentage_unavailable || '—'));
  const g = r.guaranteed;
  let gt = '—';
  if (g) {
    if (g.verdict === true) gt = 'yes';
    else if (g.verdict === false) {
      gt = 'no';
      if (g.counterexample) {
        const loaded = g.counterexample.normal_forces.map((f, i) => [f, i]).filter((x) => x[0] !== 0).map((x) => 'P' + (x[1] + 1) + ': ' + fmt(x[0], 4) + ' N');
        gt += ': the vertex of V_N with F_z = ' + (loaded.join(', ') || '0') + ' is not stable';
      } else if (g.valid_normal_forces_empty) gt += ': V_N is empty, the body tips';
    } else gt = 'unknown';
  }
  line('guaranteed', gt);
  line('μ_min', r.mu_min_status === 'value' ? fmt(r.mu_min, 9) : r.mu_min_status === 'never' ? 'none: no friction suffices' : 'unknown');
  line('margin', r.margin == null ? 'unknown' : fmt(r.margin, 6));
  line('F_R', vecText(r.loads.F_R) + ' N');
  line('CoP', res.centre_of_pressure ? vecText(res.centre_of_pressure) + ' m' : '—');
  const reg = res.region;
  line('CoM region', reg.kind === 'polygon' ? reg.vertices.length + ' vertices (blue)' : reg.kind === 'unavailable' ? reg.field + ': ' + reg.reason : reg.kind);
  const t = timings.length ? timings[timings.length - 1] : null;
  if (t) line('engine', fmt(t.analyze_ms, 1) + ' ms');
}

// ---------- the 3-D scene ----------
const canvas = $('sts-canvas');
const renderer = new T.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setClearColor(0xf4f5f7);
const scene = new T.Scene();
const camera = new T.PerspectiveCamera(35, 16 / 9, 0.001, 100);
camera.up.set(0, 0, 1);
const controls = new T.OrbitControls(camera, canvas);
controls.addEventListener('change', () => renderer.render(scene, camera));
scene.add(new T.AmbientLight(0xffffff, 0.7));
const sun = new T.DirectionalLight(0xffffff, 0.8); sun.position.set(1, -2, 3); scene.add(sun);
let dynamic = new T.Group(); scene.add(dynamic);
let extent = 0.1; // the scene's size, for markers, arrows and the camera

function bounds() {
  const pts = state.contacts.map((c) => c.position);
  if (state.loads && state.loads.center_of_mass) pts.push(state.loads.center_of_mass);
  if (!pts.length) pts.push([0, 0, 0]);
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  pts.forEach((p) => { for (let k = 0; k < 3; k++) { if (isFinite(p[k])) { lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]); } } });
  for (let k = 0; k < 3; k++) if (!isFinite(lo[k])) { lo[k] = 0; hi[k] = 0; }
  return { lo, hi };
}
function fitCamera() {
  const { lo, hi } = bounds();
  extent = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.02);
  const c = new T.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
  controls.target.copy(c);
  camera.position.copy(c).add(new T.Vector3(0.9, -1.6, 1.2).multiplyScalar(extent * 1.6));
  camera.near = extent / 200; camera.far = extent * 100;
  camera.updateProjectionMatrix();
  controls.update();
}
function resize() {
  const w = canvas.clientWidth || 960, h = canvas.clientHeight || 540;
  renderer.setSize(w, h, false);
  camera.aspect = w / h; camera.updateProjectionMatrix();
  renderer.render(scene, camera);
}
window.addEventListener('resize', resize);
$('sts-reset').addEventListener('click', () => { fitCamera(); renderer.render(scene, camera); });

const v3 = (p) => new T.Vector3(p[0], p[1], p[2]);
function arrow(from, vec, len, hex) {
  const d = v3(vec); const n = d.length();
  if (!(n > 0) || !(len > 0)) return;
  const a = new T.ArrowHelper(d.normalize(), v3(from), len, hex, 0.25 * len, 0.12 * len);
  dynamic.add(a);
}
function lineLoop(pts2, z, hex) {
  if (pts2.length < 2) return;
  const g = new T.BufferGeometry().setFromPoints(pts2.map((p) => new T.Vector3(p[0], p[1], z)));
  dynamic.add(new T.LineLoop(g, new T.LineBasicMaterial({ color: hex })));
}
function groundZ(res) {
  if (res && res.ok && res.ground_z != null) return res.ground_z;
  const c = state.contacts[0];
  return c && isFinite(c.position[2]) ? c.position[2] : 0;
}

let pickables = []; // meshes a drag can move: { mesh, what: 'contact'|'com', index }
function drawScene(res) {
  scene.remove(dynamic);
  dynamic.traverse((o) => { if (o.geometry) o.geometry.dispose(); });
  dynamic = new T.Group(); scene.add(dynamic);
  pickables = [];
  const z0 = groundZ(res);
  const r = extent * 0.035;
  const grid = new T.GridHelper(extent * 6, 30, 0xbbbbbb, 0xdddddd);
  grid.rotation.x = Math.PI / 2; grid.position.set(controls.target.x, controls.target.y, z0 - 1e-4 * extent);
  dynamic.add(grid);
  const cls = classOf(res);
  // The body: the box of the contacts and the CoM (scenarios have no
  // geometry; as the viewer draws it), coloured by the class.
  const { lo, hi } = bounds();
  const size = [0, 1, 2].map((k) => Math.max(hi[k] - lo[k], 0.05 * extent));
  if (state.loads && state.loads.center_of_mass) size[2] = Math.max(size[2], 2 * (state.loads.center_of_mass[2] - lo[2]));
  const box = new T.Mesh(new T.BoxGeometry(size[0], size[1], size[2]), new T.MeshLambertMaterial({ color: COLOURS[cls], transparent: true, opacity: 0.18, depthWrite: false }));
  box.position.set((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2] + size[2] / 2);
  dynamic.add(box);
  const contactGeom = new T.SphereGeometry(r, 16, 12);
  state.contacts.forEach((c, i) => {
    const m = new T.Mesh(contactGeom, new T.MeshLambertMaterial({ color: i === selected ? 0x1d4ed8 : 0x222222 }));
    m.position.copy(v3(c.position));
    dynamic.add(m);
    pickables.push({ mesh: m, what: 'contact', index: i });
  });
  if (state.loads && state.loads.center_of_mass) {
    const c = state.loads.center_of_mass;
    const m = new T.Mesh(new T.SphereGeometry(r * 1.3, 20, 14), new T.MeshLambertMaterial({ color: 0x6a00f4 }));
    m.position.copy(v3(c)); dynamic.add(m);
    pickables.push({ mesh: m, what: 'com', index: 0 });
    // A disc, so that a press at its centre (where the CoP often is) grabs it.
    const mark = new T.Mesh(new T.CircleGeometry(r * 1.6, 24), new T.MeshBasicMaterial({ color: 0x6a00f4, side: T.DoubleSide, transparent: true, opacity: 0.55, depthWrite: false }));
    mark.position.set(c[0], c[1], z0 + 2e-4 * extent); dynamic.add(mark);
    pickables.push({ mesh: mark, what: 'com', index: 0 });
    const g = new T.BufferGeometry().setFromPoints([v3(c), new T.Vector3(c[0], c[1], z0)]);
    dynamic.add(new T.Line(g, new T.LineBasicMaterial({ color: 0x6a00f4 })));
  }
  if (!res.ok) return;
  lineLoop(res.support_polygon, z0 + 3e-4 * extent, 0x333333);
  const reg = res.region;
  if (reg.kind === 'polygon' && reg.vertices.length >= 3) {
    const shape = new T.Shape(reg.vertices.map((v) => new T.Vector2(v.com[0], v.com[1])));
    const m = new T.Mesh(new T.ShapeGeometry(shape), new T.MeshBasicMaterial({ color: 0x3a86ff, transparent: true, opacity: 0.3, side: T.DoubleSide, depthWrite: false }));
    m.position.z = z0 + 5e-4 * extent; dynamic.add(m);
    lineLoop(reg.vertices.map((v) => v.com), z0 + 6e-4 * extent, 0x3a86ff);
  }
  const rep = res.report;
  const fscale = Math.max(Math.hypot(...rep.loads.F_R), 1e-12);
  if (rep.potential.verdict === 'stable' && rep.potential.forces) {
    rep.potential.forces.forEach((f, i) => {
      const n = Math.hypot(...f);
      if (n > 1e-9 * fscale) arrow(state.contacts[i].position, f, extent * 0.6 * n / fscale, 0x2b9348);
    });
  } else if (rep.potential.verdict === 'unstable' && rep.potential.certificate) {
    const d = rep.potential.certificate.direction;
    const at = centroid(state.contacts, 0);
    arrow(at, d.slice(0, 3), extent * 0.5, 0xd62828);
    arrow(at, d.slice(3, 6), extent * 0.35, 0x9d0208);
  }
  if (res.centre_of_pressure) {
    const p = res.centre_of_pressure;
    const m = new T.Mesh(new T.SphereGeometry(r * 0.8, 12, 8), new T.MeshBasicMaterial({ color: 0xe63946 }));
    m.position.copy(v3(p)); dynamic.add(m);
    arrow(p, rep.loads.F_R, extent * 0.5, 0xe63946);
  }
  ((state.loads && state.loads.forces) || []).forEach((f) => arrow(f.point, f.force, extent * 0.4, 0xff7b00));
}

// ---------- dragging ----------
const ray = new T.Raycaster();
let drag = null; // { what, index, z, moved }
function pointerRay(e) {
  const rect = canvas.getBoundingClientRect();
  ray.setFromCamera(new T.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1), camera);
}
function onPlane(z) {
  const hit = new T.Vector3();
  return ray.ray.intersectPlane(new T.Plane(new T.Vector3(0, 0, 1), -z), hit) ? hit : null;
}
canvas.addEventListener('pointerdown', (e) => {
  if (e.button !== 0) return;
  pointerRay(e);
  const hits = ray.intersectObjects(pickables.map((p) => p.mesh), false);
  if (hits.length) {
    const p = pickables.find((q) => q.mesh === hits[0].object);
    const at = p.what === 'contact' ? state.contacts[p.index].position : state.loads.center_of_mass;
    // Dragged in the horizontal plane through the point grabbed (the CoM's
    // ring lies on the ground, the CoM above it), keeping the offset.
    const hit = hits[0].point;
    drag = { what: p.what, index: p.index, z: hit.z, offset: [at[0] - hit.x, at[1] - hit.y], moved: false };
    if (p.what === 'contact') selected = p.index;
    controls.enabled = false;
    canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
    schedule(performance.now());
  } else if (e.shiftKey) {
    const at = onPlane(groundZ(last));
    if (at) addContact([at.x, at.y, groundZ(last)]);
  }
});
canvas.addEventListener('pointermove', (e) => {
  if (!drag) return;
  pointerRay(e);
  const at = onPlane(drag.z);
  if (!at) return;
  const s = clone(state);
  const target = drag.what === 'contact' ? s.contacts[drag.index].position : s.loads.center_of_mass;
  target[0] = at.x + drag.offset[0]; target[1] = at.y + drag.offset[1];
  drag.moved = true;
  apply(s, false, true);
});
function endDrag(e) {
  if (!drag) return;
  const moved = drag.moved;
  drag = null;
  controls.enabled = true;
  try { canvas.releasePointerCapture(e.pointerId); } catch (err) { /* not captured */ }
  if (moved) apply(state, true);
}
canvas.addEventListener('pointerup', endDrag);
canvas.addEventListener('pointercancel', endDrag);

// ---------- the scripting API (docs/studio.md) ----------
window.studio = {
  /** The current state: a static scenario object (the scenario file schema). */
  state: () => clone(state),
  /** Replaces the state (one undo step); resolves to the answer once drawn. */
  setState: (s) => apply(clone(s), true),
  /** Edits a copy of the state with f(s); resolves to the answer once drawn. */
  edit: (f) => edit(f),
  /** The last answer: { ok, report (as `check --format json`), support_polygon, ground_z, centre_of_pressure, region } or { ok: false, error: { field, reason, message } }. */
  answer: () => clone(last),
  /** The answer after the edits in flight (a drag's last move) are drawn. */
  settled: () => (pending === null ? Promise.resolve(clone(last)) : schedule(pending, true)),
  /** The state as a scenario file: 'toml' or 'json'. Throws, naming the field, on a state the engine refuses. */
  export: (format) => exportText(format),
  /** Opens a scenario file's text (TOML or JSON, by name or first character). */
  open: (text, name) => openText(text, name),
  undo: () => undo(),
  redo: () => redo(),
  /** The class of the last answer: unstable, partial, guaranteed, unknown or error. */
  verdictClass: () => classOf(last),
  /** Per answer, ms: wait (edit to its frame), analyze (the engine), draw, total (edit to drawn answer). */
  timings: () => timings.slice(),
  /** Where a world point is drawn, in client pixels. */
  screenPoint: (p) => {
    const v = v3(p).project(camera);
    const rect = canvas.getBoundingClientRect();
    return { x: rect.left + (v.x + 1) / 2 * rect.width, y: rect.top + (1 - v.y) / 2 * rect.height };
  },
  resetView: () => { fitCamera(); renderer.render(scene, camera); },
};

resize();
fitCamera();
window.studio.ready = schedule(performance.now());
