// The page `reefc watch` serves, in headless Chromium through the DevTools protocol: it
// draws the model; after a saved edit it swaps in the new model with no reload (the same
// document, the camera where it was) and the picture changes; a broken edit shows the
// diagnostic with its caret while the last model stays; a timeline's model plays. No
// console error or exception on the way.
//   node --experimental-websocket watch_page.mjs REEFC CHROMIUM
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import readline from 'node:readline';

const [reefc, chromium] = process.argv.slice(2);
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'reef_watch_page_'));
const spec = path.join(dir, 'ball.yaml');
const ball = (r, extra = '') =>
  `version: 1\nmesh: {quality: draft}\nscene:\n  - kind: point\n    name: ball\n    radius: ${r}\n${extra}`;
// As editors save: beside, then renamed over.
const save = text => { fs.writeFileSync(spec + '.tmp', text); fs.renameSync(spec + '.tmp', spec); };
save(ball(1));

const sleep = ms => new Promise(r => setTimeout(r, ms));
const children = [];
let failures = 0;
const check = (ok, what) => { console.log((ok ? 'ok   ' : 'FAIL ') + what); if (!ok) ++failures; };
const finish = async code => {
  for (const c of children) {
    const gone = new Promise(r => c.once('exit', r));
    c.kill('SIGTERM');
    await Promise.race([gone, sleep(20000)]);
  }
  try { fs.rmSync(dir, { recursive: true, force: true }); } catch { /* left in the temporary folder */ }
  process.exit(code);
};
const fail = async what => { check(false, what); await finish(1); };

