// steadfast studio (docs/studio.md). Runs inside the module script after
// wasm-bindgen's glue, whose initSync, analyze, analyze_motion,
// parse_scenario and export_scenario are in scope. The page computes
// nothing about stability: every answer is the engine's
// (crates/steadfast-studio), in WebAssembly. The state is a scenario (the
// schema of scenario files): static, or an I-Cubes motion when it has a
// `robot` table (the motion mode), so an export is a real scenario file.
const T = window.THREE;
const $ = (id) => document.getElementById(id);

// The engine's wasm, gzipped and base64-encoded in the page.
const wasmText = $('sts-wasm').textContent.trim();
const gz = new Blob([Uint8Array.from(atob(wasmText), (c) => c.charCodeAt(0))]);
initSync({ module: await new Response(gz.stream().pipeThrough(new DecompressionStream('gzip'))).arrayBuffer() });

const clone = (o) => JSON.parse(JSON.stringify(o));
const fmt = (x, d) => (x == null || !isFinite(x) ? '—' : Number(x).toFixed(d === undefined ? 6 : d));
const vecText = (v, d) => '(' + v.map((x) => fmt(x, d === undefined ? 4 : d)).join(', ') + ')';

// ---------- state, history, URL fragment ----------
let state = clone(JSON.parse($('sts-start').textContent));
// A URDF robot's file, beside its scenario: { name, text } (from the CLI,
// or opened on the page with the scenario); not part of the state.
let urdf = JSON.parse($('sts-urdf').textContent);
const fromHash = readHash();
if (fromHash) state = fromHash;
const hist = [JSON.stringify(state)];
let hpos = 0;
let last = null; // the last answer
let selected = -1; // selected contact
const timings = []; // { analyze_ms, total_ms } per answer
let waiters = [];
let refit = true; // fit the camera to the next answer (the first, a file opened)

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

