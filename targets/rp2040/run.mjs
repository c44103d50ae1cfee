#!/usr/bin/env node
// Runs a bare-metal Thumb program (an ELF linked with rp2040.ld) in the
// rp2040js RP2040 emulator, with semihosting I/O and per-phase cycle counts.
//   node run.mjs ELF [--max-cycles N] [--phases OUT.json] [--environment PROGRAM]
//                    [--profile OUT.json] [--own-cycles FUNCTION,...] [--step FUNCTION]
// Exit status: the program's own (semihosting exit), 2 usage or bad ELF,
// 124 --max-cycles reached, 125 the program did something the emulator
// cannot run (see docs/targets.md).
import { spawn } from 'node:child_process';
import { readFileSync, writeFileSync, writeSync } from 'node:fs';
import { createInterface } from 'node:readline';
import { RP2040 } from 'rp2040js';
import { loadIntoFlash } from './elf.mjs';

const EXIT_USAGE = 2;
const EXIT_TIMEOUT = 124;
const EXIT_FAULT = 125;

const FLASH = 0x10000000;
const BKPT_SEMIHOSTING = 0xbeab; // bkpt 0xab
const SYS_WRITE = 0x05;
const SYS_EXIT = 0x18;
const SYS_EXIT_EXTENDED = 0x20;
const SYS_ENVIRONMENT = 0x100; // the first operation ARM leaves to applications
const STATS_HANDLE = 3; // our file descriptor 3 if it is open, else stderr
const ADP_STOPPED_APPLICATION_EXIT = 0x20026;

// The phase marker (phase.h): 4 cycles of set-up, then a store to SIO
// INTERP1_BASE2 that costs 1 cycle. We see the store with the cycle count
// before it, so a phase runs from 1 cycle after its marker's store to 4
// cycles before the next marker's store.
const PHASE_REGISTER = 0xd0; // offset in SIO
const MARK_SETUP_CYCLES = 4;
const MARK_STORE_CYCLES = 1;

const hex = (n) => '0x' + (n >>> 0).toString(16);

// Ends the run with an exit status and a message for stderr.
class Stop extends Error {
  constructor(status, message) {
    super(message ?? '');
    this.status = status;
  }
}

function parseArgs(argv) {
  const usage =
    'usage: run.mjs ELF [--max-cycles N] [--phases OUT.json] [--environment PROGRAM] [--profile OUT.json] [--own-cycles FUNCTION,...] [--step FUNCTION]';
  const options = { elf: null, maxCycles: Infinity, phases: null, environment: null, profile: null, ownCycles: null, step: null };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--max-cycles' && /^[0-9]+$/.test(argv[i + 1] ?? '')) options.maxCycles = Number(argv[++i]);
    else if (arg === '--phases' && argv[i + 1] !== undefined) options.phases = argv[++i];
    else if (arg === '--environment' && argv[i + 1] !== undefined) options.environment = argv[++i];
    else if (arg === '--profile' && argv[i + 1] !== undefined) options.profile = argv[++i];
    else if (arg === '--own-cycles' && argv[i + 1] !== undefined) options.ownCycles = argv[++i].split(',').filter((n) => n);
    else if (arg === '--step' && argv[i + 1] !== undefined) options.step = argv[++i];
    else if (!arg.startsWith('-') && options.elf === null) options.elf = arg;
    else throw new Stop(EXIT_USAGE, `bad argument '${arg}'\n${usage}`);
  }
  if (options.elf === null) throw new Stop(EXIT_USAGE, usage);
  return options;
}

// Copies the ELF's loadable segments to flash at their load addresses;
// .data's image is among them, crt0 copies it to RAM.
function loadElf(mcu, path) {
  let bytes;
  try {
    bytes = readFileSync(path);
  } catch (e) {
    throw new Stop(EXIT_USAGE, `cannot read ${path}: ${e.message}`);
  }
  try {
    loadIntoFlash(mcu, bytes);
  } catch (e) {
    throw new Stop(EXIT_USAGE, `${path}: ${e.message}`);
  }
}

// The addresses of the ELF's function symbols named in `names` (the Thumb
// bit cleared); a name the ELF does not define is left out.
function functionAddresses(path, names) {
  const bytes = readFileSync(path);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const [shoff, shentsize, shnum] = [view.getUint32(32, true), view.getUint16(46, true), view.getUint16(48, true)];
  const section = (i) => {
    const at = (field) => view.getUint32(shoff + i * shentsize + field, true);
    return { type: at(4), offset: at(16), size: at(20), link: at(24), entsize: at(36) };
  };
  const wanted = new Set(names);
  const addresses = new Set();
  for (let i = 0; i < shnum; i++) {
    const symtab = section(i);
    if (symtab.type !== 2) continue; // SHT_SYMTAB
    const strtab = section(symtab.link);
    for (let at = symtab.offset; at + 16 <= symtab.offset + symtab.size; at += symtab.entsize || 16) {
      const info = bytes[at + 12];
      if ((info & 0xf) !== 2) continue; // STT_FUNC
      let end = strtab.offset + view.getUint32(at, true);
      const start = end;
      while (bytes[end] !== 0) end++;
      if (wanted.has(bytes.toString('latin1', start, end))) addresses.add(view.getUint32(at + 4, true) & ~1);
    }
  }
  return addresses;
}

