/* The 3pi+ 2040 firmware: waits for button A, calibrates the line sensors
 * by turning over the line, waits for button A again, then runs the agent
 * (built with -DASLC_AGENT=name and its header as "agent.h") until it
 * halts or faults. Between reasoning cycles of an idle agent, and between
 * control steps of the actions, the core sleeps. */
#include "agent.h"
#include "board.h"
#include "chip.h"
#include "cortex_m0plus.h"
#include "firmware.h"
#include "line_sensors.h"

#define GLUE2(a, b) a##b
#define GLUE(a, b) GLUE2(a, b)
#define AGENT_INIT GLUE(ASLC_AGENT, _init)
#define AGENT_STEP GLUE(ASLC_AGENT, _step)

/* -DASLC_PHASE_PINS=0 leaves the phase-marker pins low. */
#ifndef ASLC_PHASE_PINS
#define ASLC_PHASE_PINS 1
#endif

enum {
  IDLE_POLL_US = 1000,   /* an idle agent looks at its percepts again after this */
  BLINK_US = 250000,     /* the LED's half period while waiting for button A */
  DEBOUNCE_US = 10000,   /* Pololu's button debounce */
  CALIBRATION_STEPS = 80 /* the 3pi maze solver's sweep */
};

/* Blinks the LED until button A is pressed and released. */
static void wait_for_button_a(void) {
  uint32_t start = rp2040_time_us();
  while (!board_button_a()) {
    board_set_led(((rp2040_time_us() - start) / BLINK_US) % 2 == 0);
    rp2040_sleep_us(DEBOUNCE_US);
  }
  board_set_led(false);
  while (board_button_a()) rp2040_sleep_us(DEBOUNCE_US);
  rp2040_sleep_us(DEBOUNCE_US);
}

/* Turns right, left and right again over the line (a quarter, a half and
 * a quarter of the sweep) so that each sensor sees white and black. */
static void calibrate(void) {
  for (int step = 0; step < CALIBRATION_STEPS; ++step) {
    int32_t speed = step < CALIBRATION_STEPS / 4 || step >= CALIBRATION_STEPS * 3 / 4 ? 940 : -940;
    board_set_motors(speed, -speed);
    line_sensors_calibrate();
  }
  board_set_motors(0, 0);
}

int main(void) {
  board_init();
  wait_for_button_a();
  calibrate();
  wait_for_button_a();
  AGENT_INIT();
  aslc_status status;
  while ((status = AGENT_STEP()) != ASLC_HALTED && status != ASLC_FAULT) {
    if (status == ASLC_IDLE) rp2040_sleep_us(IDLE_POLL_US);
  }
  if (status == ASLC_FAULT) firmware_fault(FIRMWARE_FAULT_AGENT);
  board_set_motors(0, 0);
  board_set_led(true); /* halted: the LED stays on */
  for (;;) rp2040_sleep_us(1000000);
}

/* There is no console on the robot: .print output goes nowhere. */
void aslc_hook_write(const char *bytes, unsigned length) {
  (void)bytes;
  (void)length;
}

/* Phase n (1..3) holds its pin high; none holds all low. */
void aslc_hook_phase(aslc_phase phase) {
#if ASLC_PHASE_PINS
  const uint32_t pins = 7u << PIN_PHASE_BELIEF_UPDATE;
  SIO_GPIO_OUT_CLR = pins;
  if (phase >= ASLC_PHASE_BELIEF_UPDATE && phase <= ASLC_PHASE_INTENTION) {
    SIO_GPIO_OUT_SET = 1u << (PIN_PHASE_BELIEF_UPDATE + phase - ASLC_PHASE_BELIEF_UPDATE);
  }
#else
  (void)phase;
#endif
}

void aslc_hook_fault(const char *agent, aslc_fault fault) {
  (void)agent;
  (void)fault;
  firmware_fault(FIRMWARE_FAULT_AGENT);
}

/* A goal's failure that no plan handled: the agent goes on without it. */
void aslc_hook_dropped(const char *agent, const char *goal) {
  (void)agent;
  (void)goal;
}

/* The clock: the timer's 64 bits of microseconds since start-up. The
 * board has no calendar, so its epoch is start-up (.date reads
 * 1970-01-01 then). The high word is read around the low one until it
 * holds still. */
uint64_t aslc_hook_clock(void) {
  uint32_t high, low;
  do {
    high = RP_REG(TIMER_TIMERAWH);
    low = RP_REG(TIMER_TIMERAWL);
  } while (high != RP_REG(TIMER_TIMERAWH));
  return (uint64_t)high << 32 | low;
}

/* Every intention waits: the core sleeps until the first wait ends, or
 * for the idle poll's time, after which a percept may have changed. */
void aslc_hook_sleep(uint64_t wake) {
  uint64_t now = aslc_hook_clock();
  if (wake <= now) return;
  rp2040_sleep_us(wake - now < IDLE_POLL_US ? (uint32_t)(wake - now) : IDLE_POLL_US);
}

/* 32 bits of the ring oscillator's jitter, and the time the agent starts. */
uint32_t aslc_hook_random_seed(void) {
  uint32_t seed = 0;
  for (int bit = 0; bit < 32; ++bit) seed = seed << 1 | (RP_REG(ROSC_RANDOMBIT) & 1u);
  return seed ^ rp2040_time_us();
}

/* Waits in a fault: asleep where the timer's interrupt can wake the core,
 * polling the timer inside an exception handler (a HardFault), whose
 * priority keeps every interrupt out. */
static void fault_wait_us(uint32_t us, bool in_handler) {
  if (!in_handler) {
    rp2040_sleep_us(us);
    return;
  }
  uint32_t start = rp2040_time_us();
  while (rp2040_time_us() - start < us) {
  }
}

/* Stops the motors, then blinks `kind` short flashes, a pause, forever.
 * Only the timer's interrupt stays on (it moves nothing), so nothing moves
 * the robot again. */
_Noreturn void firmware_fault(enum firmware_fault_kind kind) {
  m0_irq_disable();
  M0_NVIC_ICER = ~(1u << TIMER_IRQ_0);
  bool in_handler = m0_ipsr() != 0;
  board_set_motors(0, 0);
  board_buzzer(0);
  if (!in_handler) m0_irq_enable();
  for (;;) {
    for (unsigned step = 0; step < 2u * (unsigned)kind + 6u; ++step) {
      board_set_led(step < 2u * (unsigned)kind && step % 2 == 0);
      fault_wait_us(200000, in_handler);
    }
  }
}