const isMotion = (s) => s != null && s.robot !== undefined;
function compute(editAt) {
  const t0 = performance.now();
  const lattice = isLattice(state);
  const motion = !lattice && isMotion(state);
  const text = JSON.stringify(state);
  // A lattice preview lasts while the group is the one it was made for.
  if (!lattice || (preview && preview.state !== text)) preview = null;
  const res = JSON.parse(lattice ? analyze_lattice(text) : motion ? motionAnswer(text) : analyze(text));
  const t1 = performance.now();
  res.engine_ms = t1 - t0;
  last = res;
  $('sts-static-panel').hidden = motion || lattice;
  $('sts-motion-panel').hidden = !motion;
  $('sts-lattice-panel').hidden = !lattice;
  $('sts-tl-box').hidden = !((motion && res.ok) || (lattice && preview));
  $('sts-help-static').hidden = motion || lattice;
  $('sts-help-motion').hidden = !(motion || lattice);
  if (lattice) {
    latticePanel(res);
    drawLattice(res);
  } else if (motion) {
    motionPanel(res);
    drawMotion(res);
  } else {
    stopPlaying();
    if (res.ok) res.layers = layersOf();
    panel();
    drawScene(res);
    answerText(res);
  }
  renderer.render(scene, camera);
  const t2 = performance.now();
  // wait: edit to the frame that draws it; analyze: the engine (JSON in and
  // out included); draw: panel, scene and WebGL calls.
  const layers_ms = res.layers ? res.layers.layers_ms : 0;
  timings.push({ wait_ms: t0 - editAt, analyze_ms: t1 - t0, layers_ms, draw_ms: t2 - t1 - layers_ms, total_ms: t2 - editAt });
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

// The engine's answer for a motion: an I-Cubes one, or a URDF robot's with
// the URDF file it names (which must have been opened with it).
const baseName = (p) => String(p).split(/[\\/]/).pop();
function motionAnswer(text) {
  const file = state.robot.urdf;
  if (file === undefined) return analyze_motion(text);
  if (!urdf || baseName(urdf.name) !== baseName(file)) {
    const reason = 'open the URDF file ' + file + ' with the scenario (both files at once)';
    return JSON.stringify({ ok: false, error: { field: 'robot.urdf', reason, message: 'robot.urdf: ' + reason } });
  }
  return analyze_urdf(text, urdf.text);
}
function commonPanel() {
  $('sts-name').value = state.name || '';
  $('sts-friction').value = state.friction || 'pyramid:4';
  $('sts-mu').value = state.mu;
  $('sts-undo').disabled = hpos === 0;
  $('sts-redo').disabled = hpos >= hist.length - 1;
}
function panel() {
  commonPanel();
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
function openFiles(list) {
  // A plan's export folder also holds its marker file: scenario files only.
  const all = Array.from(list || []);
  const files = all.filter((f) => /\.(toml|json)$/i.test(f.name));
  const robots = all.filter((f) => /\.urdf$/i.test(f.name));
  if (!files.length && !robots.length) { showError(new Error('no .toml, .json or .urdf file among those opened')); return; }
  const read = (list) => Promise.all(list.map((f) => f.text().then((text) => ({ text, name: f.name }))));
  Promise.all([read(robots), read(files)])
    .then(([us, fs]) => {
      if (us.length) urdf = us[0];
      if (!fs.length) return schedule(performance.now());
      return fs.length === 1 ? openText(fs[0].text, fs[0].name) : openMany(fs, us);
    })
    .catch(showError);
}
$('sts-open').addEventListener('change', (e) => openFiles(e.target.files));
document.addEventListener('dragover', (e) => e.preventDefault());
document.addEventListener('drop', (e) => { e.preventDefault(); openFiles(e.dataTransfer.files); });
document.addEventListener('keydown', (e) => {
  if (e.target.tagName === 'INPUT') return;
  if ((e.ctrlKey || e.metaKey) && e.key === 'z') { e.preventDefault(); undo(); }
  if ((e.ctrlKey || e.metaKey) && (e.key === 'y' || e.key === 'Z')) { e.preventDefault(); redo(); }
  if ((e.key === 'Delete' || e.key === 'Backspace') && selected >= 0 && !isMotion(state) && !isLattice(state)) removeContact(selected);
  if (e.key === ' ' && mres()) { e.preventDefault(); togglePlay(); }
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
function parsed(text, name) {
  const r = JSON.parse(parse_scenario(text, name || 'scenario.toml'));
  if (!r.ok) throw new Error((name ? name + ': ' : '') + r.error.message);
  return r;
}
function openText(text, name) {
  let r;
  try { r = parsed(text, name); } catch (e) { return Promise.reject(e); }
  setMoves([]);
  return openState(r.scenario);
}
// Opens a state; `record` false for a move of an open sequence (the
// sequence is one undo step: undo goes back to before it opened).
function openState(s, record = true) {
  selected = -1;
  frameIndex = 0;
  $('sts-status').textContent = '';
  const p = apply(s, record);
  refit = true;
  return p;
}
// Several motions (a plan's exported moves, PLAN-move-NN.toml, a
// simultaneous move or a tilt with the PLAN-move-NN.urdf it names): played
// in the order of their names, one after the other.
function openMany(files, robots = []) {
  let ms;
  try {
    ms = files.slice().sort((a, b) => a.name.localeCompare(b.name, undefined, { numeric: true }))
      .map((f) => ({ name: f.name, r: parsed(f.text, f.name) }));
  } catch (e) { return Promise.reject(e); }
  const bad = ms.find((m) => m.r.kind !== 'motion' && m.r.kind !== 'urdf');
  if (bad) return Promise.reject(new Error(bad.name + ': several files open as a sequence of motions; this one is a ' + bad.r.kind + ' scenario'));
  const list = [];
  for (const m of ms) {
    let u = null;
    if (m.r.kind === 'urdf') {
      u = robots.find((r) => baseName(r.name) === baseName(m.r.scenario.robot.urdf));
      if (!u) return Promise.reject(new Error(m.name + ': robot.urdf: open the URDF file ' + m.r.scenario.robot.urdf + ' with it'));
    }
    list.push({ name: m.name, scenario: m.r.scenario, urdf: u });
  }
  setMoves(list);
  return openMove(0, true);
}
// Opens move k of the sequence (with its URDF file, for a URDF motion).
function openMove(k, record) {
  const m = moves[k];
  if (m.urdf) urdf = m.urdf;
  return openState(clone(m.scenario), record);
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
  const mc = p && p.method === 'monte_carlo' && p.interval;
  line('PS', p ? (p.value == null ? 'unknown' : (mc ? '≈ ' : '') + fmt(p.value, 4) + ' % (' + p.method + ', n_z = ' + p.dimension + (mc ? ', 95 % interval ' + fmt(p.interval[0], 2) + '–' + fmt(p.interval[1], 2) + ' %' : '') + ')') : (r.percentage_unavailable || '—'));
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
  const L = res.layers;
  if (L && !L.ok) line('layers', L.error.message, 'sts-error');
  else if (L && L.guaranteed === null) line('layers', L.why);
  else if (L && layerOpts.guaranteed) {
    const g = L.guaranteed;
    line('guaranteed region', g.kind === 'exact' ? (g.pieces.length ? g.pieces.length + ' pieces, ' + fmt(g.area * 1e4, 3) + ' cm², exact (dark green)' : 'empty, exactly') : g.kind === 'equilibrium' ? 'the whole equilibrium region (no tangential load)' : g.kind + ' (not drawn: `steadfast region --what guaranteed`)');
  }
  if (L && L.ok && layerOpts.contours) line('PS contours', L.contours.filter((c) => c.segments.length).map((c) => c.level + ' %').join(', ') || 'none: PS stays below 25 %');
  if (res.engine_ms != null) line('engine', fmt(res.engine_ms, 1) + ' ms' + (res.layers ? ' + layers ' + fmt(res.layers.layers_ms, 1) + ' ms' : ''));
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
  const pts = Array.isArray(state.contacts) ? state.contacts.map((c) => c.position) : [];
  if (state.loads && state.loads.center_of_mass) pts.push(state.loads.center_of_mass);
  if (!pts.length) pts.push([0, 0, 0]);
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  pts.forEach((p) => { for (let k = 0; k < 3; k++) { if (isFinite(p[k])) { lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]); } } });
  for (let k = 0; k < 3; k++) if (!isFinite(lo[k])) { lo[k] = 0; hi[k] = 0; }
  return { lo, hi };
}
function fitCamera() {
  const { lo, hi } = isMotion(state) || isLattice(state) ? motionBounds() : bounds();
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
  if (isMotion(state)) return 0;
  const c = state.contacts[0];
  return c && isFinite(c.position[2]) ? c.position[2] : 0;
}

let pickables = []; // meshes a drag can move: { mesh, what: 'contact'|'com', index }
// Empties the scene's dynamic group and draws the ground grid at z0.
function clearScene(z0) {
  scene.remove(dynamic);
  dynamic.traverse((o) => { if (o.geometry) o.geometry.dispose(); });
  dynamic = new T.Group(); scene.add(dynamic);
  pickables = [];
  const grid = new T.GridHelper(extent * 6, 30, 0xbbbbbb, 0xdddddd);
  grid.rotation.x = Math.PI / 2; grid.position.set(controls.target.x, controls.target.y, z0 - 1e-4 * extent);
  dynamic.add(grid);
}
function drawScene(res) {
  if (refit) { refit = false; fitCamera(); }
  const z0 = groundZ(res);
  clearScene(z0);
  const r = extent * 0.035;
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
  drawLayers(res, z0);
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

// ---------- the layers on the ground (guaranteed region, PS contours) ----------
const layerOpts = { guaranteed: true, contours: false, grid: 24 };
// The engine's layers for the state, when any is on (the timing of the
// answer includes them: layers_ms).
function layersOf() {
  if (!layerOpts.guaranteed && !layerOpts.contours) return null;
  const t0 = performance.now();
  const r = JSON.parse(layers(JSON.stringify(state), layerOpts.contours ? layerOpts.grid : 0));
  r.layers_ms = performance.now() - t0;
  return r;
}
function drawLayers(res, z0) {
  const L = res.layers;
  if (!L || !L.ok) return;
  if (layerOpts.guaranteed && L.guaranteed && L.guaranteed.pieces) {
    L.guaranteed.pieces.forEach((q) => {
      if (q.length < 3) return;
      const shape = new T.Shape(q.map((v) => new T.Vector2(v[0], v[1])));
      const m = new T.Mesh(new T.ShapeGeometry(shape), new T.MeshBasicMaterial({ color: 0x1b5e20, transparent: true, opacity: 0.45, side: T.DoubleSide, depthWrite: false }));
      m.position.z = z0 + 7e-4 * extent; dynamic.add(m);
    });
  }
  if (layerOpts.contours) {
    L.contours.forEach((c, k) => {
      if (!c.segments.length) return;
      const pts = [];
      c.segments.forEach((s) => { pts.push(new T.Vector3(s[0][0], s[0][1], z0 + 9e-4 * extent), new T.Vector3(s[1][0], s[1][1], z0 + 9e-4 * extent)); });
      const g = new T.BufferGeometry().setFromPoints(pts);
      dynamic.add(new T.LineSegments(g, new T.LineBasicMaterial({ color: [0x9ecae1, 0x4292c6, 0x2171b5, 0x08306b][k] || 0x2166ac })));
    });
  }
}
$('sts-layer-guaranteed').addEventListener('change', (e) => { layerOpts.guaranteed = e.target.checked; schedule(performance.now()); });
$('sts-layer-contours').addEventListener('change', (e) => { layerOpts.contours = e.target.checked; schedule(performance.now()); });
$('sts-layer-grid').addEventListener('change', (e) => { layerOpts.grid = Math.round(num(e.target.value)); schedule(performance.now()); });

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
  if (e.button !== 0 || isMotion(state) || isLattice(state)) return;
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

// ---------- the motion mode (an I-Cubes motion, as `analyze` runs it) ----------
let frameIndex = 0; // the drawn frame of the last motion answer
let playing = null; // { start, t0 } while playing
let moves = []; // a sequence of motions: { name, scenario }
let moveIndex = 0;
let bodyMeshes = []; // per body of the answer
let motionDyn = null; // { cop, arrow }
let preview = null; // lattice mode: { index, res } of the rotation drawn
// The motion answer drawn: the motion mode's, or a lattice move's preview.
function mres() {
  if (last && last.ok && last.kind === 'motion') return last;
  return preview && preview.res.ok ? preview.res : null;
}
const DEG = 180 / Math.PI;

function setMoves(list) {
  moves = list;
  moveIndex = 0;
  const sel = $('sts-moves');
  sel.replaceChildren();
  moves.forEach((m, k) => { const o = document.createElement('option'); o.value = String(k); o.textContent = (k + 1) + ': ' + m.name; sel.append(o); });
  $('sts-moves-row').hidden = moves.length < 2;
}
function selectMove(k) {
  if (!(k >= 0 && k < moves.length)) return Promise.reject(new Error('move ' + k + ': there are ' + moves.length));
  moveIndex = k;
  $('sts-moves').value = String(k);
  return openMove(k, false);
}
$('sts-moves').addEventListener('change', (e) => { stopPlaying(); selectMove(Number(e.target.value)).catch(showError); });

function motionBounds() {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  const grow = (p, r) => { for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], p[k] - r); hi[k] = Math.max(hi[k], p[k] + r); } };
  const res = mres();
  if (res) {
    res.contacts.forEach((p) => grow(p, 0));
    const f = res.frames;
    [f[0], f[Math.floor(f.length / 2)], f[f.length - 1]].forEach((fr) => fr.poses.forEach((p, i) => {
      const d = res.bodies[i].dims || [0, 0, 0];
      grow(p, Math.max(...d) / 2);
    }));
  } else if (last && last.ok && last.kind === 'lattice') {
    last.parts.forEach((p) => grow(p.pose, Math.max(...p.dims) / 2));
  } else if (Array.isArray(state.contacts)) state.contacts.forEach((c) => grow(c.position, 0));
  for (let k = 0; k < 3; k++) if (!isFinite(lo[k])) { lo[k] = 0; hi[k] = 0.1; }
  return { lo, hi };
}

