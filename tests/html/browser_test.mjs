// The HTML report in a real browser: Debian's chromium, headless, driven by
// puppeteer-core (no browser download). It writes a page with `mrdfs verify
// --counterexamples DIR --html`, loads it, steps through every animated
// counterexample and checks at every step that each robot is drawn at the
// vertex the trace puts it at (computed here from the trace's own ports, not
// from the page), that the device panel says which robots have been at a
// vertex, and that the breaking step is marked. It then plays one animation,
// and loads the same page with frames of another kind (a robot on an edge, a
// lasso's loop) to check the page draws them with no code of their own.
//
//   node tests/html/browser_test.mjs                     the test (ctest: html.browser)
//   node tests/html/browser_test.mjs --screenshots DIR   also writes the screenshots of docs/
//
// Exit status: 0 passed, 1 failed, 77 skipped (chromium or node_modules
// missing; the message says which and how to install it).
import {execFileSync, spawnSync} from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {createRequire} from 'node:module';

const here = path.dirname(fileURLToPath(import.meta.url));
const SKIP = 77;
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
const mrdfs = process.env.MRDFS || path.join(here, '../../build/release/cli/mrdfs');
const screenshots = process.argv.includes('--screenshots') ? process.argv[process.argv.indexOf('--screenshots') + 1] : null;

if (!fs.existsSync(chromium)) {
  console.log(`SKIP: no chromium at ${chromium} (scripts/install-deps installs Debian's chromium; or set CHROMIUM)`);
  process.exit(SKIP);
}
let puppeteer;
try {
  puppeteer = createRequire(path.join(here, 'package.json'))('puppeteer-core');
} catch (e) {
  console.log(`SKIP: puppeteer-core is not installed in ${here}/node_modules (scripts/install-deps runs npm ci there)`);
  process.exit(SKIP);
}

let failures = 0, checks = 0;
function check(condition, message) {
  ++checks;
  if (!condition) {
    ++failures;
    console.log('FAIL: ' + message);
  }
}

// Positions from a trace alone: robot i is at the root at t = 0 and, at
// t + 1, at the neighbour that port moves[t][i] of its vertex leads to.
function tracePositions(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n').map(l => JSON.parse(l));
  const header = lines[0];
  const ports = Array.from({length: header.graph.vertices}, () => []);
  for (const [u, v] of header.graph.edges) { ports[u].push(v); ports[v].push(u); }
  const steps = lines.filter(l => l.t !== undefined);
  const at = [Array(header.robots).fill(header.graph.root ?? 0)];
  for (const step of steps.slice(0, -1))
    at.push(at[at.length - 1].map((v, i) => step.moves[i] === null ? v : ports[v][step.moves[i]]));
  return {at, root: header.graph.root ?? 0, steps: steps.length};
}

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'mrdfs-html-test-'));
const cx = path.join(work, 'cx');
const pagePath = path.join(work, 'report.html');
const verify = spawnSync(mrdfs, ['verify', '--counterexamples', cx, '--html', pagePath], {encoding: 'utf8'});
if (verify.status !== 1) {
  console.log(`FAIL: mrdfs verify exited ${verify.status}, expected 1 (the default sweep refutes lemma2):\n${verify.stderr}`);
  process.exit(1);
}

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync',
         `--user-data-dir=${path.join(work, 'profile')}`],
});

async function open(file) {
  const page = await browser.newPage();
  await page.setViewport({width: 1200, height: 900});
  const errors = [], loads = [];
  page.on('pageerror', e => errors.push(String(e)));
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('request', r => { if (!r.url().startsWith('file:')) loads.push(r.url()); });
  await page.goto('file://' + file, {waitUntil: 'load'});
  return {page, errors, loads};
}

// Returns, in frame `f` of the claim's player, each robot's vertex attribute
// and the vertex whose circle its drawing stands in.
async function robotsShown(page, claim) {
  return page.evaluate(claim => {
    const root = document.getElementById('cx-' + claim);
    const centres = [...root.querySelectorAll('g.vertex')].map(g => {
      const c = g.querySelector('circle:not(.ring)').getBoundingClientRect();
      return {v: Number(g.dataset.vertex), x: c.x + c.width / 2, y: c.y + c.height / 2, r: c.width / 2};
    });
    return [...root.querySelectorAll('g.robot')].map(g => {
      const b = g.getBoundingClientRect(), x = b.x + b.width / 2, y = b.y + b.height / 2;
      const nearest = centres.reduce((a, c) => Math.hypot(c.x - x, c.y - y) < Math.hypot(a.x - x, a.y - y) ? c : a);
      return {attribute: g.dataset.vertex === undefined ? null : Number(g.dataset.vertex), edge: g.dataset.edge ?? null,
              drawnAt: Math.hypot(nearest.x - x, nearest.y - y) <= nearest.r ? nearest.v : null,
              x, y, status: g.dataset.status};
    });
  }, claim);
}

const {page, errors, loads} = await open(pagePath);
const claims = await page.evaluate(() => Object.keys(window.mrdfs.players));
check(JSON.stringify(claims.sort()) === JSON.stringify(['lemma2', 'lemma3-statement']),
      `the page animates lemma2 and lemma3-statement, not ${claims}`);

