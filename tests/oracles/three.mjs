// three.js's conventions (--preset three) against three.js itself: Euler in its six orders
// (three's 'ZYX' is orient's intrinsic ZYX, listed x y z), Quaternion (x y z w) and
// Matrix4.elements (column by column), both ways. three computes in double precision.
//     node three.mjs ORIENT [DIR holding node_modules/three]
// Exits 0 when every comparison holds, 1 otherwise, 77 (CTest's skip) without three.
import { execFileSync } from "node:child_process";
import path from "node:path";
import { pathToFileURL } from "node:url";

const [binary, modules = "."] = process.argv.slice(2);
let THREE;
try {
  THREE = await import(pathToFileURL(path.resolve(modules, "node_modules/three/build/three.module.js")).href);
} catch {
  console.log("skipped: three is not installed; bash scripts/oracles.sh installs it in build/oracles");
  process.exit(77);
}

// Two independent computations in double precision: a few roundings each.
const TOL = 1e-12;
let failures = 0, checks = 0;

function orient(args, rows) {
  const input = rows.map((r) => r.map((v) => String(v)).join(",")).join("\n") + "\n";
  const out = execFileSync(binary, [...args, "--format", "csv"], { input, encoding: "utf8", stdio: "pipe" });
  const got = out.trim().split("\n").map((l) => l.split(",").map(Number));
  if (got.length !== rows.length) throw new Error(`orient ${args.join(" ")}: ${got.length} rows for ${rows.length}`);
  return got;
}

function check(what, got, want, tol = TOL) {
  checks++;
  const err = Math.max(...got.map((g, k) => Math.abs(g - want[k])));
  if (got.length !== want.length || !(err <= tol)) {
    if (++failures <= 20) console.log(`FAIL ${what}: got ${got}, want ${want} (difference ${err})`);
  }
}
const sameRotation = (what, got, want) => {
  const dot = got.reduce((s, g, k) => s + g * want[k], 0);
  check(what, dot < 0 ? got.map((g) => -g) : got, want);
};
const wrap = (a) => a - 2 * Math.PI * Math.round(a / (2 * Math.PI));

// A seeded generator (mulberry32), so that a failure can be repeated.
let seed = 2026;
const random = () => {
  seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
const uniform = (a, b) => a + (b - a) * random();
const h = Math.PI / 2, p = Math.PI;

for (const order of ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]) {
  const args = ["--preset", "three", "--radians", ...(order === "XYZ" ? [] : ["--order", order])];
  // Angles in sequence order: 200 random, then gimbal lock (middle +-90) and half turns.
  const inOrder = Array.from({ length: 200 }, () => [uniform(-p, p), uniform(-h, h), uniform(-p, p)]);
  inOrder.push([0.3, h, 0.2], [0.3, -h, -0.7], [0, h, 0], [1.1, -h, 0], [p, 0, 0], [0, p, 0],
               [0, 0, p], [p, 0, p], [h, p, -h], [-p, h, p]);
  const cases = inOrder.map((a) => { const e = [0, 0, 0]; [...order].forEach((c, k) => { e["XYZ".indexOf(c)] = a[k]; }); return e; });

  const quats = orient(["euler2quat", ...args], cases);
  const mats = orient(["euler2mat", "--4x4", ...args], cases);
  cases.forEach((e, k) => {
    const euler = new THREE.Euler(e[0], e[1], e[2], order);
    const q = new THREE.Quaternion().setFromEuler(euler);
    sameRotation(`euler2quat ${order} ${e}`, quats[k], [q.x, q.y, q.z, q.w]);
    check(`euler2mat ${order} ${e}`, mats[k], new THREE.Matrix4().makeRotationFromEuler(euler).elements);
  });

  // The other way, from random unit quaternions and half turns: three's setFromQuaternion
  // keeps the middle angle within 90 degrees as orient does, so away from gimbal lock the
  // angles are the same; everywhere they are the same rotation.
  const qs = Array.from({ length: 200 }, () => new THREE.Quaternion(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)).normalize());
  for (let k = 0; k < 10; k++) qs.push(new THREE.Quaternion(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), 0).normalize());
  cases.slice(-10).forEach((e) => qs.push(new THREE.Quaternion().setFromEuler(new THREE.Euler(e[0], e[1], e[2], order))));
  const rows = qs.map((q) => [q.x, q.y, q.z, q.w]);
  const angles = orient(["quat2euler", ...args], rows);
  const fromMats = orient(["mat2quat", ...args], qs.map((q) => new THREE.Matrix4().makeRotationFromQuaternion(q).elements));
  qs.forEach((q, k) => {
    const e = angles[k];
    const back = new THREE.Quaternion().setFromEuler(new THREE.Euler(e[0], e[1], e[2], order));
    sameRotation(`quat2euler ${order} ${rows[k]}`, [back.x, back.y, back.z, back.w], rows[k]);
    const theirs = new THREE.Euler().setFromQuaternion(q, order);
    const middle = [theirs.x, theirs.y, theirs.z]["XYZ".indexOf(order[1])];
    if (Math.abs(Math.abs(middle) - h) > 1e-3) {
      check(`quat2euler ${order} ${rows[k]} angles`, [theirs.x, theirs.y, theirs.z].map((t, i) => wrap(e[i] - t)), [0, 0, 0], 1e-12);
    }
    sameRotation(`mat2quat ${order} ${rows[k]}`, fromMats[k], rows[k]);
  });
}

if (failures) {
  console.log(`three: ${failures} of ${checks} comparisons failed`);
  process.exit(1);
}
console.log(`three: all ${checks} comparisons hold`);
