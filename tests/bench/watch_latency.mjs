// reefc watch's latency: from a save of the spec to the new model, at draft. The spec is
// copied to a temporary folder and saved there REPETITIONS times (by rename, as editors
// do; each save adds a comment line, so every save recompiles the whole spec); each time
// the clock runs from just before the rename to the server-sent event that announces the
// new model, and to the end of GET /model.glb answering with it. Medians, with the least
// and the most, and the server's own mesh stage for comparison.
//   node tests/bench/watch_latency.mjs REEFC SPEC [REPETITIONS]
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import readline from 'node:readline';

const [reefc, source, repsText] = process.argv.slice(2);
const reps = Number(repsText || 9);
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'reef_watch_latency_'));
const spec = path.join(dir, path.basename(source));
const original = fs.readFileSync(source, 'utf8');
const save = text => { fs.writeFileSync(spec + '.tmp', text); fs.renameSync(spec + '.tmp', spec); };
save(original);
const sleep = ms => new Promise(r => setTimeout(r, ms));
const load = () => os.loadavg().map(x => Math.round(x * 100) / 100);
const loadBefore = load();

const watch = spawn(reefc, ['watch', spec, '--port', '0', '--quality', 'draft'], { stdio: ['ignore', 'pipe', 'ignore'] });
const port = await new Promise(resolve => {
  readline.createInterface({ input: watch.stdout }).once('line', l => resolve((/127\.0\.0\.1:(\d+)\//.exec(l) || [])[1]));
  watch.once('exit', () => resolve(undefined));
});
if (!port) { console.error('reefc watch printed no address'); process.exit(1); }
const base = `http://127.0.0.1:${port}`;

// Every status event, with the time it arrived.
const events = [];
let wake = () => {};
(async () => {
  const res = await fetch(base + '/events');
  const decoder = new TextDecoder();
  let buffer = '';
  for await (const chunk of res.body) {
    buffer += decoder.decode(chunk, { stream: true });
    for (let end; (end = buffer.indexOf('\n\n')) >= 0; buffer = buffer.slice(end + 2)) {
      const m = /^event: status\ndata: (.*)$/s.exec(buffer.slice(0, end));
      if (m) { events.push({ at: performance.now(), status: JSON.parse(m[1]) }); wake(); }
    }
  }
})().catch(() => {});
const event = async (test, seconds = 600) => {
  const until = performance.now() + seconds * 1000;
  for (;;) {
    const e = events.find(test);
    if (e) return e;
    if (performance.now() > until) throw new Error('no such event');
    await new Promise(r => { wake = r; setTimeout(r, 200); });
  }
};

const first = await event(e => e.status.state === 'ok' || e.status.state === 'error');
if (first.status.state !== 'ok') { console.error(JSON.stringify(first.status.diagnostics)); process.exit(1); }
const toEvent = [], toServed = [], meshed = [];
let revision = first.status.revision;
for (let i = 1; i <= reps; ++i) {
  await sleep(300);
  const start = performance.now();
  save(original + `\n# latency probe ${i}\n`);
  ++revision;
  const e = await event(x => x.status.state === 'ok' && x.status.model && x.status.model.revision >= revision);
  toEvent.push(e.at - start);
  const res = await fetch(base + '/model.glb');
  await res.arrayBuffer();
  if (Number(res.headers.get('X-Reef-Revision')) < revision) throw new Error('served an older model');
  toServed.push(performance.now() - start);
  meshed.push(1000 * e.status.stages.find(s => s.stage === 'mesh').seconds);
}
watch.kill('SIGTERM');
await new Promise(r => watch.once('exit', r));
fs.rmSync(dir, { recursive: true, force: true });

const median = xs => { const s = [...xs].sort((a, b) => a - b), n = s.length; return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2; };
const summary = xs => ({ median_ms: Math.round(median(xs)), min_ms: Math.round(Math.min(...xs)), max_ms: Math.round(Math.max(...xs)) });
console.log(JSON.stringify({
  spec: path.basename(source), repetitions: reps, quality: 'draft', loadavg_before: loadBefore, loadavg_after: load(),
  save_to_event: summary(toEvent), save_to_model_served: summary(toServed), server_mesh_stage: summary(meshed),
}));
