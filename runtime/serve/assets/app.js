// The workbench page: a dialog with the robot, the grammar browser and the corpus tab, all
// through the JSON API of `ecg serve` (docs/serve.md). No library, no network beyond it.
import { semspecSvg } from '/graph.js';

const $ = (sel) => document.querySelector(sel);
const state = { lang: null, session: null, grammar: null, generations: {}, selected: null,
                corpusShown: null };

async function api(method, path, body) {
  const options = { method, headers: {} };
  if (body !== undefined) {
    options.headers['Content-Type'] = 'application/json';
    options.body = JSON.stringify(body);
  }
  const res = await fetch(path, options);
  const type = res.headers.get('Content-Type') || '';
  const data = type.includes('json') ? await res.json() : await res.text();
  if (!res.ok) throw new Error(data.error || `${res.status}`);
  return data;
}

function text(tag, content, cls) {
  const e = document.createElement(tag);
  if (content !== undefined) e.textContent = content;
  if (cls) e.className = cls;
  return e;
}

// ---- tabs and status -----------------------------------------------------------------

function showTab(name) {
  for (const b of document.querySelectorAll('nav .tab')) b.classList.toggle('active', b.dataset.tab === name);
  for (const p of document.querySelectorAll('.panel')) p.classList.toggle('active', p.id === `tab-${name}`);
}

function showStatus(grammars) {
  const g = grammars.find((x) => x.lang === state.lang);
  if (!g) return;
  const s = $('#status');
  s.replaceChildren();
  s.appendChild(text('span', `${g.lang}: table ${g.generation}; ${g.build.message}`));
  if (g.build.serving_last_good) {
    s.appendChild(text('span', ` The grammar has ${g.build.errors} error(s): the last good table stays in service.`, 'bad'));
  } else if (g.build.warnings) {
    s.appendChild(text('span', ` (${g.build.warnings} warning(s))`));
  }
  s.dataset.generation = g.generation;
  s.dataset.buildOk = g.build.ok;
}

async function poll() {
  try {
    const st = await api('GET', '/api/status');
    showStatus(st.grammars);
    const g = st.grammars.find((x) => x.lang === state.lang);
    if (g) {
      const before = state.generations[g.lang];
      state.generations[g.lang] = g.generation;
      if (before !== undefined && before !== g.generation) await loadGrammar();
      else if (before !== undefined && state.grammar && state.grammar.build.message !== g.build.message) await loadGrammar();
      showCorpusProgress(g.corpus);
      if (g.corpus.state === 'done' && state.corpusShown !== `${g.corpus.generation}:${g.corpus.seconds}`) {
        state.corpusShown = `${g.corpus.generation}:${g.corpus.seconds}`;
        await loadCorpus();
      }
    }
  } catch (e) {
    $('#status').textContent = `the server does not answer: ${e.message}`;
  }
  setTimeout(poll, 700);
}

// ---- dialog --------------------------------------------------------------------------

async function newSession() {
  const s = await api('POST', '/api/sessions', { lang: state.lang });
  state.session = s.id;
  $('#transcript').replaceChildren();
  $('#turn-view').hidden = true;
  await showScene();
}

async function showScene(svg) {
  $('#scene').innerHTML = svg || await api('GET', `/api/sessions/${state.session}/scene`);
}

async function say(utterance) {
  const user = text('li', utterance, 'user');
  $('#transcript').appendChild(user);
  const record = await api('POST', `/api/sessions/${state.session}/say`, { utterance });
  const reply = text('li', record.reply, `robot ${record.status}`);
  reply.dataset.turn = record.turn;
  reply.dataset.status = record.status;
  const open = () => openTurn(record.turn, reply);
  reply.addEventListener('click', open);
  user.addEventListener('click', open);
  $('#transcript').appendChild(reply);
  reply.scrollIntoView({ block: 'nearest' });
  await openTurn(record.turn, reply);
}

function treeList(node) {
  const li = document.createElement('li');
  const name = text('span', node.cxn, 'node');
  name.dataset.cxn = node.cxn;
  name.title = 'open the construction in the grammar browser';
  name.addEventListener('click', () => openDefinition(node.cxn));
  li.appendChild(name);
  if (node.role) li.prepend(text('span', `${node.role}: `));
  li.appendChild(text('span', ` “${node.words}”`, 'words'));
  if (node.children) {
    const ul = document.createElement('ul');
    for (const c of node.children) ul.appendChild(treeList(c));
    li.appendChild(ul);
  }
  return li;
}

