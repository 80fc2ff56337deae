// The live view: reads /api/scene, /api/assemblies, /api/person and /api/table once, then
// follows /api/events (Server-Sent Events). Everything shown comes from the server; a reload
// starts again from the same views. No framework, nothing fetched from elsewhere.
'use strict';

const werkbank = {
  messages: 0,           // SSE messages received
  updatesPerSecond: 0,   // of the last second
  scene: null,
  person: null,
  table: null,
  lastReply: null,       // the last POST /api/dialog answer (JSON)
  live: false,           // the event stream is open
  errors: [],
};
window.werkbank = werkbank;

const SVG = 'http://www.w3.org/2000/svg';
const $ = (id) => document.getElementById(id);

function svgElement(name, attributes, text) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

const colours = { red: '#d62728', yellow: '#f2c500', blue: '#1f5fbf', green: '#2ca02c',
                  orange: '#ff7f0e', wood: '#c8a165', ivory: '#f3ecd2', purple: '#7b3fa0' };
function colourOf(label) {
  const word = (label || '').replace(/^[\[(]+/, '').split('-')[0];
  return colours[word] || '#999';
}

// What a hand holds, from the scene's hands object.
function holding(content) {
  if (!content) return 'empty';
  if (content.unknown) return content.id + ': something unknown';
  const what = content.part || content.assembly || '?';
  const kind = content.kind ? ' (' + content.kind + ')' : '';
  return content.id + ': ' + what + kind;
}

function renderHands(hands) {
  for (const side of ['left', 'right']) {
    const text = holding(hands ? hands[side] : null);
    const box = $('hand-' + side);
    if (box.textContent !== text) box.textContent = text;
  }
}

function describeAction(a) {
  let s = 't=' + Number(a.t).toFixed(1) + '  ' + a.event;
  if (a.hand) s += ' (' + a.hand + ')';
  if (a.part || a.assembly) s += ' ' + (a.part || a.assembly);
  if (a.object) s += ' + ' + a.object;
  if (a.result) s += ' → ' + a.result;
  return s;
}

let actionsRound = null;
function renderActions(history, round) {
  const list = $('actions');
  if (round !== actionsRound || list.childElementCount > history.length) list.textContent = '';
  actionsRound = round;
  for (let i = list.childElementCount; i < history.length; ++i) {
    const a = history[i];
    const li = document.createElement('li');
    li.textContent = describeAction(a);
    if (a.reason) li.title = a.reason;
    if (a.event === 'error') li.className = 'error';
    list.appendChild(li);
  }
  list.scrollTop = list.scrollHeight;
}

function renderTableList(table) {
  const list = $('table-list');
  list.textContent = '';
  for (const item of table) {
    const li = document.createElement('li');
    li.textContent = item.id + ': ' + (item.part || item.assembly);
    list.appendChild(li);
  }
  if (!table.length) list.innerHTML = '<li class="empty">nothing</li>';
}

// The action event of a line the Workbench's dialog saw ('{"event":"pick",…}'), else null.
function eventLine(text) {
  if (!text.startsWith('{')) return null;
  try {
    const e = JSON.parse(text);
    return e && typeof e.event === 'string' ? e : null;
  } catch (err) {
    return null;
  }
}

// The conversation: the turns of the round being shown, each with its session time. The turns
// of earlier rounds (another scene) are only counted, so an old answer never reads as one
// about the hands shown now; /api/scene keeps them all.
function renderTranscript(turns) {
  const list = $('transcript');
  list.textContent = '';
  const current = werkbank.scene ? werkbank.scene.round : null;
  const earlier = turns.filter((turn) => current !== null && turn.round !== current);
  if (earlier.length) {
    const note = document.createElement('li');
    note.className = 'earlier';
    note.textContent = earlier.length + (earlier.length === 1 ? ' turn' : ' turns') +
                       ' in earlier rounds (another scene)';
    list.appendChild(note);
  }
  for (const turn of turns) {
    if (earlier.includes(turn)) continue;
    // A turn is an utterance, or an observed action (its event line) the guide answered.
    const action = eventLine(turn.text);
    const you = document.createElement('li');
    you.className = action ? 'seen' : 'you';
    you.textContent = action ? '· seen: ' + describeAction(action)
                             : '› ' + turn.text + '  (t=' + Number(turn.t).toFixed(1) + ' s)';
    const answer = document.createElement('li');
    answer.className = 'werkbank';
    answer.textContent = turn.reply;
    list.append(you, answer);
  }
  list.scrollTop = list.scrollHeight;
}

// Table coordinates (mm, x right, y away from the person) onto the table view; the extent
// grows with what has been seen so the picture does not jump.
const extent = { x0: 0, y0: 0, x1: 400, y1: 300, seen: false };
function grow(x, y) {
  if (!extent.seen) Object.assign(extent, { x0: x - 60, y0: y - 60, x1: x + 60, y1: y + 60, seen: true });
  extent.x0 = Math.min(extent.x0, x - 40); extent.x1 = Math.max(extent.x1, x + 40);
  extent.y0 = Math.min(extent.y0, y - 40); extent.y1 = Math.max(extent.y1, y + 40);
}

// With --sim the table as the simulated table camera draws the scene's contents: the image
// under the parts' boxes and labels, and the recognition results as dashed rings.
let tableFrame = null;
function renderTableCamera(table) {
  const image = table && table.image;
  $('table-camera').hidden = !image;
  $('table-camera-note').hidden = !image;
  $('table-view').style.display = image ? 'none' : '';
  $('table-note').hidden = !!image;
  if (!image) return false;
  if (image.frame !== tableFrame) {
    tableFrame = image.frame;
    $('table-frame').src = '/api/table.jpg?frame=' + image.frame;
  }
  const overlay = $('table-overlay');
  overlay.setAttribute('viewBox', '0 0 ' + image.width + ' ' + image.height);
  overlay.textContent = '';
  for (const o of table.objects)
    overlay.appendChild(svgElement('circle', { cx: o.u, cy: o.v, r: 14, fill: 'none',
      stroke: '#fff', 'stroke-width': 2, 'stroke-dasharray': '4,3' }));
  for (const p of image.parts) {
    const [x, y, w, h] = p.box;
    const g = svgElement('g', { class: 'table-part' });
    g.appendChild(svgElement('title', {}, p.id + ': ' + p.label));
    g.appendChild(svgElement('rect', { x: x - 2, y: y - 2, width: w + 4, height: h + 4, fill: 'none',
      stroke: '#0f0', 'stroke-width': 2 }));
    g.appendChild(svgElement('text', { x: x, y: y - 5, 'font-size': 16, fill: '#fff',
      stroke: '#000', 'stroke-width': 0.5 }, p.id + ' ' + p.label));
    overlay.appendChild(g);
  }
  return true;
}

function renderTableView() {
  if (renderTableCamera(werkbank.table)) return;
  const view = $('table-view');
  const items = werkbank.scene ? werkbank.scene.scene.table : [];
  const seen = werkbank.table ? werkbank.table.objects : [];
  for (const o of items) grow(o.x, o.y);
  for (const o of seen) grow(o.x, o.y);
  const w = extent.x1 - extent.x0, h = extent.y1 - extent.y0;
  const s = Math.min(400 / w, 300 / h);
  // y away from the person: far at the top of the picture.
  const px = (x) => (x - extent.x0) * s, py = (y) => 300 - (y - extent.y0) * s;
  view.textContent = '';
  for (const o of seen)
    view.appendChild(svgElement('circle', { cx: px(o.x), cy: py(o.y), r: 9, fill: 'none',
      stroke: colourOf(o.label), 'stroke-width': 1.5, 'stroke-dasharray': '2,2' }));
  for (const o of items) {
    const label = o.part || o.assembly;
    const g = svgElement('g', { class: 'table-item' });
    g.appendChild(svgElement('title', {}, o.id + ': ' + label));
    g.appendChild(svgElement('circle', { cx: px(o.x), cy: py(o.y), r: o.assembly ? 9 : 6,
      fill: colourOf(label), stroke: '#333' }));
    g.appendChild(svgElement('text', { x: px(o.x) + 9, y: py(o.y) + 4, 'font-size': 10 }, o.id));
    view.appendChild(g);
  }
}

let assemblyKey = null;
async function refreshAssemblies(scene) {
  const key = JSON.stringify([scene.scene.table.filter((o) => o.assembly).map((o) => o.id + o.assembly),
                              scene.scene.hands, scene.stored.length]);
  if (key === assemblyKey) return;
  assemblyKey = key;
  const answer = await getJson('/api/assemblies');
  if (!answer) return;
  const box = $('assemblies');
  box.textContent = '';
  for (const a of answer.assemblies) {
    const card = document.createElement('div');
    card.className = 'assembly-card';
    const title = document.createElement('div');
    title.textContent = a.id + ' (' + a.where + ', ' + (a.complete ? 'complete' : 'partial') + ')';
    const picture = document.createElement('div');
    picture.innerHTML = a.svg;  // made by the server (web/assembly_svg.hpp), text escaped
    const svg = picture.querySelector('svg');
    if (svg) for (const side of ['width', 'height'])
      svg.setAttribute(side, 1.6 * Number(svg.getAttribute(side)));
    const notation = document.createElement('div');
    notation.className = 'notation';
    notation.textContent = a.liaison.join('\n');
    notation.title = a.notation;
    card.append(title, picture, notation);
    box.appendChild(card);
  }
  if (!answer.assemblies.length) box.innerHTML = '<p class="empty">none yet</p>';
}

// Guided building: the plan, the steps done ticked, the step due marked, the last mistake.
function renderGuide(guide) {
  const name = $('guide-name'), list = $('guide-steps');
  list.textContent = '';
  $('guide-panel').classList.toggle('guiding', !!guide);
  if (!guide) {
    name.textContent = 'no plan is being guided';
    return;
  }
  name.textContent = 'Building the ' + guide.name + ': step ' + (guide.current + 1) + ' of ' +
                     guide.steps.length + (guide.mistake ? ' · last action: ' + guide.mistake : '');
  guide.steps.forEach((step, i) => {
    const li = document.createElement('li');
    li.className = i < guide.current ? 'done' : i === guide.current ? 'current' : 'todo';
    li.textContent = (i < guide.current ? '✓ ' : i === guide.current ? '▶ ' : '') + step.said;
    li.title = step.step + (step.argument ? ' ' + step.argument : '');
    list.appendChild(li);
  });
  const current = list.querySelector('.current');
  // Scroll the list only (not the page) to keep the step due in sight.
  if (current) list.scrollTop = Math.max(0, current.offsetTop - list.offsetTop - 40);
}

function renderScene(scene) {
  werkbank.scene = scene;
  renderHands(scene.scene.hands);
  renderTableList(scene.scene.table);
  renderActions(scene.scene.history, scene.round);
  renderTranscript(scene.transcript);
  renderGuide(scene.guide);
  renderTableView();
  refreshAssemblies(scene);
}

// The person camera: the frame (JPEG) under an SVG of the regions and the hand tracks.
let frameLoading = false, frameWanted = null;
function loadFrame(n) {
  if (frameLoading) { frameWanted = n; return; }
  frameLoading = true;
  $('person-frame').src = '/api/person.jpg?frame=' + n;
}

function renderPerson(person) {
  werkbank.person = person;
  const overlay = $('person-overlay');
  overlay.setAttribute('viewBox', '0 0 ' + person.width + ' ' + person.height);
  overlay.textContent = '';
  for (const r of person.regions) {
    const [x, y, w, h] = r.bbox;
    const colour = r.face ? '#ff0' : '#0f0';
    if (r.polygon && r.polygon.length > 2)
      overlay.appendChild(svgElement('polygon', { points: r.polygon.map((p) => p.join(',')).join(' '),
        fill: 'none', stroke: colour, 'stroke-width': 0.6 }));
    overlay.appendChild(svgElement('rect', { x, y, width: w, height: h, fill: 'none', stroke: colour,
      'stroke-width': 0.5, 'stroke-dasharray': r.face ? '2,1' : 'none' }));
  }
  const trackColour = { left: '#1f77ff', right: '#ff7f0e' };
  // The action models' context areas around each hand (server: web/context_areas.hpp; the
  // angles are absolute image angles already).
  for (const a of person.context_areas || []) {
    const attributes = { class: 'context-area ' + a.importance, fill: trackColour[a.hand],
      'fill-opacity': a.importance === 'necessary' ? 0.18 : 0.08, stroke: trackColour[a.hand],
      'stroke-width': 0.5, 'stroke-dasharray': a.importance === 'necessary' ? 'none' : '2,1' };
    let shape;
    if (a.to - a.from >= 360) {
      shape = svgElement('circle', Object.assign({ cx: a.x, cy: a.y, r: a.radius }, attributes));
    } else {
      const at = (deg) => [a.x + a.radius * Math.cos(deg * Math.PI / 180),
                           a.y + a.radius * Math.sin(deg * Math.PI / 180)];
      const [x0, y0] = at(a.from), [x1, y1] = at(a.to);
      const large = a.to - a.from > 180 ? 1 : 0;
      shape = svgElement('path', Object.assign({ d: 'M' + a.x + ',' + a.y + ' L' + x0 + ',' + y0 +
        ' A' + a.radius + ',' + a.radius + ' 0 ' + large + ' 1 ' + x1 + ',' + y1 + ' Z' }, attributes));
    }
    shape.appendChild(svgElement('title', {}, a.hand + ' hand: ' + a.model + ', ' + a.importance +
                                              ' context (' + a.type + ')'));
    overlay.appendChild(shape);
  }
  for (const side of ['left', 'right']) {
    const track = person.tracks[side];
    if (track.length > 1)
      overlay.appendChild(svgElement('polyline', { points: track.map((p) => p.join(',')).join(' '),
        fill: 'none', stroke: trackColour[side], 'stroke-width': 1 }));
  }
  for (const h of person.hands) {
    overlay.appendChild(svgElement('circle', { cx: h.x, cy: h.y, r: 3, fill: trackColour[h.hand] }));
    overlay.appendChild(svgElement('text', { x: h.x + 4, y: h.y - 4, 'font-size': 8,
      fill: trackColour[h.hand] }, h.hand === 'left' ? 'L' : 'R'));
  }
  loadFrame(person.frame);
}

function status(text) { $('status').textContent = text; }

async function getJson(path) {
  try {
    const r = await fetch(path, { cache: 'no-store' });
    if (!r.ok) return null;
    return await r.json();
  } catch (e) {
    return null;
  }
}

async function say(text) {
  $('reply').textContent = '…';
  try {
    const r = await fetch('/api/dialog', { method: 'POST', headers: { 'Content-Type': 'application/json' },
                                           body: JSON.stringify({ text }) });
    const answer = await r.json();
    werkbank.lastReply = answer;
    $('reply').textContent = r.ok ? answer.reply + '  (t=' + Number(answer.t).toFixed(1) + ' s)'
                                  : 'error: ' + answer.error;
  } catch (e) {
    $('reply').textContent = 'error: ' + e;
  }
}

function connect() {
  const events = new EventSource('/api/events');
  let count = 0;
  const on = (type, render) => events.addEventListener(type, (e) => {
    ++werkbank.messages; ++count;
    render(JSON.parse(e.data));
    showStatus();
  });
  on('scene', renderScene);
  on('person', renderPerson);
  on('table', (table) => { werkbank.table = table; renderTableView(); });
  on('event', () => {});
  on('reset', () => {
    extent.seen = false;
    assemblyKey = null;
    werkbank.person = werkbank.table = null;
    tableFrame = null;
    $('actions').textContent = '';
    // The last answer was about the previous round's scene.
    $('reply').textContent = '';
  });
  events.onopen = () => { werkbank.live = true; showStatus(); };
  events.onerror = () => { werkbank.live = false; showStatus(); };
  setInterval(() => {
    werkbank.updatesPerSecond = count;
    count = 0;
    showStatus();
  }, 1000);
}

// The status line: the session's time is the latest of the views (the scene changes only on
// events), shown with every message so it never lags behind the panels.
function showStatus() {
  const s = werkbank.scene;
  const t = Math.max(s ? s.t : 0, werkbank.person ? werkbank.person.t : 0,
                     werkbank.table ? werkbank.table.t : 0);
  status((werkbank.live ? 'live' : 'reconnecting…') +
         (s ? (s.bench ? ' · bench ' + s.bench : '') + ' · round ' + s.round +
              ' · t=' + t.toFixed(1) + ' s' +
              (s.done ? ' · session over' : '') : '') +
         ' · ' + werkbank.updatesPerSecond + ' updates/s');
}

window.addEventListener('error', (e) => werkbank.errors.push(String(e.message)));

// `werkbank serve --camera browser`: the person camera is this browser's webcam. The page
// shows it and posts its frames (JPEG, scaled down to the server's width) at the server's
// rate to /api/camera; the person camera panel shows what the chain found in them.
async function startCamera(camera) {
  $('webcam-panel').hidden = false;
  werkbank.camera = { sent: 0, refused: 0, width: 0, height: 0 };
  const video = $('webcam');
  try {
    // The camera's own format (no cropping to the default 4:3 640x480); scaled down below.
    video.srcObject = await navigator.mediaDevices.getUserMedia(
      { video: { resizeMode: 'none' }, audio: false });
    await video.play();
  } catch (e) {
    $('webcam-note').textContent = 'The webcam could not be opened: ' + e;
    werkbank.errors.push('camera: ' + e);
    return;
  }
  const canvas = document.createElement('canvas');
  const send = async () => {
    const started = performance.now();
    if (video.videoWidth > 0) {
      const w = Math.min(camera.width, video.videoWidth);
      canvas.width = w;
      canvas.height = Math.round(video.videoHeight * w / video.videoWidth);
      canvas.getContext('2d').drawImage(video, 0, 0, canvas.width, canvas.height);
      const jpeg = await new Promise((resolve) => canvas.toBlob(resolve, 'image/jpeg', 0.9));
      try {
        const r = await fetch('/api/camera', { method: 'POST', body: jpeg,
                                               headers: { 'Content-Type': 'image/jpeg' } });
        if (r.ok) ++werkbank.camera.sent; else ++werkbank.camera.refused;
      } catch (e) {
        ++werkbank.camera.refused;
      }
      werkbank.camera.width = canvas.width;
      werkbank.camera.height = canvas.height;
    }
    setTimeout(send, Math.max(0, 1000 / camera.fps - (performance.now() - started)));
  };
  send();
}

async function start() {
  $('person-frame').addEventListener('load', () => {
    frameLoading = false;
    if (frameWanted !== null) { const n = frameWanted; frameWanted = null; loadFrame(n); }
  });
  $('person-frame').addEventListener('error', () => { frameLoading = false; });
  $('say-form').addEventListener('submit', (e) => {
    e.preventDefault();
    const text = $('say').value.trim();
    if (text) say(text);
  });
  const health = await getJson('/api/health');
  if (health && health.camera) startCamera(health.camera);
  const scene = await getJson('/api/scene');
  if (scene) renderScene(scene);
  // With the browser's camera the person view comes with its frames, and there is no table
  // camera: asking before them would be a 404.
  if (!(health && health.camera)) {
    const person = await getJson('/api/person');
    if (person) renderPerson(person);
    const table = await getJson('/api/table');
    if (table) { werkbank.table = table; renderTableView(); }
  }
  connect();
}

start();
