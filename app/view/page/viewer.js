// rubble view: the page. Every picture is rendered by rubble on the server (OSMesa) at the size
// of #stage; this script only asks for frames, keeps one request in flight (a slow link drops
// intermediate frames, never queues them), and turns the mouse into a window on the world.
'use strict';

const params = new URLSearchParams(location.search);
const token = params.get('token') || '';
if (token) history.replaceState(null, '', location.pathname);  // the cookie carries it on

const $ = (id) => document.getElementById(id);
const state = {
  info: null, series: null, frame: 0, playing: false, view: null, layout: null,
  inFlight: false, wanted: null, shownKey: '', runs: [], lastVersion: -1,
};

function api(path, options = {}) {
  // After a reload the address bar has no token: the cookie the first load set carries it.
  if (token) options.headers = Object.assign({'X-Rubble-Token': token}, options.headers || {});
  return fetch(path, options);
}

async function errorText(res) {
  try { return (await res.json()).error || res.statusText; } catch (e) { return res.statusText; }
}

function message(text) {
  const m = $('message');
  m.hidden = !text;
  m.textContent = text || '';
}

// The slider counts the frames of the shown run that has the most (the longest, or the one with
// slow-motion frames); the others show their frame at the same instant.
function leadRun() {
  if (!state.info) return 0;
  let best = state.runs[0] ?? 0;
  for (const k of state.runs)
    if (state.info.runs[k].frames.length > state.info.runs[best].frames.length) best = k;
  return best;
}
function frames() { return state.info ? state.info.runs[leadRun()].frames : []; }

function frameParams(extra = {}) {
  const p = new URLSearchParams();
  p.set('frame', state.frame);
  if (state.info.runs.length > 1) {
    p.set('runs', state.runs.join(','));
    p.set('lead', leadRun());
  }
  p.set('color', $('color').value);
  if ($('color').value === 'displacement') p.set('since', $('since').value || '0');
  p.set('cmap', $('cmap').value);
  p.set('marks', $('marks').checked ? 1 : 0);
  p.set('chains', $('chains').checked ? 1 : 0);
  p.set('overlays', $('overlays').checked ? 1 : 0);
  p.set('bar', $('bar').checked ? 1 : 0);
  if ($('lossless').checked) p.set('fmt', 'png');
  if (state.view) {
    p.set('cx', state.view.cx.toFixed(4));
    p.set('cy', state.view.cy.toFixed(4));
    p.set('hw', state.view.hw.toFixed(4));
  }
  for (const [k, v] of Object.entries(extra)) p.set(k, v);
  return p;
}

function stageSize() {
  const r = $('stage').getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  const even = (v) => Math.max(16, Math.min(4096, 2 * Math.round(v * dpr / 2)));
  return {w: even(r.width), h: even(r.height)};
}

// Asks for the current frame; while one is on its way, remembers only the newest wish.
function requestFrame() {
  if (!state.info || frames().length === 0) return;
  const size = stageSize();
  const query = frameParams({w: size.w, h: size.h}).toString();
  if (state.inFlight) { state.wanted = query; return; }
  if (query === state.shownKey) return;
  fetchFrame(query);
}

async function fetchFrame(query) {
  state.inFlight = true;
  document.body.dataset.frameState = 'loading';
  try {
    const res = await api('/api/frame?' + query);
    if (!res.ok) {
      message(await errorText(res));
    } else {
      const blob = await res.blob();
      const url = URL.createObjectURL(blob);
      const img = $('frame');
      await new Promise((done) => { img.onload = done; img.onerror = done; img.src = url; });
      if (img.dataset.url) URL.revokeObjectURL(img.dataset.url);
      img.dataset.url = url;
      state.layout = JSON.parse(res.headers.get('X-Rubble-Layout') || 'null');
      state.shownKey = query;
      message(res.headers.get('X-Rubble-Note') || '');
    }
  } catch (e) {
    message('lost the server: ' + e);
  }
  state.inFlight = false;
  if (state.wanted && state.wanted !== state.shownKey) {
    const next = state.wanted;
    state.wanted = null;
    fetchFrame(next);
  } else {
    state.wanted = null;
    document.body.dataset.frameState = 'ready';
    document.body.dataset.frame = String(state.frame);
    document.body.dataset.query = state.shownKey;  // what is shown, for tests and bug reports
  }
}

function showWhere() {
  const f = frames()[state.frame];
  if (!f) {
    $('where').textContent = 'no frame yet';
    message(state.info && state.info.growing ? 'no frame yet: the world has not been shown (run or step it)' : 'this run has no frames');
    return;
  }
  const [quake, time, periodEnd, psi] = f;
  $('where').textContent = `quake ${quake}${periodEnd ? '' : ' (during)'} · t = ${time.toFixed(2)} s · Ψ = ${psi.toFixed(3)}`;
  $('slider').value = state.frame;
  drawPsi();
}