async function openTurn(n, item) {
  for (const li of document.querySelectorAll('#transcript li.selected')) li.classList.remove('selected');
  item?.classList.add('selected');
  const t = await api('GET', `/api/sessions/${state.session}/turns/${n}`);
  await showScene(t.scene);
  $('#turn-view').hidden = false;
  $('#turn-title').textContent = `Turn ${n}: ${t.record.input}`;
  const tree = $('#tree');
  tree.replaceChildren();
  const roots = t.analysis.tree ? [t.analysis.tree] : (t.analysis.roots || []);
  const ul = document.createElement('ul');
  for (const r of roots) ul.appendChild(treeList(r));
  tree.appendChild(roots.length ? ul : text('p', t.analysis.error || 'no analysis'));
  const graph = semspecSvg(t.analysis.semspec);
  $('#semspec').replaceChildren(graph || text('p', 'no SemSpec'));
  $('#ntuple').textContent = JSON.stringify(t.record.ntuple, null, 2);
}

// ---- grammar browser -------------------------------------------------------------------

async function loadGrammar() {
  state.grammar = await api('GET', `/api/grammar?lang=${state.lang}`);
  renderGrammarList();
  if (state.selected) await openDefinition(state.selected, false);
}

function allEntries() {
  const g = state.grammar;
  if (!g) return [];
  return [['construction', g.constructions], ['schema', g.schemas], ['type', g.ontology]]
    .flatMap(([what, list]) => list.map((e) => ({ ...e, what })));
}

function renderGrammarList() {
  const q = $('#grammar-search').value.trim().toLowerCase();
  const list = $('#grammar-list');
  list.replaceChildren();
  let last = null;
  for (const e of allEntries()) {
    if (q && !e.name.toLowerCase().includes(q)) continue;
    if (e.what !== last) list.appendChild(text('h3', `${e.what === 'type' ? 'ontology' : e.what + 's'}`));
    last = e.what;
    const d = text('div', e.name, 'entry');
    d.dataset.name = e.name;
    if (e.kind) d.appendChild(text('span', e.kind, 'kind'));
    d.addEventListener('click', () => openDefinition(e.name));
    list.appendChild(d);
  }
}

async function openDefinition(name, switchTab = true) {
  if (switchTab) showTab('grammar');
  state.selected = name;
  if (!state.grammar) await loadGrammar();
  const e = allEntries().find((x) => x.name === name);
  const def = $('#definition');
  def.replaceChildren();
  for (const s of document.querySelectorAll('#grammar-list .entry')) s.classList.toggle('selected', s.dataset.name === name);
  if (!e) {
    def.appendChild(text('p', `${name} is not in the grammar now.`));
    return;
  }
  def.appendChild(text('h2', `${e.what} ${e.name}`));
  def.dataset.name = e.name;
  const links = (label, names) => {
    if (!names.length) return;
    const p = text('p', `${label}: `);
    for (const n of names) {
      const a = text('span', n, 'link');
      a.addEventListener('click', () => openDefinition(n));
      p.appendChild(a);
    }
    def.appendChild(p);
  };
  links('parents', e.parents);
  links('children', allEntries().filter((x) => x.what === e.what && x.parents.includes(e.name)).map((x) => x.name));
  if (!e.location) {
    def.appendChild(text('p', 'no source location found'));
    $('#source').replaceChildren();
    return;
  }
  def.appendChild(text('p', `${e.location.file}:${e.location.line}:${e.location.column}`, 'location'));
  const src = await api('GET', `/api/grammar/source?lang=${state.lang}&file=${encodeURIComponent(e.location.file)}`);
  const diagLines = new Set(src.diagnostics.map((d) => d.line));
  const diags = $('#file-diagnostics');
  diags.replaceChildren();
  for (const d of src.diagnostics) {
    diags.appendChild(text('li', `${d.line}:${d.column}: ${d.severity}: ${d.message} [${d.check}]`, `diag-${d.severity}`));
  }
  const pre = $('#source');
  pre.replaceChildren();
  src.text.split('\n').forEach((line, i) => {
    const row = text('span', undefined, 'line');
    if (i + 1 === e.location.line) row.classList.add('here');
    if (diagLines.has(i + 1)) row.classList.add('diag');
    row.appendChild(text('span', String(i + 1), 'no'));
    row.appendChild(document.createTextNode(`${line}\n`));
    pre.appendChild(row);
  });
  pre.querySelector('.here')?.scrollIntoView({ block: 'center' });
}

