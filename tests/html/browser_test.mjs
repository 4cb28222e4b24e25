// The HTML report in a real browser: Debian's chromium, headless, driven by
// puppeteer-core (no browser download). Every page is written by `mrdfs
// verify --counterexamples DIR --html PAGE` and loaded as a user opens it:
//  - the default sweep (lemma2 and lemma3-statement, synchronous);
//  - an async counterexample (lemma3-statement with two robots, event by event);
//  - the README's synchronous erasure lasso (star:n=2, k = 1, erase-finished:inf);
//  - an async lasso (one edge, async+erase-finished:inf);
//  - nary-symmetry, whose two executions that differ are drawn side by side.
// On each, every animated counterexample is stepped through, and at every
// frame each robot's marker must stand where the trace file puts it, with the
// trace's status: beside its vertex (never on its number), or on the edge it
// travels through. Where it stands is computed here from the trace's own
// lines and ports, not from the page. A lasso's loop must be marked on the
// timeline at the trace's marker, and playing from its last frame must return
// to the loop's start. Also checked: the device panel, the break marked only
// at the breaking frame, the arrow keys, the speed control, and the export of
// the current frame as an SVG file.
//
//   node tests/html/browser_test.mjs                     the test (ctest: html.browser)
//   node tests/html/browser_test.mjs --screenshots DIR   also writes the screenshots of docs/
//
// Exit status: 0 passed, 1 failed, 77 skipped (chromium or node_modules
// missing; the message says which and how to install it).
import {spawnSync} from 'node:child_process';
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
    if (failures <= 60) console.log('FAIL: ' + message);
  }
}

// The frames a trace describes, from its lines alone: per frame each robot's
// place ({vertex} or {edge, from, to}) and status, as the page names them
// (active, terminated, travelling, crashed). The synchronous readings give one
// frame per step line (the robots moved through the ports of the step line
// before) and one per crash or erase line; async one for the start and one
// per event line. A robot that arrives and whose next event is another
// arrival bounced: it travels straight back. Also the frame the loop marker
// stands before, and each frame's label kind.
function traceFrames(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n').map(l => JSON.parse(l));
  const header = lines[0];
  const variant = (header.rules && header.rules.variant) || 'canonical';
  const async = variant.split('+').includes('async');
  const timed = !async && !variant.includes('erase-finished');
  const root = header.graph.root ?? 0;
  const ports = Array.from({length: header.graph.vertices}, () => []);
  header.graph.edges.forEach(([u, v], e) => { ports[u].push({to: v, edge: e}); ports[v].push({to: u, edge: e}); });
  const body = lines.slice(1).filter(l => !l.end);
  const loopAt = body.findIndex(l => l.loop);
  const events = body.filter(l => !l.loop);
  const loopEvent = loopAt < 0 ? null : body.slice(0, loopAt).length;  // index into `events` of the loop's first line
  const robots = Array.from({length: header.robots}, () => ({vertex: root, status: 'active'}));
  let pending = Array(header.robots).fill(null);
  const frames = [];
  const snapshot = label => frames.push({label, robots: robots.map(r => ({...r}))});
  // The next line of robot i after events[n], going round the loop of a lasso.
  const nextOf = (i, n) => {
    for (let m = n + 1; m < events.length; ++m) if (events[m].robot === i && events[m].kind !== undefined) return events[m];
    if (loopEvent !== null)
      for (let m = loopEvent; m <= n; ++m) if (events[m].robot === i && events[m].kind !== undefined) return events[m];
    return null;
  };
  if (async) snapshot('event 0');
  let steps = 0;
  events.forEach((line, n) => {
    if (line.t !== undefined) {
      robots.forEach((r, i) => {
        if (r.status === 'crashed') return;
        if (pending[i] !== null) r.vertex = ports[r.vertex][pending[i]].to;
        if (line.moves[i] === null) r.status = 'terminated';
      });
      pending = line.moves.slice();
      snapshot(timed ? `t = ${line.t}` : `step ${steps}`);
      ++steps;
      return;
    }
    const r = robots[line.robot];
    if (line.kind === 'crash') {
      r.status = 'crashed';
      if (!async) pending[line.robot] = null;
    } else if (line.kind === 'choose') {
      if (line.port === null) {
        r.status = 'terminated';
      } else {
        const via = ports[r.vertex][line.port];
        Object.assign(r, {status: 'travelling', edge: via.edge, from: r.vertex, to: via.to});
        delete r.vertex;
      }
    } else if (line.kind === 'arrive') {
      const next = nextOf(line.robot, n);
      if (next === null) {
        r.status = 'unknown';  // the trace ends here: a bounce cannot be told from the lines alone
      } else if (next.kind === 'arrive') {
        Object.assign(r, {status: 'travelling', from: r.to, to: r.from});  // bounced: straight back
      } else {
        r.vertex = r.to;
        r.status = 'active';
        delete r.edge; delete r.from; delete r.to;
      }
    }
    snapshot(async ? `event ${frames.length}` : null);
  });
  const loopFrom = loopEvent === null ? null : (async ? 1 : 0) + loopEvent;
  return {frames, loopFrom, async, timed};
}

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'mrdfs-html-test-'));
const downloads = path.join(work, 'downloads');
fs.mkdirSync(downloads);

