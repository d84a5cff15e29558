// The `ecg serve` page in a real headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core; no browser is downloaded). The server runs on a copy of the English
// grammar in a temporary folder, so the test can edit its files:
//   the seed dialog typed in, its replies and the scene changing; an analysis opened and a
//   node followed to its construction's source; the corpus tab run; a grammar file edited
//   on disk and the change picked up (and a broken one keeping the last good table).
// ECG_BUILD_DIR names the build (default ../../build); a screenshot of the page goes to
// $ECG_BUILD_DIR/serve/workbench.png.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const source = path.resolve(here, '..', '..');
const build = path.resolve(process.env.ECG_BUILD_DIR || path.join(source, 'build'));
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'ecg-serve-browser-'));
const grammar = path.join(work, 'g');
const tokens = path.join(grammar, 'tokens', 'en-robot.tokens');
const verbs = path.join(grammar, 'grammars', 'en-general', 'verbs.grm');

let server, context, page, url;

// The English robot grammar with the general package it imports and the token files, laid
// out as in the repository.
function copyGrammar() {
  fs.cpSync(path.join(source, 'grammars'), path.join(grammar, 'grammars'), { recursive: true });
  fs.cpSync(path.join(source, 'tokens'), path.join(grammar, 'tokens'), { recursive: true });
}

// Starts `ecg serve` on a free port; resolves with the URL it prints.
function startServer() {
  const args = ['serve', '--port', '0', '--poll', '100',
    `en=${path.join(grammar, 'grammars', 'en-robot', 'en-robot.prefs')}`,
    '--table', `es=${path.join(build, 'share', 'es-robot.ecgt')}`,
    '--corpus', `en=${path.join(source, 'corpora', 'en-robot')}`];
  server = spawn(path.join(build, 'bin', 'ecg'), args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let err = '';
  server.stderr.on('data', (d) => { err += d; });
  return new Promise((resolve, reject) => {
    let out = '';
    server.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/open (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) resolve(m[1]);
    });
    server.on('exit', (code) => reject(new Error(`ecg serve exited ${code}: ${err}`)));
  });
}

function seedDialog() {
  const lines = fs.readFileSync(path.join(source, 'corpora', 'demo', 'seed-dialog.txt'), 'utf8').split('\n');
  const en = [], es = [];
  let into = en;
  for (const line of lines) {
    if (line.startsWith(':lang es')) into = es;
    if (!line.trim() || line.startsWith('#') || line.startsWith(':')) continue;
    into.push(line);
  }
  return { en, es };
}

async function boxPosition(name) {
  const g = page.locator(`#scene g.object[data-name="${name}"]`);
  return { x: Number(await g.getAttribute('data-x')), y: Number(await g.getAttribute('data-y')) };
}

// Types a sentence, waits for the robot's reply and its turn's analysis.
async function sayAndWait(sentence) {
  const replies = page.locator('#transcript li.robot');
  const before = await replies.count();
  await page.fill('#sentence', sentence);
  await page.press('#sentence', 'Enter');
  await replies.nth(before).waitFor();
  await page.waitForFunction((t) => document.querySelector('#turn-title')?.textContent.endsWith(t), sentence);
  const reply = replies.nth(before);
  return { text: await reply.textContent(), status: await reply.getAttribute('data-status') };
}

before(async () => {
  copyGrammar();
  url = await startServer();
  context = await chromium.launchPersistentContext(path.join(work, 'profile'), {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1400, height: 1000 },
  });
  page = context.pages()[0] || await context.newPage();
  page.setDefaultTimeout(30000);
  await page.goto(url);
  await page.waitForSelector('body[data-ready="yes"]');
});

after(async () => {
  await context?.close();
  server?.kill('SIGTERM');
  fs.rmSync(work, { recursive: true, force: true });
});