// The class of the drawn instant (the answer's own word for it).
function motionClass(res) {
  if (!res || !res.ok) return 'error';
  const f = res.frames[Math.min(frameIndex, res.frames.length - 1)];
  return f ? f.class : 'unknown';
}

function motionPanel(res) {
  commonPanel();
  const d = state.discretisation || {};
  $('sts-h').value = d.h != null ? d.h : '';
  $('sts-h').placeholder = d.n_d != null ? 'n_d = ' + d.n_d : '';
  $('sts-instants').textContent = res.ok ? res.report.instants + ' instants' : '';
  const tb = $('sts-joints').tBodies[0];
  tb.replaceChildren();
  // I-Cubes: a list, θ_2, θ_3, …; a URDF robot: a map by joint name.
  const list = Array.isArray(state.motion) ? state.motion.map((m, k) => [k, 'θ_' + (k + 2), m]) : Object.entries(state.motion || {}).map(([n, m]) => [n, n, m]);
  // Degrees for the I-Cubes' revolute joints; a URDF joint in its own unit
  // (rad, or m for a prismatic one), as the scenario file has it.
  const unit = Array.isArray(state.motion) ? DEG : 1;
  $('sts-joints').tHead.rows[0].cells[1].textContent = unit === DEG ? 'q0 (°)' : 'q0';
  $('sts-joints').tHead.rows[0].cells[2].textContent = unit === DEG ? 'qf (°)' : 'qf';
  list.forEach(([k, name, m]) => {
    const tr = document.createElement('tr');
    cell(tr).textContent = name;
    if (m.kind !== 'quintic') {
      const td = cell(tr); td.colSpan = 3; td.textContent = m.kind + ' (edit the file)';
      tb.append(tr); return;
    }
    ['q0', 'qf'].forEach((q) => {
      const td = cell(tr, numInput(m[q] * unit, (x) => edit((s) => { s.motion[k][q] = num(x) / unit; }), name + ' ' + q, unit === DEG ? '1' : '0.01'));
      if (unit !== DEG) return;
      // A slider within a turn either way (J1 and J3 are continuous, J2
      // spans 270°, §3.1): the move's end angle, re-analysed when released.
      const r = document.createElement('input');
      r.type = 'range'; r.min = '-180'; r.max = '180'; r.step = '1'; r.value = String(m[q] * DEG);
      r.setAttribute('aria-label', name + ' ' + q + ' slider');
      r.addEventListener('change', () => edit((s) => { s.motion[k][q] = Number(r.value) / DEG; }));
      td.append(r);
    });
    cell(tr, numInput(m.t_f, (x) => edit((s) => { s.motion[k].t_f = num(x); }), name + ' t_f', '0.5'));
    tb.append(tr);
  });
  const c = state.contacts;
  $('sts-motion-contacts').textContent = Array.isArray(c)
    ? c.map((p, i) => 'P' + (i + 1) + ' ' + vecText(p.position, 3)).join(' · ')
    : state.robot.urdf !== undefined ? 'from the robot\u2019s collision geometry on the ground (' + JSON.stringify(c) + ')'
      : 'the convex hull of the passive bodies\u2019 bottom faces (' + JSON.stringify(c) + ')';
}
$('sts-h').addEventListener('change', (e) => edit((s) => {
  s.discretisation = s.discretisation || {};
  if (e.target.value === '') delete s.discretisation.h;
  else { s.discretisation.h = num(e.target.value); delete s.discretisation.n_d; }
}));