// Writes a page with `mrdfs verify ARGS --counterexamples DIR --html PAGE`;
// returns the page's path and the traces' directory.
function verifyPage(name, args, expectedStatus) {
  const cx = path.join(work, name + '-cx'), page = path.join(work, name + '.html');
  const run = spawnSync(mrdfs, [...args, '--counterexamples', cx, '--html', page], {encoding: 'utf8'});
  if (run.status !== expectedStatus || !fs.existsSync(page)) {
    console.log(`FAIL: mrdfs verify ${args.join(' ')} exited ${run.status}, expected ${expectedStatus}:\n${run.stderr}`);
    process.exit(1);
  }
  return {page, cx};
}

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync',
         `--user-data-dir=${path.join(work, 'profile')}`],
});

async function open(file, width = 1200) {
  const page = await browser.newPage();
  await page.setViewport({width, height: 900});
  const errors = [], loads = [];
  page.on('pageerror', e => errors.push(String(e)));
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('request', r => { if (!r.url().startsWith('file:') && !r.url().startsWith('blob:')) loads.push(r.url()); });
  await page.goto('file://' + file, {waitUntil: 'load'});
  return {page, errors, loads};
}

// Returns, in the claim's player, for drawing `stage`, each robot's
// attributes and where its marker is drawn: beside which vertex (its centre
// outside the vertex's circle, within two radii of it), inside which circle
// if any, and its distance to the middle of each edge.
async function robotsShown(page, claim, stage = 0) {
  return page.evaluate((claim, stage) => {
    const figure = document.querySelectorAll(`#cx-${claim} figure.drawing`)[stage];
    const centres = [...figure.querySelectorAll('g.vertex')].map(g => {
      const c = g.querySelector('circle:not(.ring)').getBoundingClientRect();
      return {v: Number(g.dataset.vertex), x: c.x + c.width / 2, y: c.y + c.height / 2, r: c.width / 2};
    });
    const svg = figure.querySelector('svg'), matrix = svg.getScreenCTM();
    const middles = [...figure.querySelectorAll('path.edge')].map(p => {
      const m = p.getPointAtLength(p.getTotalLength() / 2);
      return {e: Number(p.dataset.edge), x: matrix.a * m.x + matrix.c * m.y + matrix.e, y: matrix.b * m.x + matrix.d * m.y + matrix.f};
    });
    return [...figure.querySelectorAll('g.robot')].map(g => {
      const b = g.querySelector('circle').getBoundingClientRect(), x = b.x + b.width / 2, y = b.y + b.height / 2;
      const nearest = centres.reduce((a, c) => Math.hypot(c.x - x, c.y - y) < Math.hypot(a.x - x, a.y - y) ? c : a);
      const d = Math.hypot(nearest.x - x, nearest.y - y);
      const inside = centres.find(c => Math.hypot(c.x - x, c.y - y) < c.r);
      const edgeDistance = e => { const m = middles.find(m => m.e === e); return Math.hypot(m.x - x, m.y - y); };
      return {vertex: g.dataset.vertex === undefined ? null : Number(g.dataset.vertex),
              edge: g.dataset.edge === undefined ? null : Number(g.dataset.edge),
              towards: g.dataset.towards === undefined ? null : Number(g.dataset.towards),
              status: g.dataset.status, beside: d > nearest.r && d <= 2.2 * nearest.r ? nearest.v : null,
              inside: inside ? inside.v : null, radius: nearest.r, edgeDistances: middles.map(m => edgeDistance(m.e))};
    });
  }, claim, stage);
}