test('the seed dialog: replies, a clarification and the scene changing', async () => {
  const { en, es } = seedDialog();
  assert.ok(en.length > 10 && es.length > 10);
  let pushedEast = false;
  for (const sentence of en) {
    const before = await boxPosition('box1');
    const reply = await sayAndWait(sentence);
    assert.ok(reply.text.length > 0, `a reply to ${sentence}`);
    if (sentence === 'Robot1, push the blue box East!') {
      const after = await boxPosition('box1');
      assert.equal(reply.status, 'done');
      assert.ok(after.x > before.x + 0.5, `box1 moved east: ${before.x} -> ${after.x}`);
      pushedEast = true;
    }
    if (sentence === 'Robot1, move to the red box!') {
      assert.equal(reply.status, 'clarify');
      assert.match(reply.text, /Which red box/);
    }
    if (sentence === 'the small one') assert.equal(reply.status, 'done');
    if (sentence === 'where is the green box?') assert.equal(reply.status, 'answered');
    if (sentence === 'Robot1, move to the small green box!') assert.match(reply.text, /don't know what 'small green box' is/);
  }
  assert.ok(pushedEast);
  // The push again, for the picture of the page: its scene, tree, SemSpec and n-tuple.
  const push = en.indexOf('Robot1, push the blue box East!') + 1;
  await page.click(`#transcript li.robot[data-turn="${push}"]`);
  await page.waitForFunction(() => document.querySelector('#turn-title').textContent.includes('push the blue box East'));
  fs.mkdirSync(path.join(build, 'serve'), { recursive: true });
  await page.screenshot({ path: path.join(build, 'serve', 'workbench.png'), fullPage: true });

  // Spanish: a new session on the Spanish grammar.
  await page.selectOption('#lang', 'es');
  await page.waitForFunction(() => document.querySelectorAll('#transcript li').length === 0);
  for (const sentence of es) {
    const reply = await sayAndWait(sentence);
    assert.ok(reply.text.length > 0, `a reply to ${sentence}`);
    if (sentence === 'Robot1, muévete a la caja roja!') assert.equal(reply.status, 'clarify');
  }
  await page.selectOption('#lang', 'en');
  await page.waitForFunction(() => document.querySelectorAll('#transcript li').length === 0);
});

test('an analysis: the tree, the SemSpec graph, and a node followed to its source', async () => {
  await sayAndWait('Robot1, push the blue box East!');
  assert.ok(await page.locator('#tree .node').count() > 3);
  assert.ok(await page.locator('#semspec svg g.node').count() > 3);
  assert.match(await page.textContent('#ntuple'), /"predicate_type": "command"/);
  // Open an earlier turn again from the transcript.
  await sayAndWait('where is the green box?');
  await page.locator('#transcript li.robot').first().click();
  await page.waitForFunction(() => document.querySelector('#turn-title').textContent.includes('push the blue box'));
  // A phrasal construction of the tree, then its source in the grammar browser.
  const node = page.locator('#tree .node').nth(1);
  const cxn = await node.getAttribute('data-cxn');
  await node.click();
  await page.waitForSelector('#tab-grammar.active');
  await page.waitForFunction((n) => document.querySelector('#definition')?.dataset.name === n, cxn);
  const here = page.locator('#source .line.here');
  await here.waitFor();
  assert.match(await here.textContent(), new RegExp(`construction\\s+${cxn}\\b`));
  assert.match(await page.textContent('#definition .location'), /\.grm:\d+:\d+$/);
  // The search narrows the list.
  await page.fill('#grammar-search', cxn);
  assert.ok(await page.locator(`#grammar-list .entry[data-name="${cxn}"]`).count() === 1);
});

test('the corpus tab: a run with progress, each item and its verdict', async () => {
  await page.click('button[data-tab="corpus"]');
  await page.click('#corpus-run');
  await page.waitForSelector('#corpus-progress[data-state="running"], #corpus-progress[data-state="done"]');
  await page.waitForSelector('#corpus-progress[data-state="done"]', { timeout: 120000 });
  await page.waitForFunction(() => document.querySelectorAll('#corpus-items tbody tr').length > 50);
  assert.match(await page.textContent('#corpus-progress'), /done: (\d+) \/ \1 items/);
  const verdicts = await page.locator('#corpus-items tbody tr td:first-child').allTextContents();
  assert.ok(verdicts.every((v) => ['pass', 'fail', 'skip', 'xfail', 'xpass'].includes(v)));
  await page.click('#coverage-run');
  await page.waitForSelector('#coverage h3');
  assert.match(await page.textContent('#coverage h3'), /Coverage: \d+ of \d+ sentences/);
});

test('a grammar file edited on disk is picked up; errors keep the last good table', async () => {
  await page.click('button[data-tab="dialog"]');
  await page.click('#new-session');
  await page.waitForFunction(() => document.querySelectorAll('#transcript li').length === 0);
  const unknown = await sayAndWait('Robot1, push the blue package East!');
  assert.match(unknown.text, /don't know the word 'package'/);
  fs.appendFileSync(tokens, 'package :: CountNounType :: self.m.category <-- @box\n');
  await page.waitForSelector('#status[data-generation="2"]', { timeout: 60000 });
  const known = await sayAndWait('Robot1, push the blue package East!');
  assert.equal(known.status, 'done');
  // A broken construction: the page says so and the robot still understands.
  fs.appendFileSync(verbs, '\nconstruction Broken\n  subcase of NoSuchConstruction\n');
  await page.waitForSelector('#status .bad', { timeout: 60000 });
  assert.match(await page.textContent('#status'), /last good table stays in service/);
  assert.equal(await page.getAttribute('#status', 'data-generation'), '2');
  const still = await sayAndWait('Robot1, move to location 1 2!');
  assert.equal(still.status, 'done');
  // The diagnostics are shown beside the source.
  await page.click('button[data-tab="grammar"]');
  await page.fill('#grammar-search', 'MotionVerbType');
  await page.click('#grammar-list .entry[data-name="MotionVerbType"]');
  await page.waitForSelector('#file-diagnostics li.diag-error');
  assert.match(await page.textContent('#file-diagnostics'), /NoSuchConstruction/);
});
