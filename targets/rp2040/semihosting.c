#include "semihosting.h"

enum {
  SYS_WRITE = 0x05,          // block: handle, buffer, length
  SYS_EXIT_EXTENDED = 0x20,  // block: reason, status
  SYS_ENVIRONMENT = 0x100,   // block: call, argument count, arguments, result count, results
  ADP_Stopped_ApplicationExit = 0x20026,
};

static int call(int op, const void* block) {
  register int r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = block;
  // "memory": the host reads the block (and the buffer it points to).
  __asm__ volatile("bkpt 0xab" : "+l"(r0) : "l"(r1) : "memory");
  return r0;
}

// The handles are fixed (1, 2) instead of opened with SYS_OPEN(":tt"): the
// runner maps them to its own stdout and stderr.
void aslc_sh_write(int fd, const char* buf, unsigned len) {
  const unsigned block[3] = {(unsigned)fd, (unsigned)buf, len};
  call(SYS_WRITE, block);
}

// On AArch32, plain SYS_EXIT (0x18) takes only a reason, no status: the
// extended call carries both (qemu implements it too).
_Noreturn void aslc_sh_exit(int status) {
  const unsigned block[2] = {ADP_Stopped_ApplicationExit, (unsigned)status};
  call(SYS_EXIT_EXTENDED, block);
  for (;;) {
  }
}

// 0x100 is the first of the operations ARM leaves to applications.
unsigned aslc_sh_environment(unsigned call_index, const unsigned* args, unsigned nargs, unsigned* results,
                             unsigned nresults) {
  const unsigned block[5] = {call_index, nargs, (unsigned)args, nresults, (unsigned)results};
  return (unsigned)call(SYS_ENVIRONMENT, block);
}