// Checks every frame of the claim's player (stage `stage`) against the trace.
async function checkFrames(page, claim, trace, name, stage = 0) {
  const shownFrames = await page.evaluate((c, s) => window.mrdfs.players[c].stages[s].frames.length, claim, stage);
  check(shownFrames === trace.frames.length, `${name}: ${shownFrames} frames for the trace's ${trace.frames.length}`);
  await page.click(`#cx-${claim} [data-action="first"]`);
  for (let f = 0; f < trace.frames.length; ++f) {
    if (f > 0) await page.click(`#cx-${claim} [data-action="step"]`);
    const shown = await robotsShown(page, claim, stage);
    trace.frames[f].robots.forEach((r, i) => {
      const s = shown[i], where = `${name} frame ${f}: robot ${i}`;
      if (r.status === 'unknown') return;
      check(s.status === r.status, `${where} is ${s.status}, the trace says ${r.status}`);
      check(s.inside === null, `${where} is drawn on vertex ${s.inside}'s number`);
      if (r.vertex !== undefined) {
        check(s.vertex === r.vertex && s.edge === null, `${where} is marked at ${s.vertex} (edge ${s.edge}), the trace says ${r.vertex}`);
        check(s.beside === r.vertex, `${where} is drawn beside ${s.beside}, the trace says ${r.vertex}`);
      } else {
        check(s.edge === r.edge && s.towards === r.to && s.vertex === null,
              `${where} is marked on edge ${s.edge} towards ${s.towards}, the trace says edge ${r.edge} towards ${r.to}`);
        check(s.edgeDistances[r.edge] <= 1.5 * s.radius, `${where} is drawn ${s.edgeDistances[r.edge]} px from edge ${r.edge}'s middle`);
      }
    });
    const label = await page.$eval(`#cx-${claim} .frame-label`, e => e.textContent);
    if (trace.frames[f].label) check(label.startsWith(trace.frames[f].label + ' '), `${name} frame ${f}: the label says "${label}", expected ${trace.frames[f].label}`);
  }
}

// Checks a lasso's loop: marked on the timeline at the trace's marker, the
// banner shown from there on, and play from the last frame going back to it.
async function checkLoop(page, claim, trace, name) {
  const loop = await page.evaluate(c => {
    const p = window.mrdfs.players[c];
    return {from: p.main.loopFrom, starts: [...p.timeline.keys()].filter(i => p.timeline[i].classList.contains('loop-start')),
            inLoop: p.timeline.filter(cell => cell.classList.contains('loop')).length, last: p.last()};
  }, claim);
  check(trace.loopFrom !== null && loop.from === trace.loopFrom, `${name}: the loop starts at frame ${loop.from}, the trace's marker at ${trace.loopFrom}`);
  check(JSON.stringify(loop.starts) === JSON.stringify([trace.loopFrom]), `${name}: the timeline marks the loop's start at ${loop.starts}`);
  check(loop.inLoop === loop.last - trace.loopFrom + 1, `${name}: ${loop.inLoop} timeline cells in the loop`);
  for (const f of [trace.loopFrom - 1, trace.loopFrom, loop.last]) {
    await page.$eval(`#cx-${claim} .slider`, (s, f) => { s.value = f; s.dispatchEvent(new Event('input')); }, f);
    const banner = await page.$eval(`#cx-${claim} .loop-banner`, e => !e.hidden && e.textContent);
    check(f < trace.loopFrom ? banner === false : String(banner).includes('repeats for ever from here'),
          `${name} frame ${f}: the loop banner is ${banner ? 'shown' : 'hidden'}`);
  }
  check(!(await page.$eval(`#cx-${claim} .break-banner`, e => !e.hidden)), `${name}: a lasso breaks at no frame`);
  // Play from the last frame, at 4x: the next frame is the loop's start, and it plays on.
  await page.select(`#cx-${claim} .speed select`, '4');
  check(await page.evaluate(c => window.mrdfs.players[c].speed, claim) === 4, `${name}: the speed control sets 4x`);
  await page.click(`#cx-${claim} [data-action="last"]`);
  await page.click(`#cx-${claim} [data-action="play"]`);
  await page.waitForFunction((c, f) => window.mrdfs.players[c].frame === f, {timeout: 10000}, claim, trace.loopFrom);
  check(await page.evaluate(c => window.mrdfs.players[c].playing, claim), `${name}: play goes on round the loop`);
  await page.waitForFunction((c, f) => window.mrdfs.players[c].frame === f + 1, {timeout: 10000}, claim, trace.loopFrom);
  await page.click(`#cx-${claim} [data-action="play"]`);
  check(!(await page.evaluate(c => window.mrdfs.players[c].playing, claim)), `${name}: pause stops it`);
}