for (const claim of claims) {
  const trace = tracePositions(path.join(cx, claim + '.trace.jsonl'));
  const frames = await page.evaluate(c => window.mrdfs.players[c].frames.length, claim);
  check(frames === trace.steps, `${claim}: ${frames} frames for the trace's ${trace.steps} steps`);
  await page.click(`#cx-${claim} [data-action="first"]`);
  for (let t = 0; t < trace.at.length; ++t) {
    if (t > 0) await page.click(`#cx-${claim} [data-action="step"]`);
    const shown = await robotsShown(page, claim);
    trace.at[t].forEach((v, i) => {
      check(shown[i].attribute === v, `${claim} t = ${t}: robot ${i} is marked at ${shown[i].attribute}, the trace says ${v}`);
      check(shown[i].drawnAt === v, `${claim} t = ${t}: robot ${i} is drawn at ${shown[i].drawnAt}, the trace says ${v}`);
    });
    const label = await page.$eval(`#cx-${claim} .frame-label`, e => e.textContent);
    check(label.startsWith(`t = ${t} `), `${claim} t = ${t}: the label says "${label}"`);
    const banner = await page.$eval(`#cx-${claim} .break-banner`, e => !e.hidden);
    check(banner === (t === trace.at.length - 1), `${claim} t = ${t}: the break banner is ${banner ? 'shown' : 'hidden'}`);
    // The device of the vertex robot 0 stands at: "been here" is whether each robot's path so far passed it.
    const v = trace.at[t][0];
    await page.hover(`#cx-${claim} g.vertex[data-vertex="${v}"]`);
    const visited = await page.$$eval(`#cx-${claim} .device tr[data-robot] td.visited`, cells => cells.map(c => c.textContent));
    trace.at[t].forEach((_, i) => {
      const expected = trace.at.slice(0, t + 1).some(p => p[i] === v) ? 'yes' : 'no';
      check(visited[i] === expected, `${claim} t = ${t}: the device of ${v} says robot ${i} has been there: ${visited[i]}`);
    });
    await page.mouse.move(0, 0);
  }
  // The slider jumps to any frame.
  await page.$eval(`#cx-${claim} .slider`, s => { s.value = 1; s.dispatchEvent(new Event('input')); });
  const jumped = await robotsShown(page, claim);
  check(jumped.every((r, i) => r.attribute === trace.at[1][i]), `${claim}: the slider's frame 1 shows the trace's t = 1`);
}

// Playing runs to the end and stops there, with the claim breaking.
await page.click('#cx-lemma3-statement [data-action="first"]');
await page.click('#cx-lemma3-statement [data-action="play"]');
await new Promise(resolve => setTimeout(resolve, 350));
const moving = await robotsShown(page, 'lemma3-statement');
check(moving[0].drawnAt === null, 'half way through the first step, the robot is drawn between two vertices');
await page.waitForFunction(() => !window.mrdfs.players['lemma3-statement'].playing, {timeout: 15000});
const end = await page.evaluate(() => window.mrdfs.players['lemma3-statement'].frame);
check(end === 4, `play stops at the last frame (4), not ${end}`);
check(await page.$eval('#cx-lemma3-statement', e => e.classList.contains('breaking')), 'the last frame is marked breaking');

if (screenshots) {
  await page.evaluate(() => window.scrollTo(0, 0));
  await (await page.$('#claims')).screenshot({path: path.join(screenshots, 'html-report-claims.png')});
  await page.evaluate(() => {
    const p = window.mrdfs.players.lemma2;
    p.show(2);
    p.selected = 4;
    p.render(2, 0.5);
    p.showDevice();
  });
  await (await page.$('#cx-lemma2')).screenshot({path: path.join(screenshots, 'html-report-lemma2.png')});
}
check(errors.length === 0, `no script errors: ${errors.join('; ')}`);
check(loads.length === 0, `the page loads nothing: ${loads.join(', ')}`);
await page.close();

// Frames of other kinds from the same page: robot 0 of lemma3-statement put
// on its first edge between t = 0 and t = 1 (as an async event would), and
// the execution made a lasso that loops back to that frame.
const html = fs.readFileSync(pagePath, 'utf8');
const open_ = '<script type="application/json" id="mrdfs-data">';
const from = html.indexOf(open_) + open_.length, to = html.indexOf('</script>', from);
const data = JSON.parse(html.slice(from, to));
const star = data.animations.find(a => a.claim === 'lemma3-statement');
const edge = star.graph.ports[0][0].edge, far = star.graph.ports[0][0].to;
const travelling = structuredClone(star.frames[0]);
travelling.label = 'event 1';
travelling.robots[0] = {status: 'travelling', edge, from: 0, to: far};
star.frames.splice(1, 0, travelling);
star.frames[2].robots[0].arrived = {edge, from: 0, arrival: 'first visit'};
star.frames[2].breaks = [];
star.loop_from = 1;
const variantPath = path.join(work, 'kinds.html');
fs.writeFileSync(variantPath, html.slice(0, from) + JSON.stringify(data).replace(/</g, '\\u003c') + html.slice(to));
const other = await open(variantPath);
await other.page.click('#cx-lemma3-statement [data-action="step"]');
const onEdge = await robotsShown(other.page, 'lemma3-statement');
check(onEdge[0].edge === String(edge) && onEdge[0].attribute === null && onEdge[0].drawnAt === null,
      `a travelling robot is drawn on its edge, off every vertex: ${JSON.stringify(onEdge[0])}`);
await other.page.click('#cx-lemma3-statement [data-action="step"]');
check((await robotsShown(other.page, 'lemma3-statement'))[0].attribute === far, 'then it arrives at the far end');
await other.page.click('#cx-lemma3-statement [data-action="last"]');
await other.page.click('#cx-lemma3-statement [data-action="step"]');
const looped = await other.page.evaluate(() => window.mrdfs.players['lemma3-statement'].frame);
check(looped === 1, `a step after a lasso's last frame goes back to its loop (frame 1), not ${looped}`);
check(other.errors.length === 0, `no script errors on frames of other kinds: ${other.errors.join('; ')}`);

await browser.close();
fs.rmSync(work, {recursive: true, force: true});
console.log(`${checks - failures} passed, ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