function poseMatrix(p) {
  return new T.Matrix4().set(p[3], p[4], p[5], p[0], p[6], p[7], p[8], p[1], p[9], p[10], p[11], p[2], 0, 0, 0, 1);
}

function drawMotion(res) {
  if (refit && res.ok) { refit = false; fitCamera(); }
  clearScene(0);
  bodyMeshes = [];
  motionDyn = null;
  if (!res.ok) { stopPlaying(); motionText(res); renderer.render(scene, camera); return; }
  frameIndex = Math.min(frameIndex, res.frames.length - 1);
  const r = extent * 0.02;
  const heaviest = Math.max(...res.bodies.map((b) => b.mass), 1e-12);
  res.bodies.forEach((b) => {
    const d = b.dims;
    // A URDF link without one collision box: a sphere at its mass centre, its
    // volume in proportion to its mass.
    const geo = d ? new T.BoxGeometry(d[0], d[1], d[2]) : new T.SphereGeometry(extent * 0.06 * Math.cbrt(b.mass / heaviest), 16, 12);
    const m = new T.Mesh(geo, new T.MeshLambertMaterial({ color: 0x888888, transparent: true, opacity: 0.75 }));
    m.matrixAutoUpdate = false;
    const edges = new T.LineSegments(new T.EdgesGeometry(m.geometry), new T.LineBasicMaterial({ color: b.system === 'passive' ? 0x333333 : 0x1d4ed8 }));
    m.add(edges);
    dynamic.add(m);
    bodyMeshes.push(m);
  });
  const cg = new T.SphereGeometry(r, 12, 8);
  res.contacts.forEach((p) => { const m = new T.Mesh(cg, new T.MeshLambertMaterial({ color: 0x222222 })); m.position.copy(v3(p)); dynamic.add(m); });
  lineLoop(res.support_polygon, 3e-4 * extent, 0x333333);
  const cop = new T.Mesh(new T.SphereGeometry(r * 0.9, 12, 8), new T.MeshBasicMaterial({ color: 0xe63946 }));
  dynamic.add(cop);
  const fr = new T.ArrowHelper(new T.Vector3(0, 0, 1), new T.Vector3(), extent * 0.5, 0xe63946, extent * 0.08, extent * 0.04);
  dynamic.add(fr);
  motionDyn = { cop, arrow: fr };
  const tr = $('sts-time');
  tr.max = String(res.frames.length - 1);
  showFrame(frameIndex);
}