// --own-cycles: per phase, the most cycles one entry spent in its own code,
// outside the calls of the named functions (what a static bound that leaves
// their bodies out bounds). A call is left from its first instruction until
// control returns to its caller's lr. With --step, also the deepest the
// object's own code takes the stack below sp at the step function's entry
// (what the static stack bound bounds: named functions' frames left out).
class OwnCycles {
  constructor(addresses, stepAddress) {
    this.addresses = addresses;
    this.inside = null; // { returnTo, sp } while in a named function
    this.phase = 0;
    this.cycles = 0;
    this.max = new Map();
    this.stepAddress = stepAddress;
    this.step = null; // { returnTo, sp } while in the step function
    this.maxStack = 0;
  }
  // Before an instruction at `pc` runs.
  enter(core, pc) {
    if (this.inside === null && this.addresses.has(pc)) {
      this.inside = { returnTo: core.LR & ~1, sp: core.SP >>> 0 };
    }
    if (this.step === null && pc === this.stepAddress) this.step = { returnTo: core.LR & ~1, sp: core.SP >>> 0 };
    return this.inside === null;
  }
  // After it ran, `cycles` cycles long, in `phase` (the phase it ran in),
  // with `own` what enter() said.
  after(core, own, cycles, phase) {
    if (phase !== this.phase) {
      if (this.phase !== 0) this.max.set(this.phase, Math.max(this.max.get(this.phase) ?? 0, this.cycles));
      this.phase = phase;
      this.cycles = 0;
    }
    if (own && phase !== 0) this.cycles += cycles;
    if (own && this.step) this.maxStack = Math.max(this.maxStack, this.step.sp - (core.SP >>> 0));
    if (this.inside && (core.PC & ~1) === this.inside.returnTo && core.SP >>> 0 >= this.inside.sp) this.inside = null;
    if (this.step && (core.PC & ~1) === this.step.returnTo && core.SP >>> 0 >= this.step.sp) this.step = null;
  }
  finish() {
    this.after({ PC: 0, SP: 0, LR: 0 }, false, 0, 0);
  }
}

// Per phase id: times entered and total, minimum, maximum cycles.
class Phases {
  constructor() {
    this.stats = new Map();
    this.current = 0; // 0: no phase
    this.start = 0;
  }
  mark(next, storeCycle) {
    this.end(storeCycle - MARK_SETUP_CYCLES);
    this.current = next;
    this.start = storeCycle + MARK_STORE_CYCLES;
  }
  end(cycle) {
    if (this.current === 0) return;
    const cycles = cycle - this.start;
    const s = this.stats.get(this.current) ?? { entered: 0, total_cycles: 0, min_cycles: cycles, max_cycles: 0 };
    s.entered++;
    s.total_cycles += cycles;
    s.min_cycles = Math.min(s.min_cycles, cycles);
    s.max_cycles = Math.max(s.max_cycles, cycles);
    this.stats.set(this.current, s);
    this.current = 0;
  }
  toJSON() {
    const ids = [...this.stats.keys()].sort((a, b) => a - b);
    return Object.fromEntries(ids.map((id) => [String(id), this.stats.get(id)]));
  }
}

// An environment simulated on the host: a program that answers one line
// per call, "CALL ARG..." -> "RESULT OUT...", all words unsigned decimal
// (the protocol of the environment server aslc generates).
class Environment {
  constructor(program) {
    this.pending = []; // callbacks waiting for their reply line, oldest first
    this.child = spawn(program, [], { stdio: ['pipe', 'pipe', 'inherit'] });
    this.failure = null;
    const fail = (why) => {
      this.failure ??= new Stop(EXIT_FAULT, why);
      for (const waiter of this.pending.splice(0)) waiter.reject(this.failure);
    };
    this.exited = new Promise((resolve) => {
      this.child.on('exit', (code, signal) => {
        fail(`the environment program ended (${signal ?? 'status ' + code}) while the agent was running`);
        resolve(code);
      });
    });
    this.child.on('error', (e) => fail(`cannot run the environment program ${program}: ${e.message}`));
    this.child.stdin.on('error', () => {}); // a dead child is reported through 'exit'
    createInterface({ input: this.child.stdout }).on('line', (line) => this.pending.shift()?.resolve(line));
  }
  call(words) {
    if (this.failure) return Promise.reject(this.failure);
    return new Promise((resolve, reject) => {
      this.pending.push({ resolve, reject });
      this.child.stdin.write(words.join(' ') + '\n');
    });
  }
  // Lets the program finish (its output files written) before we exit.
  async close() {
    this.child.stdin.end();
    await this.exited;
  }
}

