/* RP2040 register addresses and fields the firmware uses (RP2040
 * datasheet; section numbers beside each block). Peripherals on the APB
 * and AHB have atomic aliases: +0x2000 sets the bits written, +0x3000
 * clears them (2.1.2). */
#ifndef ASLC_RP2040_REGS_H
#define ASLC_RP2040_REGS_H

#include <stdint.h>

#define RP_REG(address) (*(volatile uint32_t *)(address))
#define RP_SET(address) RP_REG((address) + 0x2000u)
#define RP_CLR(address) RP_REG((address) + 0x3000u)

/* 2.14 Subsystem resets. One bit per block in RESET, RESET_DONE. */
#define RESETS_RESET 0x4000c000u
#define RESETS_RESET_DONE 0x4000c008u
enum {
  RESET_ADC = 1u << 0, RESET_IO_BANK0 = 1u << 5, RESET_IO_QSPI = 1u << 6, RESET_PADS_BANK0 = 1u << 8,
  RESET_PADS_QSPI = 1u << 9, RESET_PLL_SYS = 1u << 12, RESET_PLL_USB = 1u << 13, RESET_PWM = 1u << 14,
  RESET_RTC = 1u << 15, RESET_SPI0 = 1u << 16, RESET_SPI1 = 1u << 17, RESET_SYSCFG = 1u << 18,
  RESET_TIMER = 1u << 21, RESET_UART0 = 1u << 22, RESET_UART1 = 1u << 23, RESET_USBCTRL = 1u << 24,
  RESET_ALL = 0x01ffffffu
};

/* 2.15.7 Clocks. */
#define CLK_REF_CTRL 0x40008030u
#define CLK_REF_DIV 0x40008034u
#define CLK_REF_SELECTED 0x40008038u
#define CLK_SYS_CTRL 0x4000803cu
#define CLK_SYS_DIV 0x40008040u
#define CLK_SYS_SELECTED 0x40008044u
#define CLK_PERI_CTRL 0x40008048u
#define CLK_ADC_CTRL 0x40008060u
#define CLK_ADC_DIV 0x40008064u
#define CLK_ADC_SELECTED 0x40008068u
#define CLK_SYS_RESUS_CTRL 0x40008078u
#define CLK_CTRL_ENABLE (1u << 11) /* clk_peri, clk_adc: the generator runs */
#define CLK_DIV_1 (1u << 8)        /* divisor 1.0: INT is bits 31:8 */

/* 2.16.7 Crystal oscillator. */
#define XOSC_CTRL 0x40024000u
#define XOSC_STATUS 0x40024004u
#define XOSC_STARTUP 0x4002400cu
#define XOSC_FREQ_RANGE_1_15MHZ 0xaa0u
#define XOSC_ENABLE (0xfabu << 12)
#define XOSC_STATUS_STABLE (1u << 31)

/* 2.18.4 PLLs: PLL_SYS, and PLL_USB 0x4000 above it. */
#define PLL_SYS 0x40028000u
#define PLL_USB 0x4002c000u
#define PLL_CS 0x0u
#define PLL_PWR 0x4u
#define PLL_FBDIV_INT 0x8u
#define PLL_PRIM 0xcu
#define PLL_CS_LOCK (1u << 31)
#define PLL_PWR_PD (1u << 0)
#define PLL_PWR_POSTDIVPD (1u << 3)
#define PLL_PWR_VCOPD (1u << 5)

/* 4.7.6 Watchdog: its tick generator clocks the timer. */
#define WATCHDOG_TICK 0x4005802cu
#define WATCHDOG_TICK_ENABLE (1u << 9)

/* 2.17.8 Ring oscillator: a random bit, for seeds. */
#define ROSC_RANDOMBIT 0x4006001cu

/* 4.6.5 Timer (1 MHz once the tick runs). */
#define TIMER_ALARM0 0x40054010u
#define TIMER_ARMED 0x40054020u
#define TIMER_TIMERAWH 0x40054024u /* the high word, not latched: read it around the low one */
#define TIMER_TIMERAWL 0x40054028u
#define TIMER_INTR 0x40054034u
#define TIMER_INTE 0x40054038u
#define TIMER_IRQ_0 0 /* NVIC interrupt of ALARM0 (2.3.2) */

/* 2.19.6 GPIO: IO_BANK0 (function, overrides), PADS_BANK0 (electrical). */
#define IO_GPIO_CTRL(pin) (0x40014004u + 8u * (pin))
#define IO_CTRL_OEOVER_DISABLE (2u << 12)
#define IO_CTRL_OEOVER_MASK (3u << 12)
enum { FUNC_SPI = 1, FUNC_UART = 2, FUNC_I2C = 3, FUNC_PWM = 4, FUNC_SIO = 5, FUNC_NULL = 0x1f };
/* GPIO interrupts to core 0: 8 pins per register, 4 bits per pin. Edge
 * bits latch in INTR (raw, whether enabled or not) and are cleared by
 * writing 1. */
#define IO_INTR(pin) (0x400140f0u + 4u * ((pin) / 8u))
#define IO_PROC0_INTE(pin) (0x40014100u + 4u * ((pin) / 8u))
#define IO_PROC0_INTS(pin) (0x40014120u + 4u * ((pin) / 8u))
#define IO_IRQ_EDGE_LOW(pin) (0x4u << (4u * ((pin) % 8u)))
#define IO_IRQ_BANK0 13 /* NVIC interrupt of the GPIO bank (2.3.2) */
#define PADS_GPIO(pin) (0x4001c004u + 4u * (pin))
#define PAD_PDE (1u << 2)
#define PAD_PUE (1u << 3)
#define PAD_DRIVE_4MA (1u << 4)
#define PAD_IE (1u << 6)
#define PAD_OD (1u << 7)

/* 2.19.6.2 The QSPI pins: the flash's chip select (QSPI_SS), which the
 * BOOTSEL button pulls low. */
#define IO_QSPI_SS_CTRL 0x4001800cu
#define PADS_QSPI_SS 0x40020018u

/* 2.3.1.7 SIO: single-cycle GPIO access. GPIO_HI_IN: the QSPI pins (bit 1: SS). */
#define SIO_GPIO_HI_IN RP_REG(0xd0000008u)
#define SIO_GPIO_IN RP_REG(0xd0000004u)
#define SIO_GPIO_OUT_SET RP_REG(0xd0000014u)
#define SIO_GPIO_OUT_CLR RP_REG(0xd0000018u)
#define SIO_GPIO_OE_SET RP_REG(0xd0000024u)
#define SIO_GPIO_OE_CLR RP_REG(0xd0000028u)

/* 4.5.3 PWM: slice n's registers at 0x14 * n. */
#define PWM_CSR(slice) (0x40050000u + 0x14u * (slice))
#define PWM_DIV(slice) (0x40050004u + 0x14u * (slice))
#define PWM_CC(slice) (0x4005000cu + 0x14u * (slice))
#define PWM_TOP(slice) (0x40050010u + 0x14u * (slice))
#define PWM_CSR_EN (1u << 0)

/* 4.9.6 ADC. */
#define ADC_CS 0x4004c000u
#define ADC_RESULT 0x4004c004u
#define ADC_CS_EN (1u << 0)
#define ADC_CS_START_ONCE (1u << 2)
#define ADC_CS_READY (1u << 8)
#define ADC_CS_AINSEL_SHIFT 12

#endif