function showFrame(i) {
  const res = mres();
  if (!res) return;
  frameIndex = Math.max(0, Math.min(i, res.frames.length - 1));
  const f = res.frames[frameIndex];
  const colour = COLOURS[f.class] || COLOURS.unknown;
  f.poses.forEach((p, k) => {
    const m = bodyMeshes[k];
    m.matrix.copy(poseMatrix(p));
    m.matrixWorldNeedsUpdate = true;
    m.material.color.setHex(colour);
  });
  if (f.cop) {
    motionDyn.cop.visible = true; motionDyn.arrow.visible = true;
    motionDyn.cop.position.copy(v3(f.cop));
    motionDyn.arrow.position.copy(v3(f.cop));
    const n = Math.hypot(...f.F_R);
    if (n > 0) {
      motionDyn.arrow.setDirection(v3(f.F_R).normalize());
      const len = extent * 0.6 * n / Math.max(res.max_force, 1e-12);
      motionDyn.arrow.setLength(len, 0.25 * len, 0.12 * len);
    }
  } else { motionDyn.cop.visible = false; motionDyn.arrow.visible = false; }
  $('sts-time').value = String(frameIndex);
  $('sts-t').textContent = 't = ' + fmt(f.t, 3) + ' s';
  if (preview && res === preview.res) motionText(res, preview.label); else motionText(res);
  drawTimeline(res);
  renderer.render(scene, camera);
}
$('sts-time').addEventListener('input', (e) => { stopPlaying(); showFrame(Number(e.target.value)); });

// A function adding `key value` lines to the answer box `el`.
function answerLine(el) {
  return (k, v, cls) => {
    const d = document.createElement('div');
    const b = document.createElement('b'); b.textContent = k + ' ';
    const s = document.createElement('span'); s.textContent = v; if (cls) s.className = cls;
    d.append(b, s); el.append(d); return s;
  };
}
function motionText(res, title) {
  const el = $('sts-answer');
  el.replaceChildren();
  const line = answerLine(el);
  if (!res.ok) { line('error', res.error.message, 'sts-error').dataset.field = res.error.field; return; }
  const r = res.report;
  if (title) line('move', title + ' (apply it, or ▶ another)');
  else if (moves.length > 1) line('move', (moveIndex + 1) + ' of ' + moves.length + ': ' + moves[moveIndex].name);
  line('motion', r.executable ? 'executable: never unstable' : 'NOT executable', r.executable ? 'sts-class-guaranteed' : 'sts-class-unstable').id = 'sts-verdict';
  r.intervals.forEach((iv) => line(iv.class, fmt(iv.from, 5) + ' – ' + fmt(iv.to, 5) + ' s', 'sts-class-' + iv.class));
  const f = res.frames[frameIndex];
  line('at t', fmt(f.t, 4) + ' s: ' + f.class + (f.ps != null ? ', PS ' + fmt(f.ps, 2) + ' %' : ''), 'sts-class-' + f.class);
  line(r.joints ? 'q' : 'θ', f.theta.map((q, k) => (r.joints ? r.joints[k] + ' = ' + fmt(q, 4) : 'θ_' + (k + 2) + ' = ' + fmt(q * DEG, 2) + '°')).join(', '));
  line('F_R', vecText(f.F_R) + ' N');
  line('CoP', f.cop ? vecText(f.cop) + ' m' : '—');
  line('instants', r.instants + ' (h = ' + fmt(r.h, 4) + ' s, ' + r.friction + ', μ = ' + r.mu + ')');
  if (res.engine_ms != null) line('engine', fmt(res.engine_ms, 1) + ' ms' + (res.layers ? ' + layers ' + fmt(res.layers.layers_ms, 1) + ' ms' : ''));
}

// The class intervals as bands and PS(t) as a line, with the drawn instant.
const TL = { left: 34, right: 8, top: 6, bottom: 16 };
function drawTimeline(res) {
  const c = $('sts-timeline');
  const w0 = c.clientWidth || 900, h0 = c.clientHeight || 90;
  if (c.width !== w0) c.width = w0;
  if (c.height !== h0) c.height = h0;
  const g = c.getContext('2d');
  g.clearRect(0, 0, w0, h0);
  const w = w0 - TL.left - TL.right, h = h0 - TL.top - TL.bottom;
  const f = res.frames;
  const t0 = f[0].t, t1 = f[f.length - 1].t || 1;
  const X = (t) => TL.left + (t - t0) / Math.max(t1 - t0, 1e-12) * w;
  const Y = (ps) => TL.top + (1 - ps / 100) * h;
  const css = { unstable: '#d62828', partial: '#f08c00', guaranteed: '#2b9348', unknown: '#888888' };
  res.report.intervals.forEach((iv) => {
    g.fillStyle = css[iv.class] || css.unknown; g.globalAlpha = 0.25;
    g.fillRect(X(iv.from), TL.top, Math.max(X(iv.to) - X(iv.from), 1), h);
  });
  g.globalAlpha = 1;
  g.strokeStyle = '#1d1d1f'; g.lineWidth = 1.5; g.beginPath();
  let on = false;
  f.forEach((fr) => { if (fr.ps == null) { on = false; return; } if (on) g.lineTo(X(fr.t), Y(fr.ps)); else g.moveTo(X(fr.t), Y(fr.ps)); on = true; });
  g.stroke();
  g.fillStyle = '#555'; g.font = '10px system-ui'; g.textAlign = 'right'; g.textBaseline = 'middle';
  [0, 100].forEach((p) => g.fillText(p + ' %', TL.left - 3, Y(p)));
  g.textAlign = 'center'; g.textBaseline = 'top';
  [t0, (t0 + t1) / 2, t1].forEach((t) => g.fillText(fmt(t, 2) + ' s', X(t), TL.top + h + 2));
  g.strokeStyle = '#1d4ed8'; g.lineWidth = 2; g.beginPath();
  const x = X(f[frameIndex].t); g.moveTo(x, TL.top); g.lineTo(x, TL.top + h); g.stroke();
}
function timelineAt(e) {
  const res = mres();
  if (!res) return;
  const c = $('sts-timeline'); const rect = c.getBoundingClientRect();
  const f = res.frames; const t0 = f[0].t, t1 = f[f.length - 1].t;
  const t = t0 + (e.clientX - rect.left - TL.left) / Math.max(rect.width - TL.left - TL.right, 1) * (t1 - t0);
  stopPlaying();
  showFrame(frameAt(t));
}
let tlDrag = false;
$('sts-timeline').addEventListener('pointerdown', (e) => { tlDrag = true; timelineAt(e); });
$('sts-timeline').addEventListener('pointermove', (e) => { if (tlDrag) timelineAt(e); });
window.addEventListener('pointerup', () => { tlDrag = false; });

