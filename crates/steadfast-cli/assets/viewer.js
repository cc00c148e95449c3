// steadfast 3-D viewer (docs/viewer.md). Draws what the page's embedded JSON
// says: every pose, class, PS and load comes from the steadfast library; this
// script computes no kinematics. World frame F_0: z up, metres, newtons.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('sfv-data').textContent);
  var T = window.THREE;
  var CLASS_COLOUR = { unstable: 0xd7301f, partial: 0xf29b28, guaranteed: 0x1a9850, unknown: 0x8c8c8c };
  var CLASS_CSS = { unstable: '#d7301f', partial: '#f29b28', guaranteed: '#1a9850', unknown: '#8c8c8c' };
  var CLASS_TEXT = {
    unstable: 'unstable (PS = 0)',
    partial: 'partial (0 < PS < 100 %)',
    guaranteed: 'guaranteed (PS = 100 %)',
    unknown: 'unknown (undecided)'
  };
  var $ = function (id) { return document.getElementById(id); };
  var canvas = $('sfv-canvas');
  var state = { kind: data.kind, ready: false, t: 0, frame: 0, step: 0, cls: null, ps: null, playing: false, speed: 1, contactMarkers: 0 };

  var renderer;
  try {
    renderer = new T.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    $('sfv-note').textContent = 'This browser has no WebGL, so the 3-D view cannot be drawn (' + e.message + ').';
    return;
  }
  renderer.setPixelRatio(1);
  var scene = new T.Scene();
  scene.background = new T.Color(0xf7f7f4);
  var camera = new T.PerspectiveCamera(35, 16 / 9, 0.001, 100);
  camera.up.set(0, 0, 1);
  scene.add(new T.AmbientLight(0xffffff, 1.1));
  var sun = new T.DirectionalLight(0xffffff, 1.6);
  sun.position.set(1, -2, 3);
  scene.add(sun);
  var controls = new T.OrbitControls(camera, canvas);
  controls.addEventListener('change', function () { render(); });

  // The scene's extent, for sizes of markers and arrows and the camera.
  var box = new T.Box3();
  var growPoint = function (p) { box.expandByPoint(new T.Vector3(p[0], p[1], p[2])); };

  function render() { renderer.render(scene, camera); }

  function material(hex, opacity) {
    var m = new T.MeshLambertMaterial({ color: hex });
    if (opacity < 1) { m.transparent = true; m.opacity = opacity; m.depthWrite = false; }
    return m;
  }
  function line(points, hex) {
    var g = new T.BufferGeometry().setFromPoints(points.map(function (p) { return new T.Vector3(p[0], p[1], p[2]); }));
    return new T.Line(g, new T.LineBasicMaterial({ color: hex }));
  }
  function vlen(v) { return Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
  function fmt(x, d) { return x === null || x === undefined ? '–' : Number(x).toFixed(d === undefined ? 3 : d); }
  function fmtv(v, d) { return '(' + v.map(function (x) { return fmt(x, d); }).join(', ') + ')'; }
  function arrow(from, vec, len, hex) {
    var n = vlen(vec);
    var dir = n > 0 ? new T.Vector3(vec[0] / n, vec[1] / n, vec[2] / n) : new T.Vector3(0, 0, 1);
    var a = new T.ArrowHelper(dir, new T.Vector3(from[0], from[1], from[2]), Math.max(len, 1e-6), hex, 0.22 * len, 0.12 * len);
    a.visible = n > 0 && len > 0;
    // Drawn over the bodies: a reaction inside a cube is still seen.
    a.traverse(function (o) { if (o.material) { o.material.depthTest = false; o.material.transparent = true; o.material.opacity = 0.9; } o.renderOrder = 10; });
    return a;
  }
  function setArrow(a, from, vec, len) {
    var n = vlen(vec);
    a.visible = n > 0 && len > 0;
    if (!a.visible) return;
    a.position.set(from[0], from[1], from[2]);
    a.setDirection(new T.Vector3(vec[0] / n, vec[1] / n, vec[2] / n));
    a.setLength(len, 0.22 * len, 0.12 * len);
  }

  function groundAndPolygon(z, size, polygon) {
    var plane = new T.Mesh(new T.PlaneGeometry(8 * size, 8 * size), material(0xe4e2da, 1));
    plane.position.set(box.getCenter(new T.Vector3()).x, box.getCenter(new T.Vector3()).y, z - 1e-4 * size);
    scene.add(plane);
    var grid = new T.GridHelper(8 * size, 40, 0xb8b5aa, 0xcfccc2);
    grid.rotation.x = Math.PI / 2;
    grid.position.copy(plane.position);
    grid.position.z = z - 5e-5 * size;
    scene.add(grid);
    if (polygon.length >= 3) {
      var shape = new T.Shape(polygon.map(function (p) { return new T.Vector2(p[0], p[1]); }));
      var poly = new T.Mesh(new T.ShapeGeometry(shape), new T.MeshBasicMaterial({ color: 0x3b6fb6, transparent: true, opacity: 0.35, depthWrite: false }));
      poly.position.z = z + 2e-4 * size;
      scene.add(poly);
      var ring = polygon.concat([polygon[0]]).map(function (p) { return [p[0], p[1], z + 3e-4 * size]; });
      scene.add(line(ring, 0x1f4e8c));
    }
  }
  function contactMarkers(points, size) {
    var g = new T.Group();
    g.name = 'contacts';
    var geo = new T.SphereGeometry(0.025 * size, 16, 12);
    var mat = new T.MeshLambertMaterial({ color: 0x202020 });
    points.forEach(function (p) {
      var m = new T.Mesh(geo, mat);
      m.position.set(p[0], p[1], p[2]);
      g.add(m);
    });
    scene.add(g);
    state.contactMarkers = g.children.length;
    return g;
  }
  function frameCamera(dir) {
    var c = box.getCenter(new T.Vector3());
    var s = box.getSize(new T.Vector3()).length();
    var d = new T.Vector3(dir[0], dir[1], dir[2]).normalize().multiplyScalar((M ? 1.5 : 1.9) * s);
    camera.position.copy(c).add(d);
    camera.near = s / 200; camera.far = s * 50;
    camera.updateProjectionMatrix();
    controls.target.copy(c);
    controls.update();
  }
  function legend(rows) {
    $('sfv-legend').innerHTML = rows.map(function (r) {
      return '<div><span class="sw" style="background:' + r[0] + '"></span>' + r[1] + '</div>';
    }).join('');
  }
  function resize() {
    var w = Math.max(320, Math.round(canvas.parentElement.clientWidth || 960));
    var h = Math.round(Math.min(560, w * 9 / 16));
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    var tl = $('sfv-timeline');
    if (!tl.hidden) { tl.width = w; tl.height = 150; drawTimeline(); }
    render();
  }
  var classLegend = ['unstable', 'partial', 'guaranteed', 'unknown'].map(function (c) { return [CLASS_CSS[c], 'body: ' + CLASS_TEXT[c]]; });

  // ---------------------------------------------------------------- motion
  var M = data.kind === 'motion' ? data : null;
  var bodyMeshes = [];
  var copMarker, forceArrow, forceScale;
  function buildMotion() {
    M.contacts.forEach(growPoint);
    M.frames.forEach(function (f) {
      f.poses.forEach(function (p, i) {
        var d = M.bodies[i].dims || [0.01, 0.01, 0.01];
        var r = vlen(d) / 2;
        box.expandByPoint(new T.Vector3(p[0] - r, p[1] - r, p[2] - r));
        box.expandByPoint(new T.Vector3(p[0] + r, p[1] + r, p[2] + r));
      });
    });
    var size = box.getSize(new T.Vector3()).length();
    groundAndPolygon(0, size, M.support_polygon);
    // Solid terrain above the ground (a plan's step): [lowest, highest corner].
    (M.terrain || []).forEach(function (b) {
      var geo = new T.BoxGeometry(b[1][0] - b[0][0], b[1][1] - b[0][1], b[1][2] - b[0][2]);
      var m = new T.Mesh(geo, material(0xb8b0a0, 1));
      m.position.set((b[0][0] + b[1][0]) / 2, (b[0][1] + b[1][1]) / 2, (b[0][2] + b[1][2]) / 2);
      m.name = 'terrain';
      scene.add(m);
    });
    contactMarkers(M.contacts, size * 0.6);
    M.bodies.forEach(function (b) {
      var d = b.dims;
      var geo = d ? new T.BoxGeometry(d[0], d[1], d[2]) : new T.SphereGeometry(0.02 * size, 16, 12);
      var mesh = new T.Mesh(geo, material(CLASS_COLOUR.unknown, 1));
      mesh.matrixAutoUpdate = false;
      mesh.add(new T.LineSegments(new T.EdgesGeometry(geo), new T.LineBasicMaterial({ color: 0x333333 })));
      mesh.userData = { system: b.system, body: b.body };
      scene.add(mesh);
      bodyMeshes.push(mesh);
    });
    copMarker = new T.Mesh(new T.CylinderGeometry(0.02 * size, 0.02 * size, 0.004 * size, 24), new T.MeshBasicMaterial({ color: 0x7b3294, depthTest: false, transparent: true, opacity: 0.9 }));
    copMarker.renderOrder = 10;
    copMarker.rotation.x = Math.PI / 2;
    scene.add(copMarker);
    forceScale = M.max_force > 0 ? 0.45 * size / M.max_force : 0;
    forceArrow = arrow([0, 0, 0], [0, 0, 1], 0, 0x7b3294);
    scene.add(forceArrow);
    legend(classLegend.concat([
      ['#202020', 'contact points P_i'],
      ['#3b6fb6', 'support polygon (hull of the contacts)'],
      ['#7b3294', 'centre of pressure, F_R arrow: ' + fmt(forceScale * 1000, 1) + ' mm per N']
    ].concat(M.terrain && M.terrain.length ? [['#b8b0a0', 'terrain (the step)']] : [])));
    $('sfv-controls').hidden = false;
    $('sfv-timeline').hidden = false;
    var scrub = $('sfv-scrub');
    scrub.max = String(M.t_f);
    scrub.addEventListener('input', function () { setTime(parseFloat(scrub.value)); });
    $('sfv-play').addEventListener('click', function () { state.playing ? pause() : play(); });
    $('sfv-speed').addEventListener('change', function () { state.speed = parseFloat($('sfv-speed').value); });
    var tl = $('sfv-timeline');
    var scrubAt = function (e) {
      var r = tl.getBoundingClientRect();
      var x = (e.clientX - r.left) * tl.width / r.width;
      setTime((x - TL.left) / (tl.width - TL.left - TL.right) * M.t_f);
    };
    var dragging = false;
    tl.addEventListener('pointerdown', function (e) { dragging = true; scrubAt(e); });
    window.addEventListener('pointerup', function () { dragging = false; });
    tl.addEventListener('pointermove', function (e) { if (dragging) scrubAt(e); });
    $('sfv-note').textContent = M.frames.length + ' of ' + M.report.instants + ' instants posed (h = ' + M.report.h +
      ' s); the bands use the class boundaries refined to ' + M.report.tolerance + ' s. Friction ' + M.report.friction +
      ', μ = ' + M.report.mu + '. Executable: ' + (M.report.executable ? 'yes' : 'no (unstable or unknown somewhere)') + '.' +
      (M.note ? ' ' + M.note : '');
    frameCamera([0.45, -1, 0.55]);
  }
  // The interval holding t: the bands' exact class at any time.
  function intervalAt(t) {
    var iv = M.report.intervals;
    for (var i = 0; i < iv.length; i++) if (t <= iv[i].to) return iv[i];
    return iv.length ? iv[iv.length - 1] : null;
  }
  function classAt(t) {
    var iv = intervalAt(t);
    return iv ? iv.class : 'unknown';
  }
  // The frame nearest t.
  function frameAt(t) {
    var f = M.frames, lo = 0, hi = f.length - 1;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (f[mid].t <= t) lo = mid; else hi = mid; }
    return Math.abs(f[hi].t - t) < Math.abs(f[lo].t - t) ? hi : lo;
  }
  var m4 = new T.Matrix4();
  function setTime(t) {
    t = Math.min(Math.max(isFinite(t) ? t : 0, 0), M.t_f);
    var k = frameAt(t), f = M.frames[k], cls = classAt(t);
    state.t = t; state.frame = k; state.step = f.step; state.cls = cls; state.ps = f.ps;
    state.frameT = f.t; state.frameClass = f.class;
    f.poses.forEach(function (p, i) {
      m4.set(p[3], p[4], p[5], p[0], p[6], p[7], p[8], p[1], p[9], p[10], p[11], p[2], 0, 0, 0, 1);
      bodyMeshes[i].matrix.copy(m4);
      bodyMeshes[i].matrixWorldNeedsUpdate = true;
      bodyMeshes[i].material.color.setHex(CLASS_COLOUR[cls]);
    });
    if (f.cop) {
      copMarker.visible = true;
      copMarker.position.set(f.cop[0], f.cop[1], f.cop[2] + 0.002 * forceScale);
      setArrow(forceArrow, f.cop, f.F_R, vlen(f.F_R) * forceScale);
    } else {
      copMarker.visible = false;
      forceArrow.visible = false;
    }
    $('sfv-scrub').value = String(t);
    $('sfv-time').textContent = 't = ' + t.toFixed(3) + ' s';
    $('sfv-readout').textContent =
      't      ' + fmt(t, 3) + ' s (frame at ' + fmt(f.t, 3) + ' s)\n' +
      'class  ' + cls + '\n' +
      'PS     ' + (f.ps === null ? '–' : fmt(f.ps, 2) + ' %') + '\n' +
      'F_R    ' + fmtv(f.F_R, 3) + ' N\n' +
      'M_O    ' + fmtv(f.M_O, 4) + ' N·m\n' +
      'CoP    ' + (f.cop ? fmtv(f.cop.slice(0, 2), 4) + ' m' : 'none (F_Rz ≤ 0)');
    drawTimeline();
    render();
  }
  var TL = { left: 44, right: 10, top: 10, bottom: 24 };
  function drawTimeline() {
    if (!M) return;
    var c = $('sfv-timeline'), g = c.getContext('2d');
    var W = c.width, H = c.height, w = W - TL.left - TL.right, h = H - TL.top - TL.bottom;
    var X = function (t) { return TL.left + t / M.t_f * w; };
    var Y = function (ps) { return TL.top + (1 - ps / 100) * h; };
    g.clearRect(0, 0, W, H);
    M.report.intervals.forEach(function (iv) {
      g.fillStyle = CLASS_CSS[iv.class];
      g.globalAlpha = 0.3;
      g.fillRect(X(iv.from), TL.top, Math.max(1, X(iv.to) - X(iv.from)), h);
    });
    g.globalAlpha = 1;
    g.strokeStyle = '#888'; g.lineWidth = 1;
    g.strokeRect(TL.left, TL.top, w, h);
    g.fillStyle = '#333'; g.font = '11px sans-serif'; g.textAlign = 'right'; g.textBaseline = 'middle';
    [0, 50, 100].forEach(function (p) { g.fillText(p + ' %', TL.left - 4, Y(p)); });
    g.save(); g.translate(10, TL.top + h / 2); g.rotate(-Math.PI / 2); g.textAlign = 'center'; g.fillText('PS', 0, 0); g.restore();
    g.textAlign = 'center'; g.textBaseline = 'top';
    var step = Math.pow(10, Math.floor(Math.log10(M.t_f / 2 || 1)));
    if (M.t_f / step > 12) step *= 2;
    for (var t = 0; t <= M.t_f + 1e-9; t += step) g.fillText(+t.toFixed(6) + (t + step > M.t_f + 1e-9 ? ' s' : ''), X(t), TL.top + h + 4);
    g.strokeStyle = '#111'; g.lineWidth = 1.5; g.beginPath();
    // PS between two frames of different classes jumps at the refined
    // boundary rather than ramping across it.
    var prev = null;
    M.frames.forEach(function (f) {
      if (f.ps === null) { prev = null; return; }
      if (prev === null) g.moveTo(X(f.t), Y(f.ps));
      else {
        var iv = intervalAt(prev.t);
        if (iv && f.t > iv.to) { g.lineTo(X(iv.to), Y(prev.ps)); g.lineTo(X(iv.to), Y(f.ps)); }
        g.lineTo(X(f.t), Y(f.ps));
      }
      prev = f;
    });
    g.stroke();
    g.strokeStyle = '#1f4e8c'; g.lineWidth = 2; g.beginPath();
    g.moveTo(X(state.t), TL.top); g.lineTo(X(state.t), TL.top + h); g.stroke();
  }
  var last = null;
  function tick(now) {
    if (!state.playing) return;
    if (last !== null) {
      var t = state.t + (now - last) / 1000 * state.speed;
      if (t >= M.t_f) { setTime(M.t_f); pause(); return; }
      setTime(t);
    }
    last = now;
    requestAnimationFrame(tick);
  }
  function play() {
    if (state.t >= M.t_f) setTime(0);
    state.playing = true; last = null;
    $('sfv-play').textContent = '❚❚ pause';
    requestAnimationFrame(tick);
  }
  function pause() { state.playing = false; $('sfv-play').textContent = '▶ play'; }

  // ---------------------------------------------------------------- static
  function buildStatic() {
    var S = data;
    S.contacts.forEach(function (c) { growPoint(c.position); });
    growPoint(S.body.min); growPoint(S.body.max);
    var size = box.getSize(new T.Vector3()).length();
    var b0 = S.body.min, b1 = S.body.max;
    var dims = [b1[0] - b0[0], b1[1] - b0[1], b1[2] - b0[2]];
    var bodyGeo = new T.BoxGeometry(dims[0], dims[1], dims[2]);
    var body = new T.Mesh(bodyGeo, material(CLASS_COLOUR[S.class], 0.45));
    body.position.set((b0[0] + b1[0]) / 2, (b0[1] + b1[1]) / 2, (b0[2] + b1[2]) / 2);
    body.add(new T.LineSegments(new T.EdgesGeometry(bodyGeo), new T.LineBasicMaterial({ color: 0x333333 })));
    body.name = 'body';
    scene.add(body);
    if (S.ground_z !== null) groundAndPolygon(S.ground_z, size, S.support_polygon);
    contactMarkers(S.contacts.map(function (c) { return c.position; }), size * 0.6);
    // Where the CoM may go, at its own height (docs/regions.md): the
    // equilibrium region's outline and the guaranteed region's pieces.
    state.regionVertices = 0;
    state.guaranteedPieces = null;
    if (S.region) {
      var ring = S.region.equilibrium.concat([S.region.equilibrium[0]]);
      scene.add(line(ring, 0x1b7837));
      state.regionVertices = S.region.equilibrium.length;
      if (S.region.guaranteed) {
        state.guaranteedPieces = S.region.guaranteed.length;
        var mat = new T.MeshBasicMaterial({ color: 0x00441b, transparent: true, opacity: 0.35, depthWrite: false, side: T.DoubleSide });
        S.region.guaranteed.forEach(function (piece) {
          var shape = new T.Shape(piece.map(function (p) { return new T.Vector2(p[0], p[1]); }));
          var m = new T.Mesh(new T.ShapeGeometry(shape), mat);
          m.position.z = piece[0][2];
          scene.add(m);
        });
      }
    }
    if (S.center_of_mass) {
      var g = new T.Mesh(new T.SphereGeometry(0.02 * size, 16, 12), new T.MeshBasicMaterial({ color: 0x000000 }));
      g.position.set(S.center_of_mass[0], S.center_of_mass[1], S.center_of_mass[2]);
      scene.add(g);
    }
    // Friction pyramids / cones: edges from the contact, to 18 % of the scene size.
    var coneLen = 0.18 * size;
    S.contacts.forEach(function (c) {
      var p = c.position, tips = c.generators.map(function (g) {
        var n = vlen(g);
        return [p[0] + g[0] / n * coneLen, p[1] + g[1] / n * coneLen, p[2] + g[2] / n * coneLen];
      });
      var every = S.cone ? 4 : 1;
      tips.forEach(function (q, i) { if (i % every === 0) scene.add(line([p, q], 0x3b6fb6)); });
      scene.add(line(tips.concat([tips[0]]), 0x3b6fb6));
    });
    var rows = classLegend.slice();
    rows.push(['#202020', 'contact points P_i']);
    if (S.region) {
      rows.push(['#1b7837', 'equilibrium region of the CoM (at its height)']);
      if (S.region.guaranteed) rows.push(['#00441b', S.region.guaranteed.length ? 'guaranteed region (PS = 100 %)' : 'guaranteed region (PS = 100 %): empty']);
    }
    rows.push(['#3b6fb6', (S.cone ? 'friction cones' : 'friction pyramids') + ' (' + S.friction + ', μ = ' + S.contacts[0].mu + ')']);
    var lines = ['verdict ' + S.class, 'F_R     ' + fmtv(S.F_R, 3) + ' N', 'M_O     ' + fmtv(S.M_O, 4) + ' N·m',
      'PS      ' + (S.report.percentage && S.report.percentage.value !== null ? fmt(S.report.percentage.value, 2) + ' %' : '–')];
    if (S.witness) {
      var fmax = Math.max.apply(null, S.witness.map(vlen));
      var ws = fmax > 0 ? 0.3 * size / fmax : 0;
      S.witness.forEach(function (f, i) { scene.add(arrow(S.contacts[i].position, f, vlen(f) * ws, 0x0b6e2e)); });
      rows.push(['#0b6e2e', 'witness contact forces: ' + fmt(ws * 1000, 1) + ' mm per N']);
    }
    if (S.certificate) {
      var c = S.certificate, cf = c.slice(0, 3), cm = c.slice(3);
      scene.add(arrow(S.reference_point, cf, 0.35 * size, 0xc51b7d));
      scene.add(arrow(S.reference_point, cm, 0.25 * size, 0x4d9221));
      rows.push(['#c51b7d', 'certificate c_F (direction) at O']);
      rows.push(['#4d9221', 'certificate c_M (direction) at O']);
      lines.push('c       ' + fmtv(cf, 3) + '; ' + fmtv(cm, 3));
    }
    if (S.cop) {
      var fs = 0.3 * size / Math.max(vlen(S.F_R), 1e-12);
      scene.add(arrow(S.cop, S.F_R, vlen(S.F_R) * fs, 0x7b3294));
      rows.push(['#7b3294', 'F_R at the centre of pressure: ' + fmt(fs * 1000, 1) + ' mm per N']);
      lines.push('CoP     ' + fmtv(S.cop.slice(0, 2), 4) + ' m');
    }
    legend(rows);
    $('sfv-readout').textContent = lines.join('\n');
    $('sfv-note').textContent = 'Body drawn as the ' + S.body.rule + '. Lengths in m, forces in N, moments in N·m (about O = ' +
      fmtv(S.reference_point, 3) + ').';
    state.cls = S.class;
    frameCamera([0.9, -1.3, 1.0]);
  }

  // Screen position (CSS pixels in the canvas) of a world point: for tests
  // and tooltips.
  function project(p) {
    var v = new T.Vector3(p[0], p[1], p[2]).project(camera);
    var r = canvas.getBoundingClientRect();
    return { x: (v.x + 1) / 2 * r.width, y: (1 - v.y) / 2 * r.height, px: (v.x + 1) / 2 * canvas.width, py: (1 - v.y) / 2 * canvas.height };
  }
  function bodyPoint(i, local) {
    var v = new T.Vector3(local[0], local[1], local[2]).applyMatrix4(bodyMeshes[i].matrix);
    return [v.x, v.y, v.z];
  }

  if (M) buildMotion(); else buildStatic();
  $('sfv-reset').addEventListener('click', function () {
    if (M) frameCamera([0.45, -1, 0.55]); else frameCamera([0.9, -1.3, 1.0]);
    render();
  });
  window.addEventListener('resize', resize);
  resize();
  if (M) setTime(0); else render();
  state.ready = true;
  window.steadfastViewer = {
    state: state, data: data, setTime: M ? setTime : function () {}, render: render, project: project,
    bodyPoint: bodyPoint, bodies: bodyMeshes.map(function (m) { return m.userData; }), camera: camera, canvas: canvas,
    play: M ? play : function () {}, pause: M ? pause : function () {}
  };
})();
