#!/usr/bin/env bash
# The maze agent on every example maze, on the host and in the emulated
# RP2040: maze time, reasoning cycles, stops, and per phase the average and
# maximum (host ns, emulator cycles), from the runs' --summary files.
#   bench/maze/mazes.sh [BUILD_DIR]     (default: build)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build}
aslc=$build/driver/aslc
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for maze in "$root"/examples/maze/mazes/*.txt; do
  name=$(basename "$maze" .txt)
  for target in host rp2040; do
    ASLC_MAZE_QUIET=1 "$aslc" run "$root/examples/maze/maze.asl" --board pololu-3pi-2040 -w --env maze \
      --maze "$maze" --target "$target" --summary "$out/$name.$target.json" 2>"$out/$name.$target.log" ||
      { cat "$out/$name.$target.log"; exit 1; }
  done
done
node - "$out" <<'JS'
const fs = require('fs');
const dir = process.argv[2];
const names = [...new Set(fs.readdirSync(dir).filter((f) => f.endsWith('.json')).map((f) => f.split('.')[0]))].sort();
const cell = (p) => `${p.avg.toFixed(1)} / ${p.max}`;
console.log('| maze | maze time | reasoning cycles | stops | belief update | plan selection | intention execution |');
console.log('|---|---|---|---|---|---|---|');
for (const name of names) {
  const host = JSON.parse(fs.readFileSync(`${dir}/${name}.host.json`));
  const rp = JSON.parse(fs.readFileSync(`${dir}/${name}.rp2040.json`));
  const same = JSON.stringify(host.path) === JSON.stringify(rp.path) && host.reasoning_cycles === rp.reasoning_cycles;
  const phases = ['belief_update', 'plan_selection', 'intention_execution'];
  console.log(`| ${name} | ${host.sim_time_s} s | ${host.reasoning_cycles}${same ? '' : ' (rp2040 differs!)'} | ` +
              `${host.path.length} | ` + phases.map((k) => `${cell(host.phases[k])} ns, ${cell(rp.phases[k])} cyc`).join(' | ') + ' |');
}
console.log('\navg / max per phase, less the cost of marking a phase; host ns include the clock reads\' jitter.');
JS
