// ARM semihosting: the program asks its host (the emulator's runner, qemu
// -semihosting or a debugger) to do I/O for it. Each call is a `bkpt 0xab`
// with r0 = operation, r1 = parameter block. Without a host, the bkpt
// faults, so these are for emulated or debugged runs only.
#ifndef ASLC_SEMIHOSTING_H
#define ASLC_SEMIHOSTING_H

// Writes len bytes to fd 1 (stdout) or 2 (stderr) of the host.
void aslc_sh_write(int fd, const char* buf, unsigned len);

// Ends the program; the host exits with status.
_Noreturn void aslc_sh_exit(int status);

// Calls function `call_index` of an environment the runner simulates on the
// host (run.mjs --environment), passing `nargs` words and receiving
// `nresults` words; returns the call's result word.
unsigned aslc_sh_environment(unsigned call_index, const unsigned* args, unsigned nargs, unsigned* results,
                             unsigned nresults);

#endif
