/* A free-running microsecond clock from Timer1 (ATmega328P datasheet §15 "16-bit
 * Timer/Counter1"). */
#ifndef ACCELCAL_FW_CLOCK_H
#define ACCELCAL_FW_CLOCK_H

#include <stdint.h>

/* Timer1 in normal mode at F_CPU / 8 = 2 MHz (0.5 µs a tick); its overflow interrupt extends
 * it. Enables interrupts. */
void clock_init(void);
/* Microseconds since clock_init, modulo 2^32 (wraps after 71.6 minutes). */
uint32_t clock_us(void);
/* Busy-waits ms milliseconds (by clock_us). */
void clock_wait_ms(uint16_t ms);

#endif