// ---- corpus ----------------------------------------------------------------------------

function showCorpusProgress(c) {
  const p = $('#corpus-progress');
  p.replaceChildren();
  if (c.state === 'idle' && !c.corpus) { p.textContent = 'no corpus is served for this grammar'; return; }
  const bar = document.createElement('progress');
  bar.max = c.total || 1;
  bar.value = c.done;
  p.appendChild(bar);
  p.appendChild(text('span', ` ${c.state}: ${c.done} / ${c.total} items` +
    (c.state !== 'idle' ? `, ${c.passed} held, ${c.failed} failed` : '') +
    (c.reason ? ` (${c.reason}, table ${c.generation})` : '') + (c.error ? `: ${c.error}` : '')));
  p.dataset.state = c.state;
}

async function loadCorpus() {
  const c = await api('GET', `/api/corpus?lang=${state.lang}`);
  const body = $('#corpus-items tbody');
  body.replaceChildren();
  const order = { fail: 0, xpass: 1, pass: 2, xfail: 3, skip: 4 };
  for (const item of [...c.items].sort((a, b) => order[a.verdict] - order[b.verdict])) {
    const tr = document.createElement('tr');
    tr.className = item.verdict;
    tr.appendChild(text('td', item.verdict));
    tr.appendChild(text('td', `${item.file.split('/').pop()}:${item.line} ${item.name}`));
    tr.appendChild(text('td', item.input));
    tr.appendChild(text('td', item.why, 'why'));
    body.appendChild(tr);
  }
  const ch = $('#corpus-changes');
  ch.replaceChildren();
  if (c.changes) {
    ch.appendChild(text('h3', 'Against the run before'));
    for (const [what, list] of Object.entries(c.changes)) {
      if (!list.length) continue;
      const p = text('p', `${what.replace('_', ' ')}: `, `change-${what}`);
      p.appendChild(text('span', list.map((x) => `${x.name} (${x.detail})`).join('; ')));
      ch.appendChild(p);
    }
    if (!ch.querySelector('p')) ch.appendChild(text('p', 'nothing changed', 'change-none'));
  }
}

async function runCorpus() {
  try {
    const c = await api('POST', '/api/corpus', { lang: state.lang });
    showCorpusProgress(c);
  } catch (e) {
    $('#corpus-progress').textContent = e.message;
  }
}

async function showCoverage() {
  const box = $('#coverage');
  box.replaceChildren(text('p', 'measuring...'));
  const c = await api('GET', `/api/coverage?lang=${state.lang}`);
  box.replaceChildren(text('h3', `Coverage: ${c.complete} of ${c.sentences} sentences analysed completely`));
  for (const kind of ['constructions', 'schemas', 'tokens']) {
    const u = c[kind];
    box.appendChild(text('p', `${kind}: ${u.used} of ${u.total} used; dead:`));
    const d = text('div', undefined, 'dead');
    for (const x of u.dead) d.appendChild(text('div', x.name));
    box.appendChild(d);
  }
}

// ---- start -------------------------------------------------------------------------------

async function start() {
  const st = await api('GET', '/api/status');
  const select = $('#lang');
  for (const g of st.grammars) {
    const o = document.createElement('option');
    o.value = o.textContent = g.lang;
    select.appendChild(o);
  }
  state.lang = st.grammars[0].lang;
  select.addEventListener('change', async () => {
    state.lang = select.value;
    state.grammar = null;
    await newSession();
    await loadGrammar();
  });
  for (const b of document.querySelectorAll('nav .tab')) b.addEventListener('click', () => showTab(b.dataset.tab));
  $('#say-form').addEventListener('submit', async (ev) => {
    ev.preventDefault();
    const s = $('#sentence').value;
    if (!s.trim()) return;
    $('#sentence').value = '';
    try { await say(s); } catch (e) { $('#transcript').appendChild(text('li', e.message, 'robot error')); }
  });
  $('#undo').addEventListener('click', async () => {
    const r = await api('POST', `/api/sessions/${state.session}/undo`);
    $('#transcript').appendChild(text('li', r.undone ? '(undone)' : '(nothing to undo)', 'robot'));
    await showScene();
  });
  $('#new-session').addEventListener('click', newSession);
  $('#grammar-search').addEventListener('input', renderGrammarList);
  $('#corpus-run').addEventListener('click', runCorpus);
  $('#coverage-run').addEventListener('click', showCoverage);
  await newSession();
  await loadGrammar();
  document.body.dataset.ready = 'yes';
  poll();
}

start();