// reefc watch on a free port, read from its first line.
const watch = spawn(reefc, ['watch', spec, '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'], env: { ...process.env, CI: 'true' } });
children.push(watch);
const port = await new Promise(resolve => {
  readline.createInterface({ input: watch.stdout }).once('line', l => resolve((/127\.0\.0\.1:(\d+)\//.exec(l) || [])[1]));
  watch.once('exit', () => resolve(undefined));
});
if (!port) await fail('reefc watch printed no address');

const profile = path.join(dir, 'profile');
const chrome = spawn(chromium, ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--window-size=800,600', `--user-data-dir=${profile}`, '--remote-debugging-port=0', 'about:blank'], { stdio: 'ignore' });
children.push(chrome);
let devtools;
for (let i = 0; i < 240 && !devtools; ++i) {
  await sleep(250);
  try { devtools = fs.readFileSync(path.join(profile, 'DevToolsActivePort'), 'utf8').split('\n')[0]; } catch { /* not up yet */ }
}
if (!devtools) await fail('chromium did not start');
let targets;
for (let i = 0; i < 40 && !targets; ++i) {
  try { targets = await (await fetch(`http://127.0.0.1:${devtools}/json`)).json(); } catch { await sleep(250); }
}
const ws = new WebSocket(targets.find(t => t.type === 'page').webSocketDebuggerUrl);
await new Promise(r => ws.addEventListener('open', r));
let id = 0;
const waiting = new Map();
const problems = [];
ws.addEventListener('message', m => {
  const d = JSON.parse(m.data);
  if (d.id && waiting.has(d.id)) { waiting.get(d.id)(d); waiting.delete(d.id); }
  if (d.method === 'Runtime.exceptionThrown') problems.push('exception: ' + JSON.stringify(d.params.exceptionDetails).slice(0, 400));
  if (d.method === 'Runtime.consoleAPICalled' && (d.params.type === 'error' || d.params.type === 'assert'))
    problems.push('console.' + d.params.type + ': ' + d.params.args.map(a => a.value || a.description).join(' '));
  if (d.method === 'Log.entryAdded' && d.params.entry.level === 'error') problems.push('log: ' + d.params.entry.text);
});
const send = (method, params = {}) => new Promise(r => { const i = ++id; waiting.set(i, r); ws.send(JSON.stringify({ id: i, method, params })); });
const evaluate = async expression => {
  const r = await send('Runtime.evaluate', { expression, returnByValue: true, awaitPromise: true });
  return r.result && r.result.result ? r.result.result.value : undefined;
};
const attribute = name => evaluate(`document.body.getAttribute('${name}')`);
const until = async (what, test, seconds = 120) => {
  for (let i = 0; i < seconds * 10; ++i) {
    if (await test()) return true;
    await sleep(100);
  }
  check(false, 'waited in vain for ' + what);
  return false;
};
// The picture above the caption, once the page has drawn a frame since the last change.
const picture = async () => {
  await evaluate('new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))');
  const r = await send('Page.captureScreenshot', { format: 'png', clip: { x: 0, y: 40, width: 800, height: 460, scale: 1 } });
  return r.result.data;
};

await send('Runtime.enable');
await send('Log.enable');
await send('Page.enable');
await send('Page.navigate', { url: `http://127.0.0.1:${port}/` });
await until('the first model', async () => Number(await attribute('data-reef-model')) >= 1 && (await attribute('data-reef-state')) === 'loaded');
check((await attribute('data-reef-state')) === 'loaded', 'the page loaded its first model');
await evaluate('window.reefSameDocument = true');
const camera = () => evaluate('JSON.stringify(window.reefViewer.camera.position.toArray())');
const cameraBefore = await camera();
const before = await picture();
const shown = Number(await attribute('data-reef-model'));

// An edit: the new model swapped in, in place.
save(ball(1.6));
await until('the edited model', async () => Number(await attribute('data-reef-model')) > shown && (await attribute('data-reef-spec-state')) === 'ok');
const after = await picture();
check(after !== before, 'the picture changed after the edit');
check((await evaluate('window.reefSameDocument === true')) === true, 'no reload: the same document');
check((await camera()) === cameraBefore, 'the camera stayed where it was: ' + cameraBefore);
check((await attribute('data-reef-revision')) === '2', 'the page shows revision 2');

// A broken edit: the caret diagnostic over the last model, which stays.
const kept = await attribute('data-reef-model');
save('version: 1\nmesh: {quality: draft}\nscene:\n  - kind: point\n    radus: 1.6\n');
await until('the error', async () => (await attribute('data-reef-spec-state')) === 'error');
const panel = await evaluate("(function () { var p = document.getElementById('reef-diagnostics'); return p && p.style.display !== 'none' ? p.textContent : ''; })()");
check(/ball\.yaml:5:5: error: \/scene\/0\/radus: unknown key 'radus'/.test(panel), 'the diagnostic is shown: ' + JSON.stringify(panel.split('\n')[0]));
check(/\n *5 \| +radus: 1\.6\n.*\^/.test(panel), 'with its source line and caret');
check((await attribute('data-reef-model')) === kept, 'the last good model stays');
check((await evaluate("document.querySelectorAll('canvas').length")) === 1, 'one canvas');

// A timeline (the ball grows for a second): the page plays its animation.
save(ball(1) + 'timeline:\n  fps: 4\n  phases: [{name: grow, duration: 1}]\n' +
  '  tracks:\n    - pointer: /scene/0/radius\n      keys: [{time: 0, value: 1}, {time: 1, value: 1.5}]\n');
await until('the timeline', async () => (await attribute('data-reef-duration')) !== null && (await attribute('data-reef-spec-state')) === 'ok');
const t0 = await evaluate("parseFloat(document.getElementById('time').value)");
await sleep(1500);
const t1 = await evaluate("parseFloat(document.getElementById('time').value)");
check(t1 !== t0, `the timeline plays (its slider at ${t0} s, then ${t1} s)`);
check((await evaluate("document.getElementById('reef-diagnostics').style.display")) === 'none', 'its diagnostic gone');

check(problems.length === 0, 'no console errors' + (problems.length ? ': ' + problems.join('; ') : ''));
await finish(failures ? 1 : 0);
