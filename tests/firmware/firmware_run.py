"""Building a test agent's firmware and running it in the emulator
(targets/pololu-3pi-2040/emulate.mjs), for the checks of this folder."""
import json
import os
import subprocess

# The floor the sensor tests show: black over most of the calibration
# sweep (which starts after the first press of A at 1000 ms), then the five
# line sensors at these decay times (µs) before the second press.
CALIBRATION_BLACK = (1100, [1000] * 5)
SENSOR_PATTERN = (1900, [100, 325, 550, 775, 1000])


class Failure(SystemExit):
    pass


def checker(name):
    """check(condition, what): ends the test with "NAME: WHAT" unless CONDITION."""
    def check(condition, what):
        if not condition:
            raise Failure(f"{name}: {what}")
    return check


def build_firmware(aslc, agent, elf, extra=()):
    """aslc firmware AGENT -o ELF (with the options EXTRA), or a Failure with
    its output."""
    os.makedirs(os.path.dirname(elf), exist_ok=True)
    run = subprocess.run([aslc, "firmware", agent, "--board", "pololu-3pi-2040", "-o", elf, *extra],
                         capture_output=True, text=True)
    if run.returncode != 0:
        raise Failure(f"aslc firmware {agent} exited with {run.returncode}:\n{run.stderr}")


def emulate(node, script, elf, out, until_ms, presses, floors=(), battery_raw=0, hardfault_at_ms=None, others=()):
    """The report emulate.mjs writes after UNTIL_MS, with button A pressed
    for 50 ms at each of PRESSES (ms), the line sensors' floor FLOORS
    ([(from_ms, [five decay times])]), the battery's ADC reading, and a
    HardFault entered at HARDFAULT_AT_MS; OTHERS: [(button b or c, at_ms,
    for_ms)]."""
    command = [node, script, elf, "--until-ms", str(until_ms), "--out", out, "--battery-raw", str(battery_raw)]
    if hardfault_at_ms is not None:
        command += ["--hardfault-at", str(hardfault_at_ms)]
    for at in presses:
        command += ["--press-a", f"{at}:50"]
    for button, at, length in others:
        command += [f"--press-{button}", f"{at}:{length}"]
    for from_ms, times in floors:
        command += ["--line-decay-us", f"{from_ms}:{','.join(map(str, times))}"]
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode != 0:
        raise Failure(f"emulate.mjs exited with {run.returncode}:\n{run.stderr}")
    with open(out) as f:
        return json.load(f)
