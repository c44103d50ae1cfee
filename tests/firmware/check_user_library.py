"""A user internal action on the robot: user_library.asl, with the
declaration of user_library.asi and the C code of user_library.c compiled
into the image (aslc firmware --interface --lib). The agent's set_motors
calls, seen as the PWM's compare register (left speed in the high half,
right in the low), must be 7 (the distance the C code computed) and then
4 (the failure plan of a call whose out argument did not match).
Usage: check_user_library.py ASLC NODE EMULATE.mjs user_library.asl OUT_DIR"""
import os
import sys

from firmware_run import build_firmware, checker, emulate

START_MS = 2000


check = checker("check_user_library")


def main(aslc, node, script, agent, out_dir):
    here = os.path.dirname(os.path.abspath(agent))
    elf = os.path.join(out_dir, "user_library.elf")
    build_firmware(aslc, agent, elf, ["--interface", os.path.join(here, "user_library.asi"),
                                      "--lib", os.path.join(here, "user_library.c")])
    out = os.path.join(out_dir, "user_library.json")
    r = emulate(node, script, elf, out, START_MS + 100, [1000, START_MS])
    speeds = [v for t, reg, v in r["motor_pwm_writes"] if reg == "cc" and t > START_MS * 1000]
    check(speeds == [7 << 16 | 7, 4 << 16 | 4], f"set_motors {speeds}, not 7 then 4")
    print("a user internal action in C runs in the firmware")


if __name__ == "__main__":
    main(*sys.argv[1:])