function goTo(index) {
  const n = frames().length;
  if (n === 0) return;
  state.frame = Math.max(0, Math.min(n - 1, index));
  showWhere();
  requestFrame();
}

// Playback: the next frame is asked for only once the last one is shown, at most at the speed
// chosen; the measured rate is shown in the status line.
let playTimer = null, playStamps = [];
function play(on) {
  state.playing = on;
  $('play').textContent = on ? '❚❚' : '▶';
  clearTimeout(playTimer);
  if (on) tick();
}
function tick() {
  if (!state.playing) return;
  const interval = 1000 / Number($('speed').value);
  if (!state.inFlight) {
    if (state.frame >= frames().length - 1) {
      if (!state.info.growing) { play(false); return; }
    } else {
      goTo(state.frame + 1);
      const now = performance.now();
      playStamps.push(now);
      playStamps = playStamps.filter((t) => now - t < 2000);
      if (playStamps.length > 2)
        $('status').textContent = `${(1000 * (playStamps.length - 1) / (now - playStamps[0])).toFixed(1)} frames/s`;
    }
  }
  playTimer = setTimeout(tick, state.inFlight ? 5 : interval);
}

// The world point under a mouse event, with the panel it is in.
function worldAt(ev) {
  const l = state.layout;
  if (!l) return null;
  const img = $('frame').getBoundingClientRect();
  const scale = Math.min(img.width / l.width, img.height / l.height);
  const ox = img.left + (img.width - l.width * scale) / 2, oy = img.top + (img.height - l.height * scale) / 2;
  const px = (ev.clientX - ox) / scale, py = (ev.clientY - oy) / scale;
  for (const [x, y, w, h] of l.panels) {
    if (px < x || px > x + w || py < y || py > y + h) continue;
    const k = w / (2 * l.view.hw);
    return {x: l.view.cx + (px - x - w / 2) / k, y: l.view.cy - (py - y - h / 2) / k, k: k * scale};
  }
  return null;
}

function setupMouse() {
  const stage = $('stage');
  stage.addEventListener('wheel', (ev) => {
    ev.preventDefault();
    const at = worldAt(ev);
    if (!at) return;
    const v = state.view || Object.assign({}, state.info.view);
    const f = Math.exp(0.0015 * ev.deltaY);
    state.view = {cx: at.x - (at.x - v.cx) * f, cy: at.y - (at.y - v.cy) * f, hw: Math.max(0.05, v.hw * f)};
    requestFrame();
  }, {passive: false});
  let drag = null;
  stage.addEventListener('mousedown', (ev) => {
    const at = worldAt(ev);
    if (!at) return;
    drag = {x: ev.clientX, y: ev.clientY, k: at.k, v: Object.assign({}, state.view || state.info.view)};
    stage.classList.add('dragging');
  });
  window.addEventListener('mousemove', (ev) => {
    if (!drag) return;
    state.view = {cx: drag.v.cx - (ev.clientX - drag.x) / drag.k, cy: drag.v.cy + (ev.clientY - drag.y) / drag.k, hw: drag.v.hw};
    requestFrame();
  });
  window.addEventListener('mouseup', () => { drag = null; stage.classList.remove('dragging'); });
  stage.addEventListener('dblclick', resetView);
}

function resetView() { state.view = null; requestFrame(); }

