// The three.js row of the convention map (docs/CONVENTIONS.md, "Other
// libraries' conventions"), run against three.js itself by
// scripts/peers/check_peers.py. Reads a JSON list of jobs on stdin,
// {order, x, y, z, m} with m nine row-major entries, and writes a JSON
// list of results: {m: the row-major upper 3x3 of
// Matrix4.makeRotationFromEuler(new Euler(x, y, z, order)), x, y, z:
// Euler.setFromRotationMatrix(M, order) of the job's m}. Matrix4 keeps
// its elements column-major; set() takes them row-major, which is what
// is used here in both directions.
import { Euler, Matrix4, REVISION } from 'three';

let input = '';
process.stdin.setEncoding('utf8');
process.stdin.on('data', (chunk) => { input += chunk; });
process.stdin.on('end', () => {
  const jobs = JSON.parse(input);
  const out = jobs.map(({ order, x, y, z, m }) => {
    const e = new Matrix4().makeRotationFromEuler(new Euler(x, y, z, order)).elements;
    // elements is column-major: entry (r, c) is elements[4 * c + r].
    const built = [];
    for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) built.push(e[4 * c + r]);
    const mat = new Matrix4().set(
      m[0], m[1], m[2], 0,
      m[3], m[4], m[5], 0,
      m[6], m[7], m[8], 0,
      0, 0, 0, 1);
    const got = new Euler().setFromRotationMatrix(mat, order);
    return { m: built, x: got.x, y: got.y, z: got.z };
  });
  process.stdout.write(JSON.stringify({ revision: REVISION, results: out }));
});