async function animated(page) { return page.evaluate(() => Object.keys(window.mrdfs.players).sort()); }

function finish(opened, name) {
  check(opened.errors.length === 0, `${name}: no script errors: ${opened.errors.join('; ')}`);
  check(opened.loads.length === 0, `${name}: the page loads nothing: ${opened.loads.join(', ')}`);
}

// 1. The default sweep: three synchronous counterexamples (Remark 2's sharper multiplicity, issue 25, the third).
{
  const {page: file, cx} = verifyPage('default', ['verify'], 1);
  const opened = await open(file);
  const {page} = opened;
  const claims = await animated(page);
  check(JSON.stringify(claims) === JSON.stringify(['lemma2', 'lemma3-statement', 'remark2']),
        `the default sweep's page animates lemma2, lemma3-statement and remark2, not ${claims}`);
  const order = await page.evaluate(() => [...document.querySelectorAll('main > section')].map(s => s.id));
  check(JSON.stringify(order) === JSON.stringify(['counterexamples', 'claims', 'variants']),
        `the counterexamples come before the tables: ${order}`);
  for (const claim of claims) {
    const trace = traceFrames(path.join(cx, claim + '.trace.jsonl'));
    await checkFrames(page, claim, trace, claim);
    // The break is marked at the last frame only, and the device of robot 0's vertex says who has been there.
    await page.click(`#cx-${claim} [data-action="first"]`);
    for (let t = 0; t < trace.frames.length; ++t) {
      if (t > 0) await page.click(`#cx-${claim} [data-action="step"]`);
      const banner = await page.$eval(`#cx-${claim} .break-banner`, e => !e.hidden);
      check(banner === (t === trace.frames.length - 1), `${claim} t = ${t}: the break banner is ${banner ? 'shown' : 'hidden'}`);
      const v = trace.frames[t].robots[0].vertex;
      await page.hover(`#cx-${claim} g.vertex[data-vertex="${v}"]`);
      const visited = await page.$$eval(`#cx-${claim} .device tr[data-robot] td.visited`, cells => cells.map(c => c.textContent));
      trace.frames[t].robots.forEach((_, i) => {
        const expected = trace.frames.slice(0, t + 1).some(f => f.robots[i].vertex === v) ? 'yes' : 'no';
        check(visited[i] === expected, `${claim} t = ${t}: the device of ${v} says robot ${i} has been there: ${visited[i]}`);
      });
      await page.mouse.move(0, 0);
    }
  }
  // Playing runs to the end and stops there, with the claim breaking; half way through a step the robot is on its way.
  await page.click('#cx-lemma3-statement [data-action="first"]');
  await page.click('#cx-lemma3-statement [data-action="play"]');
  await new Promise(resolve => setTimeout(resolve, 350));
  const moving = await robotsShown(page, 'lemma3-statement');
  check(moving[0].beside === null && moving[0].inside === null, 'half way through the first step, the robot is drawn between two vertices');
  await page.waitForFunction(() => !window.mrdfs.players['lemma3-statement'].playing, {timeout: 15000});
  const end = await page.evaluate(() => window.mrdfs.players['lemma3-statement'].frame);
  check(end === 4, `play stops at the last frame (4), not ${end}`);
  check(await page.$eval('#cx-lemma3-statement', e => e.classList.contains('breaking')), 'the last frame is marked breaking');
  // The keys: focus the player, then Home, ->, ->, <-, End.
  await page.focus('#cx-lemma2 .player');
  const keys = [];
  for (const key of ['Home', 'ArrowRight', 'ArrowRight', 'ArrowLeft', 'End']) {
    await page.keyboard.press(key);
    keys.push(await page.evaluate(() => window.mrdfs.players.lemma2.frame));
  }
  check(JSON.stringify(keys) === JSON.stringify([0, 1, 2, 1, 12]), `Home, right, right, left, End go to frames ${keys}`);
  // Export the current frame: an SVG file whose robots stand where the page draws them.
  await page.keyboard.press('Home');
  await page.keyboard.press('ArrowRight');
  const cdp = await page.createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', {behavior: 'allow', downloadPath: downloads});
  await page.click('#cx-lemma2 [data-action="export"]');
  const exported = path.join(downloads, 'lemma2-frame-1.svg');
  for (let i = 0; i < 100 && !fs.existsSync(exported); ++i) await new Promise(r => setTimeout(r, 100));
  check(fs.existsSync(exported), `export writes ${exported}`);
  if (fs.existsSync(exported)) {
    const svg = fs.readFileSync(exported, 'utf8');
    const inPage = await page.$$eval('#cx-lemma2 g.robot', gs => gs.map(g => g.getAttribute('transform')));
    const inFile = [...svg.matchAll(/<g[^>]*data-robot="(\d+)"[^>]*transform="([^"]+)"|<g[^>]*transform="([^"]+)"[^>]*data-robot="(\d+)"/g)]
      .map(m => m[2] || m[3]);
    check(svg.startsWith('<?xml') && svg.includes('<svg') && svg.includes('lemma2 on graphs:n=5,index=46, k = 2, canonical: t = 1'),
          'the exported file is an SVG titled with the claim and the frame');
    check(JSON.stringify(inFile) === JSON.stringify(inPage), `the exported robots stand where the page draws them: ${inFile} vs ${inPage}`);
    check(!svg.includes('class="') && svg.includes('fill:'), 'the exported drawing carries its own style');
  }
  if (screenshots) {
    await page.setViewport({width: 1100, height: 900});
    await (await page.$('#claims')).screenshot({path: path.join(screenshots, 'html-report-claims.png')});
    await page.evaluate(() => {
      const p = window.mrdfs.players.lemma2;
      p.show(2);
      p.selected = {stage: 0, vertex: 4};
      p.render(2, 0.5);
      p.showDevice();
    });
    await (await page.$('#cx-lemma2')).screenshot({path: path.join(screenshots, 'html-report-lemma2.png')});
  }
  // The drawing scales with the window.
  const wide = await page.$eval('#cx-lemma2 svg.instance', s => s.getBoundingClientRect().width);
  await page.setViewport({width: 700, height: 900});
  const narrow = await page.$eval('#cx-lemma2 svg.instance', s => s.getBoundingClientRect().width);
  check(narrow < wide && narrow > 300, `the drawing scales with the window: ${wide} px wide at 1200, ${narrow} px at 700`);
  finish(opened, 'the default sweep');
  await page.close();
}