// Ψ(n) of every shown run with its fit; a line marks the quake shown; a click goes there.
const plotColours = ['#2c5d9e', '#c0392b', '#2e8b57', '#8e44ad', '#d35400'];
function plotBox() {
  const c = $('psi');
  return {c, x0: 34, x1: c.width - 8, y0: c.height - 22, y1: 8};
}
function plotRange() {
  let qMax = 1, lo = 0, hi = 0.05;
  for (const r of state.series ? state.series.runs : []) {
    for (const [q, p] of r.rows) {
      qMax = Math.max(qMax, q);
      if (p !== null) { lo = Math.min(lo, p); hi = Math.max(hi, p); }
    }
  }
  return {qMax, lo, hi: hi + 0.05 * (hi - lo)};
}
function drawPsi() {
  const {c, x0, x1, y0, y1} = plotBox();
  const g = c.getContext('2d');
  g.clearRect(0, 0, c.width, c.height);
  if (!state.series) return;
  const {qMax, lo, hi} = plotRange();
  const X = (q) => x0 + (x1 - x0) * q / qMax, Y = (p) => y0 + (y1 - y0) * (p - lo) / (hi - lo);
  g.strokeStyle = '#999'; g.fillStyle = '#444'; g.font = '10px sans-serif';
  g.beginPath(); g.moveTo(x0, y1); g.lineTo(x0, y0); g.lineTo(x1, y0); g.stroke();
  g.fillText('Ψ', 4, y1 + 8);
  g.fillText(hi.toFixed(2), 4, y1 + 20); g.fillText(lo.toFixed(2), 4, y0);
  g.fillText('0', x0 - 3, y0 + 12); g.fillText(String(qMax), x1 - 20, y0 + 12);
  g.fillText('quake', (x0 + x1) / 2 - 12, y0 + 16);
  const fits = [];
  state.series.runs.forEach((r, k) => {
    if (state.runs.length && !state.runs.includes(k)) return;
    const colour = plotColours[k % plotColours.length];
    g.fillStyle = colour;
    for (const [q, p] of r.rows) if (p !== null) g.fillRect(X(q) - 1, Y(p) - 1, 2.5, 2.5);
    if (r.fit.ok && r.fit.curve) {
      g.strokeStyle = colour; g.lineWidth = 1.5; g.beginPath();
      r.fit.curve.forEach(([q, p], i) => (i ? g.lineTo(X(q), Y(p)) : g.moveTo(X(q), Y(p))));
      g.stroke(); g.lineWidth = 1;
      fits.push(`${r.label}: Ψ∞ = ${r.fit.psiInf.toFixed(3)}, τ = ${r.fit.tau.toFixed(1)} quakes`);
    } else if (r.rows.length) {
      fits.push(`${r.label}: no fit (${r.fit.status || 'too few quakes'})`);
    }
  });
  $('fit').textContent = fits.join(' · ');
  const f = frames()[state.frame];
  if (f) {
    g.strokeStyle = '#e67e22'; g.lineWidth = 2;
    g.beginPath(); g.moveTo(X(f[0]), y1); g.lineTo(X(f[0]), y0); g.stroke(); g.lineWidth = 1;
  }
}
function setupPlot() {
  $('psi').addEventListener('click', (ev) => {
    const {c, x0, x1} = plotBox();
    const r = c.getBoundingClientRect();
    const x = (ev.clientX - r.left) * c.width / r.width;
    const quake = Math.round((x - x0) / (x1 - x0) * plotRange().qMax);
    // The period end of that quake, else the nearest frame.
    let best = 0;
    frames().forEach((f, i) => {
      const d = Math.abs(f[0] - quake) + (f[2] ? 0 : 0.5);
      const b = Math.abs(frames()[best][0] - quake) + (frames()[best][2] ? 0 : 0.5);
      if (d < b) best = i;
    });
    goTo(best);
  });
}

let movieRangeEdited = false;
async function loadInfo() {
  const res = await api('/api/info');
  if (!res.ok) { message(await errorText(res)); return false; }
  const info = await res.json();
  const first = !state.info;
  state.info = info;
  if (first) {
    state.runs = info.runs.map((_, k) => k);
    const cmap = $('cmap');
    for (const name of info.colormaps) cmap.add(new Option(name, name, name === 'redblue', name === 'redblue'));
    const box = $('runs');
    info.runs.forEach((r, k) => {
      const l = document.createElement('label');
      l.innerHTML = `<input type="checkbox" checked data-run="${k}"> ${r.label} <span class="small">${r.scene} · ${r.backend}</span>`;
      box.appendChild(l);
    });
    $('runs-section').hidden = info.runs.length < 2;
    for (const id of ['mov-from', 'mov-to']) $(id).addEventListener('input', () => { movieRangeEdited = true; });
  }
  // The shell may switch the backend: the title follows.
  $('runs-title').textContent = info.runs.map((r) => `${r.label} (${r.backend}, ${r.grains} grains)`).join(' | ');
  // The movie range covers every frame until the user edits it (a growing world keeps adding).
  const f = frames();
  if (f.length && !movieRangeEdited) { $('mov-from').value = f[0][0]; $('mov-to').value = f[f.length - 1][0]; }
  $('slider').max = Math.max(0, frames().length - 1);
  $('live').hidden = !info.live;
  $('follow-row').hidden = !info.growing;
  if (info.live) {
    $('live-state').textContent = `${info.live.state} at quake ${info.live.quake} of ${info.live.target}` +
      (info.live.pending ? ` · ${info.live.pending} request(s) being applied` : '') +
      (info.live.message ? ` · ${info.live.message}` : '') +
      (info.live.changes.length ? ` · changes: ${info.live.changes.join('; ')}` : '');
  }
  return true;
}

async function loadSeries() {
  const res = await api('/api/series');
  if (res.ok) state.series = await res.json();
  drawPsi();
}