// The last frame at or before t.
function frameAt(t) {
  const f = mres().frames;
  let lo = 0, hi = f.length - 1;
  while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (f[mid].t <= t) lo = mid; else hi = mid - 1; }
  return lo;
}

// Plays in real time (the motion's own seconds); with several moves and
// "play all", on into the next. Resolves when it stops, with the frames
// shown: [{ move, t, class }].
function play() {
  const res = mres();
  if (!res) return Promise.resolve([]);
  if (playing) return playing.promise;
  let resolve;
  const promise = new Promise((r) => { resolve = r; });
  if (frameIndex >= res.frames.length - 1) frameIndex = 0;
  playing = { start: performance.now(), t0: res.frames[frameIndex].t, shown: [], promise, resolve, speed: 1 };
  $('sts-play').textContent = '❚❚ pause';
  requestAnimationFrame(tick);
  return promise;
}
function tick(now) {
  if (!playing) return;
  const res = mres();
  if (!res) { stopPlaying(); return; }
  const t = playing.t0 + (now - playing.start) / 1000 * playing.speed;
  showFrame(frameAt(t));
  const f = res.frames[frameIndex];
  playing.shown.push({ move: moveIndex, t: f.t, class: f.class });
  if (frameIndex >= res.frames.length - 1) {
    if (moves.length > 1 && moveIndex < moves.length - 1 && $('sts-play-all').checked) {
      const p = playing;
      selectMove(moveIndex + 1).then(() => {
        if (playing !== p) return;
        p.start = performance.now(); p.t0 = mres().frames[0].t;
        requestAnimationFrame(tick);
      });
      return;
    }
    stopPlaying();
    return;
  }
  requestAnimationFrame(tick);
}
function stopPlaying() {
  if (!playing) return;
  const p = playing;
  playing = null;
  $('sts-play').textContent = '▶ play';
  p.resolve(p.shown);
}
function togglePlay() { if (playing) stopPlaying(); else play(); }
$('sts-play').addEventListener('click', togglePlay);

// ---------- the lattice mode (an I-Cubes group as the planner models it) ----------
const isLattice = (s) => s != null && s.start !== undefined;
const CELL = 0.06; // d, m: the lattice's cell (the cube's edge, §5.1.2)
const cellsText = (v) => v.join(' ');
function cellsOf(text) {
  const v = String(text).trim().split(/[\s,]+/).map(Number);
  return v.length === 3 && v.every(Number.isInteger) ? v : null;
}

