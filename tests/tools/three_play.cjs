// Plays an animated Reef .glb in three.js (Debian's libjs-three, r111) under Node, as a
// viewer would: every animation loads, and at every frame time of every animation exactly
// one mesh of each flipbook item is visible, dequantised (KHR_mesh_quantization) to a
// creature's size in metres.
//   node three_play.cjs FILE.glb [THREE_DIR]
const fs = require('fs'), vm = require('vm');
const dir = process.argv[3] || '/usr/share/javascript/three';
global.window = global; global.self = global;
// The plain (non-module) builds attach to a global THREE.
vm.runInThisContext(fs.readFileSync(dir + '/three.min.js', 'utf8').replace(/typeof exports/g, '"undefined"').replace(/typeof define/g, '"undefined"'));
vm.runInThisContext(fs.readFileSync(dir + '/examples/js/loaders/GLTFLoader.js', 'utf8'));
const buf = fs.readFileSync(process.argv[2]);
const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength);
new THREE.GLTFLoader().parse(ab, '', (gltf) => {
  if (gltf.animations.length < 2) { console.error('expected an animation per phase and one for the whole'); process.exit(1); }
  const items = gltf.scene.children;
  for (const clip of gltf.animations) {
    const mixer = new THREE.AnimationMixer(gltf.scene);
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce);
    action.clampWhenFinished = true;
    action.play();
    const times = clip.tracks[0].times;
    for (const t of times) {
      mixer.setTime(t);
      gltf.scene.updateMatrixWorld(true);
      for (const item of items) {
        let shown = 0;
        let size = 0;
        // Hidden is scale 0; shown is the mesh node's own scale (1, or its dequantisation's).
        // Read from the matrix: newer three.js decomposes a singular one to scale 1.
        item.traverse(o => {
          const e = o.matrixWorld.elements;
          if (!o.isMesh || !(Math.hypot(e[0], e[1], e[2]) > 0)) return;
          ++shown;
          o.geometry.computeBoundingBox();
          size = o.geometry.boundingBox.clone().applyMatrix4(o.matrixWorld).getSize(new THREE.Vector3()).length();
        });
        if (shown !== 1) { console.error(`${clip.name} at ${t} s: ${shown} meshes of ${item.name} visible, expected 1`); process.exit(1); }
        if (!(size > 0.005 && size < 2)) { console.error(`${clip.name} at ${t} s: ${item.name} is ${size} m across`); process.exit(1); }
      }
    }
    console.log(`${clip.name}: ${clip.duration.toFixed(3)} s, ${times.length} frames, one mesh per item at each, creature-sized`);
  }
}, (e) => { console.error('three.js could not load it:', e); process.exit(1); });
