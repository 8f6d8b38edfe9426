#include "clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

static volatile uint32_t overflows; /* 65536 ticks = 32.768 ms each */

ISR(TIMER1_OVF_vect)
{
    ++overflows;
}

void clock_init(void)
{
    /* §15.11.1-2 TCCR1A/B: WGM13:0 = 0 (normal mode, counts 0..0xFFFF), CS12:0 = 2
     * (clk/8): 0.5 µs resolution, and a µs count is ticks / 2. */
    TCCR1A = 0;
    TCCR1B = (uint8_t)(1u << CS11);
    TCNT1 = 0;
    /* §15.11.8 TIMSK1: TOIE1, the overflow interrupt that counts the high bits. */
    TIMSK1 = (uint8_t)(1u << TOIE1);
    sei();
}

uint32_t clock_us(void)
{
    uint32_t hi;
    uint16_t lo;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        hi = overflows;
        lo = TCNT1;
        /* An overflow that happened since interrupts were disabled is pending in TOV1 and
         * not yet counted: count it here if the low part already wrapped. */
        if ((TIFR1 & (1u << TOV1)) && lo < 0x8000u)
            ++hi;
    }
    /* (hi * 65536 + lo) / 2, modulo 2^32. */
    return (hi << 15) | (uint32_t)(lo >> 1);
}

void clock_wait_ms(uint16_t ms)
{
    const uint32_t start = clock_us();
    const uint32_t span = (uint32_t)ms * 1000u;
    while ((uint32_t)(clock_us() - start) < span) {
    }
}