// 2. An async counterexample, event by event.
{
  const {page: file, cx} = verifyPage('async', ['verify', 'trees:e=3,index=1', '--robots', '2', '--variant', 'async',
                                                '--claims', 'lemma3-statement'], 1);
  const opened = await open(file);
  const trace = traceFrames(path.join(cx, 'lemma3-statement.trace.jsonl'));
  check(trace.async && trace.frames.some(f => f.robots.some(r => r.status === 'travelling')), 'the async trace has robots on edges');
  await checkFrames(opened.page, 'lemma3-statement', trace, 'async');
  const caption = await opened.page.$eval('#cx-lemma3-statement .event', e => e.textContent);
  check(/^r\d (chooses|arrives)/.test(caption), `an async frame says which robot did what: "${caption}"`);
  if (screenshots) {
    await opened.page.evaluate(() => { const p = window.mrdfs.players['lemma3-statement']; p.show(3); });
    await (await opened.page.$('#cx-lemma3-statement')).screenshot({path: path.join(screenshots, 'html-report-async.png')});
  }
  finish(opened, 'async');
  await opened.page.close();
}

// 3. The README's synchronous erasure lasso, and 4. an async lasso: the
// termination claim's counterexample and erasure-nontermination's witness.
for (const [name, args] of [['erasure lasso', ['star:n=2', '--robots', '1', '--variant', 'erase-finished:inf']],
                            ['async lasso', ['path:n=1', '--robots', '1', '--variant', 'async+erase-finished:inf']]]) {
  const {page: file, cx} = verifyPage(name.replace(' ', '-'), ['verify', ...args], 1);
  const opened = await open(file);
  const claims = await animated(opened.page);
  check(JSON.stringify(claims) === JSON.stringify(['erasure-nontermination', 'termination']), `${name}: animates ${claims}`);
  for (const claim of claims) {
    const trace = traceFrames(path.join(cx, claim + '.trace.jsonl'));
    await checkFrames(opened.page, claim, trace, `${name} ${claim}`);
    await checkLoop(opened.page, claim, trace, `${name} ${claim}`);
  }
  const witness = await opened.page.$eval('#cx-erasure-nontermination', e => ({
    witness: e.classList.contains('witness'), badge: e.querySelector('.badge').textContent,
    breaking: e.classList.contains('breaking')}));
  check(witness.witness && witness.badge === 'confirmed prediction' && !witness.breaking,
        `${name}: the confirmed prediction is shown as a witness, not a break: ${JSON.stringify(witness)}`);
  const refuted = await opened.page.$eval('#cx-termination .badge', e => e.textContent);
  check(refuted === 'refuted', `${name}: termination's lasso is a counterexample: ${refuted}`);
  if (screenshots && name === 'erasure lasso') {
    await opened.page.evaluate(() => {
      const p = window.mrdfs.players['erasure-nontermination'];
      p.pause();
      p.show(8);
      p.render(8, 0.4);
    });
    await (await opened.page.$('#cx-erasure-nontermination')).screenshot({path: path.join(screenshots, 'html-report-lasso.png')});
  }
  finish(opened, name);
  await opened.page.close();
}