function latticePanel(res) {
  commonPanel();
  $('sts-duration').value = state.duration != null ? state.duration : '';
  $('sts-steps').value = state.steps_per_turn != null ? state.steps_per_turn : 8;
  const cb = $('sts-cubes').tBodies[0];
  cb.replaceChildren();
  state.start.cubes.forEach((q, i) => {
    const tr = document.createElement('tr');
    cell(tr).textContent = 'C' + (i + 1);
    [0, 1, 2].forEach((k) => cell(tr, numInput(q[k], (x) => edit((s) => { s.start.cubes[i][k] = num(x); }), 'cube ' + (i + 1) + ' ' + 'xyz'[k], '1')));
    cell(tr, button('×', () => edit((s) => { s.start.cubes.splice(i, 1); }), 'delete cube ' + (i + 1)));
    cb.append(tr);
  });
  const lb = $('sts-links').tBodies[0];
  lb.replaceChildren();
  state.start.links.forEach((l, i) => {
    const tr = document.createElement('tr');
    cell(tr).textContent = 'L' + (i + 1);
    ['a', 'j2', 'b', 'na', 'nb'].forEach((key) => {
      const inp = document.createElement('input');
      inp.type = 'text'; inp.value = cellsText(l[key]);
      inp.setAttribute('aria-label', 'link ' + (i + 1) + ' ' + key);
      inp.title = 'three integers';
      inp.addEventListener('change', () => {
        const v = cellsOf(inp.value);
        if (!v) { showError(new Error('start.links[' + i + '].' + key + ': three integers, e.g. 1 0 1')); return; }
        edit((s) => { s.start.links[i][key] = v; });
      });
      cell(tr, inp);
    });
    const att = document.createElement('span');
    [0, 1].forEach((e) => {
      const c = document.createElement('input');
      c.type = 'checkbox'; c.checked = l.attached ? l.attached[e] : true;
      c.title = 'end ' + ['a', 'b'][e] + ' attached'; c.setAttribute('aria-label', c.title + ', link ' + (i + 1));
      c.addEventListener('change', () => edit((s) => { const k = s.start.links[i]; k.attached = (k.attached || [true, true]).slice(); k.attached[e] = c.checked; }));
      att.append(c);
    });
    cell(tr, att);
    cell(tr, button('×', () => edit((s) => { s.start.links.splice(i, 1); }), 'delete link ' + (i + 1)));
    lb.append(tr);
  });
  const list = $('sts-lattice-moves');
  list.replaceChildren();
  if (!res.ok) return;
  res.moves.forEach((m, k) => {
    const row = document.createElement('div');
    if (preview && preview.index === k) row.className = 'sts-previewed';
    const rot = m.move.kind === 'rotate';
    row.append(rot ? button('▶', () => previewMove(k), 'preview ' + m.label) : document.createElement('i'));
    const t = document.createElement('span'); t.textContent = m.label; row.append(t);
    if (rot) {
      const ok = document.createElement('b');
      ok.textContent = m.stability.executable ? '✓' : '✗';
      ok.className = m.stability.executable ? 'sts-class-guaranteed' : 'sts-class-unstable';
      ok.title = m.stability.executable ? 'executable: potentially stable at every instant' : m.stability.unstable_instants + ' unstable instants';
      row.append(ok);
    }
    row.append(button('apply', () => applyMove(k), 'apply ' + m.label));
    list.append(row);
  });
}
$('sts-duration').addEventListener('change', (e) => edit((s) => { if (e.target.value === '') delete s.duration; else s.duration = num(e.target.value); }));
$('sts-steps').addEventListener('change', (e) => edit((s) => { s.steps_per_turn = num(e.target.value); }));
$('sts-add-cube').addEventListener('click', () => edit((s) => {
  const c = s.start.cubes;
  const x = c.length ? Math.max(...c.map((q) => q[0])) + 2 : 0;
  c.push([x, 0, 0]);
}));
// A link lying on the last cube's top face, end b free (edit its cells).
$('sts-add-link').addEventListener('click', () => edit((s) => {
  const q = s.start.cubes.length ? s.start.cubes[s.start.cubes.length - 1] : [0, 0, 0];
  const a = [q[0], q[1], q[2] + 1];
  s.start.links.push({ a, j2: [a[0] + 1, a[1], a[2]], b: [a[0] + 2, a[1], a[2]], na: [0, 0, -1], nb: [0, 0, -1], attached: [true, false] });
}));

function drawTerrain() {
  const step = state.terrain && state.terrain.step;
  if (!step) return;
  const { lo, hi } = motionBounds();
  const x0 = step.x * CELL, x1 = Math.max(hi[0], x0) + 4 * CELL;
  const y0 = lo[1] - 3 * CELL, y1 = hi[1] + 3 * CELL, h = step.height * CELL;
  const m = new T.Mesh(new T.BoxGeometry(x1 - x0, y1 - y0, h), new T.MeshLambertMaterial({ color: 0xb8b0a0 }));
  m.position.set((x0 + x1) / 2, (y0 + y1) / 2, h / 2);
  dynamic.add(m);
}

function drawLattice(res) {
  if (preview) { drawMotion(preview.res); drawTerrain(); latticeText(res); renderer.render(scene, camera); return; }
  if (refit && res.ok) { refit = false; fitCamera(); }
  clearScene(0);
  bodyMeshes = []; motionDyn = null;
  if (res.ok) {
    res.parts.forEach((p) => {
      const m = new T.Mesh(new T.BoxGeometry(p.dims[0], p.dims[1], p.dims[2]), new T.MeshLambertMaterial({ color: p.name.startsWith('cube') ? 0x9aa5b1 : 0x6c8ebf, transparent: true, opacity: 0.85 }));
      m.matrixAutoUpdate = false; m.matrix.copy(poseMatrix(p.pose));
      m.add(new T.LineSegments(new T.EdgesGeometry(m.geometry), new T.LineBasicMaterial({ color: 0x333333 })));
      dynamic.add(m);
    });
    const r = extent * 0.015;
    const cg = new T.SphereGeometry(r, 12, 8);
    res.contacts.forEach((p) => { const m = new T.Mesh(cg, new T.MeshLambertMaterial({ color: 0x222222 })); m.position.copy(v3(p)); dynamic.add(m); });
    lineLoop(res.support_polygon, 3e-4 * extent, 0x333333);
  }
  drawTerrain();
  latticeText(res);
  renderer.render(scene, camera);
}

function latticeText(res) {
  if (!res.ok) { motionText(res); return; }
  if (preview) { motionText(preview.res, preview.label); return; }
  const el = $('sts-answer');
  el.replaceChildren();
  const line = answerLine(el);
  const s = state.start;
  line('group', s.cubes.length + ' cubes, ' + s.links.length + ' links (' + CELL + ' m cells)').id = 'sts-verdict';
  const rot = res.moves.filter((m) => m.move.kind === 'rotate');
  line('moves', res.moves.length + ' allowed: ' + rot.length + ' rotations (' + rot.filter((m) => m.stability.executable).length + ' executable at T = ' + res.duration + ' s per 90°), ' + (res.moves.length - rot.length) + ' attach or detach');
  line('contacts', res.contacts.length + ' (the hull of the resting cubes\u2019 bottom corners)');
  if (lastPlan) line('plan', lastPlan);
  if (res.engine_ms != null) line('engine', fmt(res.engine_ms, 1) + ' ms' + (res.layers ? ' + layers ' + fmt(res.layers.layers_ms, 1) + ' ms' : ''));
}

