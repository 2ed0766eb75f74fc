// Plays an animated Reef .glb in a second viewer, Google's <model-viewer> (its bundled
// three.js), in headless Chromium through the DevTools protocol, page and file from file:// URLs:
// the file loads, every animation is listed, and at every frame time before a clip's end
// (model-viewer loops, so its end is its start) exactly one glTF mesh of each item is shown,
// each item its own size in metres.
//   node --experimental-websocket model_viewer_play.mjs FILE.glb [CHROMIUM]
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const glb = path.resolve(process.argv[2]);
const bytes = fs.readFileSync(glb);
const gltf = JSON.parse(bytes.subarray(20, 20 + bytes.readUInt32LE(12)).toString());
const items = gltf.scenes[0].nodes.map(n => gltf.nodes[n].name);
const fps = Number(gltf.asset.extras && gltf.asset.extras.fps) || 4;
const bundle = path.join(here, 'node_modules/@google/model-viewer/dist/model-viewer-umd.min.js');
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'reef_mv_'));
const page = path.join(dir, 'page.html');
fs.writeFileSync(page, `<!doctype html><html><body><pre id="out">pending</pre>
<script src="${pathToFileURL(bundle)}"></script>
<model-viewer id="mv" loading="eager" animation-crossfade-duration="0" src="${pathToFileURL(glb)}" style="width:320px;height:240px"></model-viewer>
<script>
const out = document.getElementById('out'), mv = document.getElementById('mv');
const items = ${JSON.stringify(items)}, fps = ${fps};
// Each item across its box in metres, as three_play.cjs measures them at draft (the anemone
// contracts and stretches), with a margin of 15%: a unit error of 10x falls outside.
const sizes = {stomphia_coccinea: [0.85 * 0.0744, 1.15 * 0.1074], dermasterias_imbricata: [0.85 * 0.2769, 1.15 * 0.2769],
               rock: [0.85 * 0.3956, 1.15 * 0.3956]};
const frame = () => new Promise(r => requestAnimationFrame(r));
mv.addEventListener('error', e => { out.textContent = 'error: ' + JSON.stringify(e.detail); });
mv.addEventListener('load', async () => {
  try {
    const lines = ['animations: ' + mv.availableAnimations.join(', ')];
    const scene = mv[Object.getOwnPropertySymbols(mv).find(s => s.description === 'scene')];
    const roots = items.map(n => scene.getObjectByName(n));
    let bad = 0, checked = 0;
    for (const clip of mv.availableAnimations) {
      mv.animationName = clip;
      mv.play(); mv.pause();
      await frame();
      const seq = [];
      for (let k = 0; k / fps < mv.duration - 1e-6; ++k) {
        mv.currentTime = k / fps;
        await frame();
        scene.updateMatrixWorld(true);
        roots.forEach((r, i) => {
          // A glTF mesh of several primitives (the parts' materials) is several three.js
          // meshes over one position attribute: one glTF mesh shown is one attribute.
          const shown = new Set();
          let size = 0, which = '';
          r.traverse(o => {
            const e = o.matrixWorld.elements;
            if (!o.isMesh || !(Math.hypot(e[0], e[1], e[2]) > 0)) return;
            shown.add(o.geometry.attributes.position);
            which = o.name.replace(/.*_mesh_?/, '') || '0';
            // In the item's own space: its rigid motion would change a world box.
            o.geometry.computeBoundingBox();
            const local = r.matrixWorld.clone().invert().multiply(o.matrixWorld);
            const box = o.geometry.boundingBox.clone().applyMatrix4(local);
            size = Math.max(size, box.getSize(o.position.clone()).length());
          });
          ++checked;
          if (i === 0) seq.push(which);
          const [lo, hi] = sizes[r.name] || [0, 0];
          if (shown.size !== 1 || !(size > lo && size < hi)) {
            if (++bad < 5) lines.push(clip + ' at ' + k / fps + ' s: ' + r.name + ' shows ' + shown.size + ' meshes, ' + size + ' m across');
          }
        });
      }
      lines.push(clip + ': ' + mv.duration.toFixed(3) + ' s, ' + items[0] + ' shows mesh ' + seq.join(' '));
    }
    lines.push('checked ' + checked + ' item-frames, ' + bad + ' wrong');
    out.textContent = lines.join('\\n');
  } catch (e) { out.textContent = 'exception: ' + e; }
});
</script></body></html>`);

const port = 9222 + (process.pid % 500);
const chrome = spawn(process.argv[3] || 'chromium', ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--allow-file-access-from-files', `--user-data-dir=${dir}/profile`, `--remote-debugging-port=${port}`, 'about:blank'], { stdio: 'ignore' });
const sleep = ms => new Promise(r => setTimeout(r, ms));
const finish = async (code, text) => {
  console.log(text);
  const gone = new Promise(r => chrome.once('exit', r));
  chrome.kill();
  await gone;
  try { fs.rmSync(dir, { recursive: true, force: true }); } catch { /* left in the temporary folder */ }
  process.exit(code);
};
let targets;
for (let i = 0; i < 120 && !targets; ++i) {
  await sleep(500);
  try { targets = await (await fetch(`http://127.0.0.1:${port}/json`)).json(); } catch { /* not up yet */ }
}
if (!targets) await finish(1, 'chromium did not start');
const ws = new WebSocket(targets.find(t => t.type === 'page').webSocketDebuggerUrl);
await new Promise(r => ws.addEventListener('open', r));
let id = 0;
const waiting = new Map();
ws.addEventListener('message', m => {
  const d = JSON.parse(m.data);
  if (d.id && waiting.has(d.id)) { waiting.get(d.id)(d); waiting.delete(d.id); }
});
const send = (method, params = {}) => new Promise(r => { const i = ++id; waiting.set(i, r); ws.send(JSON.stringify({ id: i, method, params })); });
await send('Page.navigate', { url: pathToFileURL(page).href });
let text = '';
// Up to 540 s, inside ctest's 600: alone it takes under a minute, but swiftshader draws
// every frame on the CPU, and a machine busy with other builds made it over 300 s.
for (let i = 0; i < 1080; ++i) {
  await sleep(500);
  const r = await send('Runtime.evaluate', { expression: "document.getElementById('out') ? document.getElementById('out').textContent : ''" });
  text = (r.result && r.result.result && r.result.result.value) || '';
  if (text && text !== 'pending') break;
}
await finish(/, 0 wrong$/.test(text) ? 0 : 1, text || 'model-viewer did not load the file');