// 5. nary-symmetry: the two executions that differ, side by side, stepped together.
{
  const {page: file, cx} = verifyPage('nary', ['verify', 'nary:N=2,r=4', '--robots', '3', '--claims', 'nary-symmetry'], 1);
  const opened = await open(file, 1400);
  const {page} = opened;
  const stages = await page.evaluate(() => window.mrdfs.players['nary-symmetry'].stages.map(s => s.frames.length));
  check(JSON.stringify(stages) === JSON.stringify([27, 25]), `nary-symmetry draws executions of 27 and 25 frames: ${stages}`);
  const captions = await page.$$eval('#cx-nary-symmetry figcaption', cs => cs.map(c => c.textContent));
  check(captions.length === 2 && captions[0].includes('t_c = 26') && captions[1].includes('t_c = 24'),
        `the two drawings say which execution they are: ${captions}`);
  const trace = traceFrames(path.join(cx, 'nary-symmetry.trace.jsonl'));
  await checkFrames(page, 'nary-symmetry', trace, 'nary-symmetry');
  const faster = await robotsShown(page, 'nary-symmetry', 1);
  check(faster.every(r => r.status === 'terminated' && r.beside === 0), 'at t = 26 the faster execution has ended at the root');
  if (screenshots) {
    // Where the two executions part.
    await page.evaluate(() => {
      const p = window.mrdfs.players['nary-symmetry'];
      const [a, b] = p.stages.map(s => s.frames);
      let f = 0;
      while (f < b.length && JSON.stringify(a[f].robots) === JSON.stringify(b[f].robots)) ++f;
      p.show(Math.min(f + 1, b.length - 1));
    });
    await (await page.$('#cx-nary-symmetry')).screenshot({path: path.join(screenshots, 'html-report-nary-symmetry.png')});
  }
  finish(opened, 'nary-symmetry');
  await page.close();
}

await browser.close();
fs.rmSync(work, {recursive: true, force: true});
console.log(`${checks - failures} passed, ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
