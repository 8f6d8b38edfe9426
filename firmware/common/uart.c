#include "uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>

/* 256 bytes: an 8-bit index wraps by itself. At 100 Hz a line is <= 40 bytes and leaves in
 * 3.5 ms at 115200 baud; the buffer holds six lines of backlog (the id line is ~130 bytes). */
#define TX_SIZE 256u
static volatile char tx_buf[TX_SIZE];
static volatile uint8_t tx_head; /* next byte written by the main loop */
static volatile uint8_t tx_tail; /* next byte sent by the interrupt */

void uart_init(uint32_t baud)
{
    /* §19.10.2 UCSR0A: U2X0 = 1 halves the divider, so 115200 baud has an error of 2.1 %
     * instead of -3.5 % (Table 19-12, 16 MHz: UBRR 16 with U2X), and 1 Mbaud is exact
     * (UBRR 1). U2X is set before UBRR so the rate is computed with it. */
    UCSR0A = (uint8_t)(1u << U2X0);
    const uint16_t ubrr = (uint16_t)((F_CPU / 4u / baud - 1u) / 2u);
    UBRR0H = (uint8_t)(ubrr >> 8);
    UBRR0L = (uint8_t)ubrr;
    /* §19.10.4 UCSR0C: asynchronous, no parity, 1 stop bit, 8 data bits (UCSZ01:0 = 3). */
    UCSR0C = (uint8_t)((1u << UCSZ01) | (1u << UCSZ00));
    /* §19.10.3 UCSR0B: transmitter on; the UDRE interrupt is enabled when bytes are queued. */
    UCSR0B = (uint8_t)(1u << TXEN0);
}

ISR(USART_UDRE_vect)
{
    if (tx_tail == tx_head) {
        UCSR0B &= (uint8_t) ~(1u << UDRIE0); /* empty: stop until the next byte is queued */
        return;
    }
    UDR0 = tx_buf[tx_tail];
    tx_tail = (uint8_t)(tx_tail + 1u);
}

static uint8_t tx_free(void)
{
    /* One slot stays empty to tell a full buffer from an empty one. */
    return (uint8_t)(TX_SIZE - 1u - (uint8_t)(tx_head - tx_tail));
}

uint8_t uart_try_write(const char *s, uint8_t len)
{
    if (tx_free() < len)
        return 0;
    uint8_t h = tx_head;
    for (uint8_t i = 0; i < len; ++i) {
        tx_buf[h] = s[i];
        h = (uint8_t)(h + 1u);
    }
    tx_head = h;
    UCSR0B |= (uint8_t)(1u << UDRIE0);
    return 1;
}

void uart_write_wait(const char *s)
{
    while (*s) {
        while (tx_free() == 0) {
        }
        tx_buf[tx_head] = *s++;
        tx_head = (uint8_t)(tx_head + 1u);
        UCSR0B |= (uint8_t)(1u << UDRIE0);
    }
}

void uart_flush(void)
{
    while (tx_head != tx_tail) {
    }
}
