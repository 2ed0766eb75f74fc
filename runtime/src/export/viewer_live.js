// The live part of the page `reefc watch` serves, after viewer.html's own script: it listens
// to the server's events (GET /events: a `status` event, the JSON of GET /status.json, at
// once and on every change) and fetches each new model (GET /model.glb) into the viewer,
// which keeps the camera where it is. A broken edit shows its diagnostics, each with its
// source line and caret, over the last good model, which stays in view.
(function () {
  'use strict';
  var viewer = window.reefViewer;
  if (!viewer) return;  // no WebGL: the page says so already
  var body = document.body;
  var panel = document.createElement('pre');
  panel.id = 'reef-diagnostics';
  panel.style.cssText = 'position:fixed;left:14px;right:14px;top:40px;margin:0;padding:10px 12px;display:none;' +
    'font:13px/1.4 ui-monospace,monospace;color:#5a0d0d;background:rgba(255,246,246,0.93);' +
    'border:1px solid #d9a0a0;border-radius:6px;white-space:pre-wrap;max-height:60%;overflow:auto;';
  body.appendChild(panel);
  var line = document.createElement('span');
  line.className = 'status';
  line.id = 'reef-live';
  document.getElementById('caption').appendChild(line);

  // The newest model the server has (its serial number) and the one in view.
  var wanted = 0, shown = 0, fetching = false;
  function fetchModel() {
    if (fetching || shown >= wanted) return;
    fetching = true;
    fetch('/model.glb', { cache: 'no-store' }).then(function (r) {
      if (!r.ok) throw new Error('GET /model.glb answered ' + r.status);
      var serial = Number(r.headers.get('X-Reef-Model'));
      return r.arrayBuffer().then(function (bytes) {
        viewer.load(bytes, function (ok) {
          fetching = false;
          if (!ok) return;
          shown = Math.max(shown, serial);
          wanted = Math.max(wanted, serial);
          body.setAttribute('data-reef-model', String(shown));
          fetchModel();
        });
      });
    }).catch(function (e) {
      fetching = false;
      line.textContent = 'cannot fetch the model: ' + e.message;
    });
  }

  function timings(s) {
    var mesh = (s.stages || []).filter(function (x) { return x.stage === 'mesh'; }).pop();
    return mesh ? ', ' + mesh.quality + ' meshed in ' + mesh.seconds.toFixed(2) + ' s' : '';
  }
  function update(s) {
    body.setAttribute('data-reef-spec-state', s.state);
    body.setAttribute('data-reef-revision', String(s.revision));
    // While a save compiles, the last result's diagnostics stay: no flicker at every save.
    if (s.state !== 'compiling') {
      var texts = (s.diagnostics || []).map(function (d) { return d.text; });
      panel.textContent = texts.join('\n');
      panel.style.display = texts.length ? 'block' : 'none';
      panel.style.color = s.state === 'error' ? '#5a0d0d' : '#4a3a00';
    }
    line.textContent = 'revision ' + s.revision + ': ' +
      (s.state === 'compiling' ? (s.meshing === 'load' ? 'loading' : 'meshing at ' + s.meshing) : s.state === 'error' ? 'error, the last good model shown' : 'ok') +
      (s.state === 'ok' ? timings(s) : '');
    if (s.model && s.model.serial > wanted) {
      wanted = s.model.serial;
      fetchModel();
    }
  }
  var events = new EventSource('/events');
  events.addEventListener('status', function (e) { update(JSON.parse(e.data)); });
})();