// A live world: new period ends appear in the frame list; following them keeps the newest shown.
async function poll() {
  const before = frames().length;
  if (await loadInfo()) {
    const n = frames().length;
    if (n !== before) {
      await loadSeries();
      if ($('follow').checked || before === 0) goTo(n - 1); else showWhere();
    }
  }
  setTimeout(poll, 700);
}

async function live(verb, body) {
  const q = body ? '?' + new URLSearchParams(body) : '';
  const res = await api('/api/live/' + verb + q, {method: 'POST'});
  if (!res.ok) message(await errorText(res));
  await loadInfo();
}

async function save(path, extra, what) {
  $('downloads').textContent = `${what}…`;
  const res = await api(path + '?' + frameParams(extra), {method: 'POST'});
  if (!res.ok) { $('downloads').textContent = `${what} failed: ${await errorText(res)}`; return; }
  const out = await res.json();
  $('downloads').innerHTML = '';
  const a = document.createElement('a');
  a.href = out.url; a.download = out.file; a.textContent = `download ${out.file}`;
  $('downloads').appendChild(a);
  const note = document.createElement('span');
  note.textContent = `written on the server: ${out.path}`;
  $('downloads').appendChild(note);
}

// Each mode's colormap until the user picks one: the paper's diverging red-blue for size,
// population and spin (signed), a sequential ramp for speed and displacement (magnitudes).
const modeColormap = {size: 'redblue', population: 'redblue', spin: 'redblue',
                      speed: 'cubehelix', displacement: 'cubehelix'};
let colormapChosen = false;

function setup() {
  $('cmap').addEventListener('change', () => { colormapChosen = true; });
  $('color').addEventListener('change', () => {
    const wanted = modeColormap[$('color').value];
    if (!colormapChosen && state.info.colormaps.includes(wanted)) $('cmap').value = wanted;
  });
  for (const id of ['color', 'cmap', 'marks', 'chains', 'overlays', 'bar', 'since', 'lossless'])
    $(id).addEventListener('change', () => {
      $('since-row').hidden = $('color').value !== 'displacement';
      requestFrame();
    });
  $('runs').addEventListener('change', () => {
    const now = frames()[state.frame];
    state.runs = [...document.querySelectorAll('#runs input:checked')].map((e) => Number(e.dataset.run));
    if (!state.runs.length) state.runs = [0];
    // The lead run may have changed: stay at the same instant.
    const f = frames();
    $('slider').max = Math.max(0, f.length - 1);
    let best = 0;
    if (now) f.forEach((g, i) => { if (Math.abs(g[1] - now[1]) < Math.abs(f[best][1] - now[1])) best = i; });
    goTo(best);
  });
  $('slider').addEventListener('input', () => goTo(Number($('slider').value)));
  $('first').onclick = () => goTo(0);
  $('prev').onclick = () => goTo(state.frame - 1);
  $('next').onclick = () => goTo(state.frame + 1);
  $('last').onclick = () => goTo(frames().length - 1);
  $('play').onclick = () => play(!state.playing);
  $('reset').onclick = resetView;
  $('live-run').onclick = () => live('run');
  $('live-pause').onclick = () => live('pause');
  $('live-step').onclick = () => live('step');
  $('live-checkpoint').onclick = () => live('checkpoint');
  $('live-set').onclick = () => {
    const text = $('live-assign').value, at = text.indexOf('=');
    if (at < 1) { message('set: type key=value, e.g. contact.mu=0.5'); return; }
    live('set', {key: text.slice(0, at).trim(), value: text.slice(at + 1).trim()});
  };
  $('save-picture').onclick = () => save('/api/picture', {w: $('pic-w').value, h: $('pic-h').value}, 'saving the picture');
  $('record-movie').onclick = () => save('/api/movie', {from: $('mov-from').value, to: $('mov-to').value,
    w: $('mov-w').value, h: $('mov-h').value}, 'recording the movie');
  document.addEventListener('keydown', (ev) => {
    if (ev.target.tagName === 'INPUT' && ev.target.type !== 'range') return;
    if (ev.key === 'ArrowRight') goTo(state.frame + 1);
    else if (ev.key === 'ArrowLeft') goTo(state.frame - 1);
    else if (ev.key === ' ') { play(!state.playing); ev.preventDefault(); }
  });
  new ResizeObserver(() => requestFrame()).observe($('stage'));
  setupMouse();
  setupPlot();
}

(async function main() {
  setup();
  if (!(await loadInfo())) return;
  await loadSeries();
  if (state.info.growing) {
    // A world being stepped: show the newest frame there is, then follow.
    if (frames().length) goTo(frames().length - 1); else showWhere();
    poll();
    return;
  }
  goTo(0);
})();
