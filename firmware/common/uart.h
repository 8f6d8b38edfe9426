/* UART0 transmitter with a ring buffer drained by the UDRE interrupt (ATmega328P datasheet
 * §19 "USART0"). 8N1, U2X on. Lines are queued whole or not at all, so a full buffer drops a
 * sample instead of tearing a line. */
#ifndef ACCELCAL_FW_UART_H
#define ACCELCAL_FW_UART_H

#include <stdint.h>

/* baud: bits per second; with U2X the divisor is F_CPU / (8 * baud) - 1 (§19.3.1 Table 19-1). */
void uart_init(uint32_t baud);
/* Queues len bytes if all fit; returns 1 if queued, 0 if the buffer had no room (nothing
 * queued). */
uint8_t uart_try_write(const char *s, uint8_t len);
/* Queues a NUL-terminated string, waiting for room as long as it takes. */
void uart_write_wait(const char *s);
/* Waits until every queued byte has left the shift register. */
void uart_flush(void);

#endif
