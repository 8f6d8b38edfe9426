#include "clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <util/atomic.h>

static volatile uint32_t overflows; /* 65536 ticks = 32.768 ms each */

ISR(TIMER1_OVF_vect)
{
    ++overflows;
}

/* The compare match only wakes the core (clock_sleep_until). */
ISR(TIMER1_COMPA_vect) {}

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

void clock_idle(void)
{
    /* §10.1 Table 10-1: idle mode stops the CPU only; any interrupt wakes it. The sleep
     * instruction right after sei runs before a pending interrupt is taken (§7.7 "Reset and
     * Interrupt Handling"), so a wake-up that came while setting up is not slept through. */
    set_sleep_mode(SLEEP_MODE_IDLE);
    cli();
    sleep_enable();
    sei();
    sleep_cpu();
    sleep_disable();
}

void clock_sleep_until(uint32_t target_us)
{
    for (;;) {
        const int32_t left = (int32_t)(target_us - clock_us());
        if (left <= 0)
            return;
        /* §15.7 / §15.11.5: a compare match on OCR1A at most 30 ms ahead (60000 ticks of the
         * 65536 the counter holds), its flag cleared first (§15.11.9: written 1). */
        const uint16_t ticks = left > 30000 ? 60000u : (uint16_t)((uint16_t)left * 2u);
        cli();
        OCR1A = (uint16_t)(TCNT1 + ticks);
        TIFR1 = (uint8_t)(1u << OCF1A);
        TIMSK1 |= (uint8_t)(1u << OCIE1A);
        set_sleep_mode(SLEEP_MODE_IDLE);
        sleep_enable();
        sei();
        sleep_cpu();
        sleep_disable();
        TIMSK1 &= (uint8_t)~(1u << OCIE1A);
    }
}

void clock_wait_ms(uint16_t ms)
{
    clock_sleep_until(clock_us() + (uint32_t)ms * 1000u);
}
