// stewartlab's trial viewer (stewartlab.viewer writes it into the page with three.js, its
// OrbitControls and Lut, and dygraphs). Frames as in stewartlab: the base frame with z up; a pose
// q = (X, Y, Z, alpha, beta, gamma) places the plate frame at (X, Y, Z) turned by body-fixed
// X-Y-Z Euler angles, which is three.js's Euler order "XYZ" (R = Rx Ry Rz).
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("trial-data").textContent);

  // Rows of `columns` float64 values, packed little-endian in base64 by stewartlab.viewer.
  function unpack(packed, columns) {
    const bytes = Uint8Array.from(atob(packed), (ch) => ch.charCodeAt(0));
    const values = new Float64Array(bytes.buffer);
    return { values, row: (i) => values.subarray(i * columns, (i + 1) * columns) };
  }
  const t = unpack(data.t, 1).values;
  const qDes = unpack(data.q_des, 6);
  const runs = {};
  for (const name of data.controllers) {
    const r = data.runs[name];
    runs[name] = { samples: r.samples, status: r.status, q: unpack(r.q, 6),
                   force: unpack(r.force, 6), e: unpack(r.e, 3) };
  }
  const vec = (p) => new THREE.Vector3(p[0], p[1], p[2]);
  const basePoints = data.base_points.map(vec);
  const topPoints = data.top_points.map(vec);

  const container = document.getElementById("scene");
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (err) {
    container.innerHTML = '<p id="fatal">This browser cannot draw WebGL: ' + err.message + "</p>";
    throw err;
  }
  renderer.setPixelRatio(window.devicePixelRatio);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  const camera = new THREE.PerspectiveCamera(35, 1, 0.05, 200);
  camera.up.set(0, 0, 1);
  const reach = Math.max(...basePoints.map((p) => Math.hypot(p.x, p.y)));
  const height = data.runs[data.controllers[0]].samples ? qDes.row(0)[2] : 2.0;
  camera.position.set(2.2 * reach, -2.6 * reach, 1.1 * height + reach);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0, 0.55 * height);
  controls.addEventListener("change", render);
  scene.add(new THREE.AmbientLight(0xffffff, 0.65));
  const sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(3, -4, 8);
  scene.add(sun);
  scene.add(new THREE.GridHelper(4 * reach, 16, 0xcccccc, 0xeeeeee).rotateX(Math.PI / 2));

  // A flat polygon through points (in one frame) with its outline.
  function plateShape(points, colour, opacity, dashed) {
    const group = new THREE.Group();
    const shape = new THREE.Shape(points.map((p) => new THREE.Vector2(p.x, p.y)));
    // A see-through fill writes no depth, so that it never hides (or stripes) the solid plate
    // where the two coincide.
    const fill = new THREE.Mesh(new THREE.ShapeGeometry(shape), new THREE.MeshLambertMaterial({
      color: colour, side: THREE.DoubleSide, transparent: opacity < 1, opacity,
      depthWrite: opacity >= 1 }));
    fill.renderOrder = opacity < 1 ? 1 : 0;
    fill.position.z = points[0].z;
    group.add(fill);
    const outline = new THREE.BufferGeometry().setFromPoints([...points, points[0]]);
    const material = dashed
      ? new THREE.LineDashedMaterial({ color: 0x666666, dashSize: 0.08, gapSize: 0.05 })
      : new THREE.LineBasicMaterial({ color: 0x222222 });
    const line = new THREE.Line(outline, material);
    if (dashed) line.computeLineDistances();
    group.add(line);
    return group;
  }
  scene.add(plateShape(basePoints, 0x9e9e9e, 1, false));
  const plate = plateShape(topPoints, 0x2e7d32, 1, false);
  const ghost = plateShape(topPoints, 0x999999, 0.25, true);
  scene.add(plate, ghost);

  // Legs: unit cylinders along y, turned and stretched from base joint to top joint; the colour
  // is the actuator force on a diverging scale, symmetric about zero.
  const lut = new THREE.Lut("cooltowarm", 512);
  lut.setMin(-data.force_limit);
  lut.setMax(data.force_limit);
  const legs = basePoints.map(() => {
    const leg = new THREE.Mesh(new THREE.CylinderGeometry(0.035, 0.035, 1, 12),
                               new THREE.MeshLambertMaterial({ color: 0x888888 }));
    scene.add(leg);
    return leg;
  });
  const stops = [];
  for (let k = 0; k <= 10; k++) {
    stops.push("#" + lut.getColor(data.force_limit * (k / 5 - 1)).getHexString());
  }
  document.querySelector("#scale .bar").style.background =
    "linear-gradient(to right, " + stops.join(", ") + ")";
  document.getElementById("scale-low").textContent = (-data.force_limit / 1e3).toPrecision(3);
  document.getElementById("scale-high").textContent = (data.force_limit / 1e3).toPrecision(3);

  function place(group, q) {
    group.position.set(q[0], q[1], q[2]);
    group.rotation.set(q[3], q[4], q[5], "XYZ");
    group.updateMatrixWorld(true);
  }
  const up = new THREE.Vector3(0, 1, 0);
  function drawnTopJoints() {
    return topPoints.map((a) => plate.localToWorld(a.clone()));
  }

  // The error plot (mm) of the chosen controller, its cursor the selected row.
  function errorRows(name) {
    const run = runs[name];
    const rows = [];
    for (let i = 0; i < run.samples; i++) {
      const e = run.e.row(i);
      rows.push([t[i], 1e3 * e[0], 1e3 * e[1], 1e3 * e[2]]);
    }
    return rows;
  }
  const select = document.getElementById("controller");
  for (const name of data.controllers) {
    const option = document.createElement("option");
    option.value = option.textContent = name;
    select.appendChild(option);
  }
  let controller = data.controllers[0];
  const plot = new Dygraph(document.getElementById("errors"), errorRows(controller), {
    labels: ["t", "e_X", "e_Y", "e_Z"], xlabel: "t (s)", ylabel: "e (mm)", legend: "always",
    labelsDiv: document.getElementById("legend"), colors: ["#0072b2", "#d55e00", "#009e73"],
    strokeWidth: 1.2, highlightCircleSize: 4,
    axes: { x: { valueFormatter: (v) => "t = " + v.toFixed(3) + " s" },
            y: { valueFormatter: (v) => v.toPrecision(3) + " mm" } },
  });

  const slider = document.getElementById("time");
  slider.max = String(data.samples - 1);
  const clock = document.getElementById("clock");
  const status = document.getElementById("status");
  let sample = 0;

  function setSample(i) {
    sample = Math.max(0, Math.min(data.samples - 1, Math.round(i)));
    slider.value = String(sample);
    const run = runs[controller];
    const k = Math.min(sample, run.samples - 1);  // a run that ended early holds its last pose
    place(plate, run.q.row(k));
    place(ghost, qDes.row(sample));
    const joints = drawnTopJoints();
    const force = run.force.row(k);
    legs.forEach((leg, j) => {
      const span = joints[j].clone().sub(basePoints[j]);
      leg.position.copy(basePoints[j]).addScaledVector(span, 0.5);
      leg.scale.set(1, span.length(), 1);
      leg.quaternion.setFromUnitVectors(up, span.normalize());
      leg.material.color.copy(lut.getColor(force[j]));
    });
    clock.textContent = "t = " + t[sample].toFixed(3) + " s";
    status.textContent = sample >= run.samples
      ? "run ended (" + run.status + ") at t = " + t[run.samples - 1].toFixed(3) + " s" : "";
    plot.setSelection(k);
    render();
  }
  function setController(name) {
    controller = name;
    select.value = name;
    plot.updateOptions({ file: errorRows(name) });
    setSample(sample);
  }

  // Playback in simulated time: `speed` seconds of the run per second of the wall clock.
  let playing = false;
  let last = 0;
  let simTime = 0;
  const play = document.getElementById("play");
  const speed = document.getElementById("speed");
  function indexAt(time) {
    let low = 0;
    let high = data.samples - 1;
    while (low < high) {
      const mid = (low + high + 1) >> 1;
      if (t[mid] <= time) low = mid; else high = mid - 1;
    }
    return low;
  }
  function step(now) {
    if (!playing) return;
    simTime += ((now - last) / 1e3) * Number(speed.value);
    last = now;
    if (simTime >= t[data.samples - 1]) {
      simTime = t[data.samples - 1];
      playing = false;
      play.textContent = "play";
    }
    setSample(indexAt(simTime));
    if (playing) requestAnimationFrame(step);
  }
  play.addEventListener("click", () => {
    playing = !playing;
    play.textContent = playing ? "pause" : "play";
    if (playing) {
      if (sample >= data.samples - 1) setSample(0);
      simTime = t[sample];
      last = performance.now();
      requestAnimationFrame(step);
    }
  });
  slider.addEventListener("input", () => setSample(Number(slider.value)));
  select.addEventListener("change", () => setController(select.value));

  function render() {
    renderer.render(scene, camera);
  }
  function resize() {
    const width = container.clientWidth;
    const height = Math.max(container.clientHeight, 300);
    renderer.setSize(width, height);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    render();
  }
  window.addEventListener("resize", resize);
  resize();
  setSample(0);

  // What a test (or a curious user, from the console) can ask of the page.
  window.stewartlabViewer = {
    ready: true,
    samples: data.samples,
    controllers: data.controllers,
    setSample,
    setController,
    time: () => t[sample],
    drawnTopJoints: () => drawnTopJoints().map((p) => [p.x, p.y, p.z]),
  };
})();
