// Builds the explorer into dist/: generates src/rotseq.mjs with
// `rotseq emit js` (the binary in $ROTSEQ_BIN when set, else the CLI built
// in release mode with cargo), writes the example trial (the right hip of
// tests/data/c3d-org-sample03) with `rotseq joint-angles --format json`, and
// bundles the page with esbuild: three.js, KaTeX, its CSS and fonts, all in
// dist/, so the page needs no network access.
//
//   npm --prefix explorer ci && npm --prefix explorer run build
//
// A relative $ROTSEQ_BIN is taken from the directory npm was started in
// (npm runs this script in explorer/).
import { execFileSync } from "node:child_process";
import { copyFileSync, existsSync, mkdirSync, rmSync, writeFileSync } from "node:fs";
import { dirname, isAbsolute, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import * as esbuild from "esbuild";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "..");

/** The rotseq binary: $ROTSEQ_BIN, else target/release/rotseq built now. */
export function rotseqBinary() {
  const env = process.env.ROTSEQ_BIN;
  if (env) {
    const base = process.env.INIT_CWD || process.cwd();
    const bin = isAbsolute(env) ? env : resolve(base, env);
    if (!existsSync(bin)) throw new Error(`ROTSEQ_BIN=${env}: no such file (${bin})`);
    return bin;
  }
  console.log("building the CLI: cargo build --release -p rotseq-cli");
  execFileSync("cargo", ["build", "--release", "-p", "rotseq-cli"], { cwd: root, stdio: "inherit" });
  return join(root, "target", "release", "rotseq");
}

/** The arguments of the example trial: the c3d.org sample's right hip. */
export const TRIAL_ARGS = [
  "joint-angles", join(root, "tests/data/c3d-org-sample03/gait-pig-nz.c3d"),
  "--preset", "pig-right-hip",
  "--proximal", "PELO,PELA,PELL,PELP",
  "--distal", "RFEO,RFEA,RFEL,RFEP",
  "--degrees", "--format", "json",
];

async function main() {
  const t0 = Date.now();
  const bin = rotseqBinary();
  execFileSync(bin, ["emit", "js", "--out", join(here, "src", "rotseq.mjs")], { stdio: "inherit" });
  const dist = join(here, "dist");
  rmSync(dist, { recursive: true, force: true });
  mkdirSync(join(dist, "trials"), { recursive: true });
  const trial = execFileSync(bin, TRIAL_ARGS, { maxBuffer: 1 << 28, stdio: ["ignore", "pipe", "pipe"] });
  writeFileSync(join(dist, "trials", "gait-pig-nz-right-hip.json"), trial);
  await esbuild.build({
    entryPoints: [join(here, "src", "main.js"), join(here, "src", "style.css")],
    bundle: true,
    format: "iife",
    target: "es2020",
    minify: true,
    sourcemap: false,
    outdir: dist,
    loader: { ".woff2": "file", ".woff": "file", ".ttf": "file" },
    assetNames: "fonts/[name]-[hash]",
    logLevel: "warning",
  });
  copyFileSync(join(here, "src", "index.html"), join(dist, "index.html"));
  console.log(`explorer built into ${dist} in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main().catch((e) => {
    console.error(`error: ${e.message}`);
    process.exit(1);
  });
}
