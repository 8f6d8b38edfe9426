/* A free-running microsecond clock from Timer1 (ATmega328P datasheet §15 "16-bit
 * Timer/Counter1"). */
#ifndef ACCELCAL_FW_CLOCK_H
#define ACCELCAL_FW_CLOCK_H

#include <stdint.h>

/* Timer1 at F_CPU / 8 = 2 MHz (0.5 µs a tick), restarting every millisecond; its interrupt
 * counts the milliseconds. Enables interrupts. */
void clock_init(void);
/* Microseconds since clock_init, modulo 2^32 (wraps after 71.6 minutes). */
uint32_t clock_us(void);
/* Waits ms milliseconds (by clock_us), asleep. */
void clock_wait_ms(uint16_t ms);
/* Sleeps (idle mode: the TWI, UART and timers go on) until clock_us() has passed target_us
 * (modulo 2^32, at most 2^31 µs ahead), or returns at once if it has. */
void clock_sleep_until(uint32_t target_us);

#endif