// Writes guest output to one of our streams; handle 3 falls back to stderr
// where nobody opened our descriptor 3.
function writeStream(handle, bytes) {
  if (handle === STATS_HANDLE) {
    try {
      writeSync(STATS_HANDLE, bytes);
      return true;
    } catch {
      handle = 2;
    }
  }
  const stream = { 1: process.stdout, 2: process.stderr }[handle];
  if (!stream) return false;
  stream.write(bytes);
  return true;
}

async function run(options) {
  const mcu = new RP2040(); // starts with flash erased to 0xff
  const { core, clock } = mcu;
  const phases = new Phases();
  const environment = options.environment ? new Environment(options.environment) : null;
  let environmentCall = null; // a SYS_ENVIRONMENT call the loop answers after its instruction
  const profile = options.profile ? {} : null;
  let own = null; // --own-cycles, once the ELF is loaded
  let result = null; // a Stop once the run is over
  const finish = (status, message) => {
    result ??= new Stop(status, message);
  };

  // rp2040js only logs what it cannot emulate (an unimplemented instruction
  // is skipped, a bad address reads 0xffffffff): make any warning fatal.
  // A few peripherals call console.warn/console.error directly.
  // One instruction may log several lines: collect them, stop after it.
  const logged = [];
  const fault = (...what) => logged.push(what.join(' '));
  const log = (name, msg) => fault(`[${name}]`, msg);
  mcu.logger = { debug() {}, info() {}, warn: log, error: log };
  console.warn = console.error = fault;

  // bkpt and udf both land here; only bkpt 0xab is a semihosting call.
  mcu.onBreak = (code) => {
    const pc = (core.PC & ~1) - 2; // rp2040js may leave the Thumb bit set in PC
    if (mcu.readUint16(pc) !== BKPT_SEMIHOSTING) {
      return finish(EXIT_FAULT, `breakpoint or undefined instruction (${hex(code)}) at pc ${hex(pc)}`);
    }
    const [op, block] = [core.registers[0], core.registers[1]];
    const word = (i) => mcu.readUint32(block + 4 * i);
    if (op === SYS_WRITE) {
      const [handle, buf, len] = [word(0), word(1), word(2)];
      const bytes = Buffer.alloc(len);
      for (let i = 0; i < len; i++) bytes[i] = mcu.readUint8(buf + i);
      if (!writeStream(handle, bytes)) return finish(EXIT_FAULT, `semihosting write to unknown handle ${handle}`);
      core.registers[0] = 0; // bytes not written
    } else if (op === SYS_ENVIRONMENT) {
      if (!environment) return finish(EXIT_FAULT, `environment call at pc ${hex(pc)}, but no --environment program`);
      const [call, nargs, args, nresults, results] = [word(0), word(1), word(2), word(3), word(4)];
      const words = [call];
      for (let i = 0; i < nargs; i++) words.push(mcu.readUint32(args + 4 * i));
      environmentCall = { words, nresults, results };
    } else if (op === SYS_EXIT || op === SYS_EXIT_EXTENDED) {
      // AArch32 SYS_EXIT passes the reason in r1 and no status.
      const [reason, status] = op === SYS_EXIT ? [block, 0] : [word(0), word(1)];
      phases.end(core.cycles);
      finish(reason === ADP_STOPPED_APPLICATION_EXIT ? status & 0xff : 1, null);
    } else {
      finish(EXIT_FAULT, `unsupported semihosting operation ${hex(op)} at pc ${hex(pc)}`);
    }
  };

  // Phase markers: watch stores to the marker's SIO register.
  const sioWrite = mcu.sio.writeUint32.bind(mcu.sio);
  mcu.sio.writeUint32 = (offset, value) => {
    if (offset === PHASE_REGISTER) phases.mark(value, core.cycles);
    sioWrite(offset, value);
  };

  // Silicon's RAM starts with garbage; a pattern shows a missing .bss clear.
  mcu.sram.fill(0xa5);
  loadElf(mcu, options.elf);
  if (options.ownCycles) {
    const [step] = options.step ? [...functionAddresses(options.elf, [options.step])] : [];
    if (options.step && step === undefined) throw new Stop(EXIT_USAGE, `${options.elf}: no function ${options.step}`);
    own = new OwnCycles(functionAddresses(options.elf, options.ownCycles), step ?? null);
  }
  core.VTOR = FLASH; // no boot ROM, no boot2: start from our vector table
  core.reset();
  const reset = mcu.readUint32(FLASH + 4);
  if (!(reset & 1) || reset < FLASH || reset >= FLASH + mcu.flash.length) {
    throw new Stop(EXIT_USAGE, `${options.elf}: no vector table at ${hex(FLASH)} (reset vector ${hex(reset)})`);
  }

  // Time advances by each instruction's cycles at clk_sys; asleep (WFI/WFE),
  // the core skips to the next timer event and those cycles count too.
  while (result === null) {
    const nanosPerCycle = 1e9 / mcu.clkSys;
    if (core.waiting) {
      if (!clock.nextAlarm) {
        finish(EXIT_FAULT, `the core sleeps with no event to wake it (pc ${hex(core.PC)})`);
        break;
      }
      const nanos = clock.nanosToNextAlarm;
      clock.tick(nanos);
      core.cycles += Math.ceil(nanos / nanosPerCycle);
    } else if (own) {
      const [counted, phase] = [own.enter(core, core.PC & ~1), phases.current];
      const cycles = core.executeInstruction();
      clock.tick(cycles * nanosPerCycle);
      own.after(core, counted, cycles, phase);
    } else if (profile) {
      // Cycles per instruction address, per phase (0: outside the phases).
      const [pc, before, phase] = [core.PC >>> 0, core.cycles, phases.current];
      clock.tick(core.executeInstruction() * nanosPerCycle);
      const counts = (profile[phase] ??= new Map());
      counts.set(pc, (counts.get(pc) ?? 0) + core.cycles - before);
    } else {
      clock.tick(core.executeInstruction() * nanosPerCycle);
    }
    if (environmentCall) {
      const { words, nresults, results } = environmentCall;
      environmentCall = null;
      let reply;
      try {
        reply = (await environment.call(words)).trim().split(/ +/).map(Number);
      } catch (e) {
        if (!(e instanceof Stop)) throw e;
        result = e;
        break;
      }
      if (reply.length !== 1 + nresults || reply.some((w) => !Number.isInteger(w))) {
        finish(EXIT_FAULT, `the environment program answered '${reply.join(' ')}' to call ${words.join(' ')}`);
      } else {
        core.registers[0] = reply[0] >>> 0;
        for (let i = 0; i < nresults; i++) mcu.writeUint32(results + 4 * i, reply[1 + i] >>> 0);
      }
    }
    // A fault wins over an exit in the same instruction (say, a bad block).
    if (logged.length) {
      result = new Stop(EXIT_FAULT, `emulator fault at cycle ${core.cycles}:\n  ${logged.join('\n  ')}`);
    } else if (core.cycles > options.maxCycles && result === null) {
      finish(EXIT_TIMEOUT, `stopped at pc ${hex(core.PC)} after ${core.cycles} cycles (--max-cycles ${options.maxCycles})`);
    }
  }

  if (environment) await environment.close();
  if (profile) {
    const byPhase = Object.fromEntries(
      Object.entries(profile).map(([phase, counts]) => [phase, Object.fromEntries([...counts].map(([pc, n]) => [hex(pc), n]))]));
    try {
      writeFileSync(options.profile, JSON.stringify(byPhase) + '\n');
    } catch (e) {
      throw new Stop(EXIT_USAGE, `cannot write ${options.profile}: ${e.message}`);
    }
  }
  if (options.phases) {
    const markerCycles = MARK_SETUP_CYCLES + MARK_STORE_CYCLES;
    const report = { exit_status: result.status, cycles: core.cycles, marker_cycles: markerCycles, phases };
    if (own) {
      own.finish();
      report.own_max_cycles = Object.fromEntries([...own.max].sort((a, b) => a[0] - b[0]).map(([id, n]) => [String(id), n]));
      if (options.step) report.own_max_stack = own.maxStack;
    }
    try {
      writeFileSync(options.phases, JSON.stringify(report, null, 2) + '\n');
    } catch (e) {
      throw new Stop(EXIT_USAGE, `cannot write ${options.phases}: ${e.message}`);
    }
  }
  return result;
}

// Exits through process.exitCode, not process.exit(), so that the guest's
// output still in the stdout/stderr pipes is flushed first.
try {
  const result = await run(parseArgs(process.argv.slice(2)));
  if (result.message) process.stderr.write(`run.mjs: ${result.message}\n`);
  process.exitCode = result.status;
} catch (e) {
  const stop = e instanceof Stop ? e : new Stop(EXIT_FAULT, `internal error: ${e.stack ?? e}`);
  process.stderr.write(`run.mjs: ${stop.message}\n`);
  process.exitCode = stop.status;
}