function previewMove(k) {
  const m = last.moves[k];
  const r = JSON.parse(lattice_move(JSON.stringify(state), k));
  if (!r.ok) { showError(new Error(r.error.message)); return Promise.resolve(null); }
  const t0 = performance.now();
  const res = JSON.parse(analyze_motion(JSON.stringify(r.scenario)));
  res.engine_ms = performance.now() - t0;
  timings.push({ wait_ms: 0, analyze_ms: performance.now() - t0, draw_ms: 0, total_ms: performance.now() - t0 });
  stopPlaying();
  preview = { index: k, label: m.label, res, scenario: r.scenario, state: JSON.stringify(state) };
  frameIndex = 0;
  $('sts-tl-box').hidden = !res.ok;
  latticePanel(last);
  drawLattice(last);
  return Promise.resolve(clone(res));
}
function applyMove(k) {
  const m = last.moves[k];
  preview = null;
  return edit((s) => { s.start = m.after; });
}

let lastPlan = null; // the last plan's summary, in words
function runPlan() {
  $('sts-status').textContent = 'planning…';
  return new Promise((resolve) => setTimeout(resolve, 20)).then(() => {
    const t0 = performance.now();
    const r = JSON.parse(plan_lattice(JSON.stringify(state)));
    const ms = performance.now() - t0;
    $('sts-status').textContent = '';
    if (!r.ok) throw new Error(r.error.message);
    const p = r.result;
    lastPlan = p.outcome + ': ' + p.moves.length + ' moves, ' + p.total_rotations + ' rotations, ' + fmt(p.total_duration, 1) + ' s' + (p.executable ? ', every rotation executable' : '') + ' (' + fmt(ms / 1000, 1) + ' s to plan)';
    if (p.certificate) lastPlan += '; ' + p.certificate;
    // Its motions in the order they run: rotations, simultaneous moves and
    // the tilt (the last two URDF motions, each with its URDF).
    if (r.motions.length) {
      setMoves(r.motions.map((m) => ({ name: 'move ' + (m.index + 1) + ': ' + m.name, scenario: m.scenario, urdf: m.urdf })));
      return openMove(0, true).then(() => ({ result: p, plan_ms: ms }));
    }
    schedule(performance.now());
    return { result: p, plan_ms: ms };
  });
}
$('sts-plan').addEventListener('click', () => { stopPlaying(); runPlan().catch(showError); });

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
  /** The class of the last answer (motion mode: of the drawn instant): unstable, partial, guaranteed, unknown or error. */
  verdictClass: () => (isLattice(state) ? (preview ? motionClass(preview.res) : last.ok ? 'unknown' : 'error') : isMotion(state) ? motionClass(last) : classOf(last)),
  /** Static mode: the layers drawn, { guaranteed, contours, grid }; a promise of the answer (its `layers`) once drawn. */
  setLayers: (o) => { Object.assign(layerOpts, o || {}); $('sts-layer-guaranteed').checked = layerOpts.guaranteed; $('sts-layer-contours').checked = layerOpts.contours; $('sts-layer-grid').value = String(layerOpts.grid); return schedule(performance.now()); },
  /** Edits a copy of the state as a drag's intermediate frame does (no undo step; drawn at the next animation frame); a promise of the answer once drawn. */
  dragFrame: (f) => { const s = clone(state); f(s); return apply(s, false, true); },
  /** Sets the URDF file beside a URDF robot's scenario ({ name, text }); a promise of the answer. */
  setUrdf: (u) => { urdf = u ? { name: String(u.name), text: String(u.text) } : null; return schedule(performance.now()); },
  /** 'static', 'motion' or 'lattice'. */
  mode: () => (isLattice(state) ? 'lattice' : isMotion(state) ? 'motion' : 'static'),
  /** Lattice mode: draws rotation k of the answer's `moves` as a motion; a promise of its motion answer. */
  previewMove: (k) => previewMove(k),
  /** Lattice mode: the motion scenario of the rotation previewed (as `plan --export` writes it), or null. */
  previewScenario: () => (preview ? clone(preview.scenario) : null),
  /** Lattice mode: applies move k (the group becomes its `after`); a promise of the new answer. */
  applyMove: (k) => applyMove(k),
  /** Lattice mode: runs the planner on the problem; resolves to { result (as `plan --format json`), plan_ms } and opens its motions as a sequence (rotations, and simultaneous moves and the tilt as URDF motions with their URDF). */
  plan: () => runPlan(),
  /** Motion mode: draws frame i of the answer's `frames` (clamped); returns the frame drawn. */
  showFrame: (i) => { stopPlaying(); showFrame(i); const r = mres(); return r ? clone(r.frames[frameIndex]) : null; },
  /** Motion mode: the index of the drawn frame. */
  frameIndex: () => frameIndex,
  /** Motion mode: plays from the drawn frame in real time (times `speed`); resolves, once stopped, to the frames drawn: [{ move, t, class }]. */
  play: (speed) => { const p = play(); if (playing) playing.speed = speed > 0 ? speed : 1; return p; },
  /** Stops playing. */
  stop: () => stopPlaying(),
  /** Opens several motion files ([{ text, name }], e.g. a plan's exported moves) as a sequence, in the order of their names, with the URDF files ([{ text, name }]) its URDF motions name. */
  openMany: (files, urdfs) => openMany(files, urdfs || []),
  /** The sequence of motions opened: [{ name, scenario, urdf }] (urdf: { name, text } of a URDF motion, else null; empty for one file). */
  moves: () => clone(moves),
  /** Motion sequence: opens move k (0-based); a promise of its answer. */
  selectMove: (k) => selectMove(k),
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
