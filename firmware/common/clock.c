#include "clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <util/atomic.h>

/* Timer1 counts F_CPU / 8 = 2 MHz ticks (0.5 µs) from 0 to 1999 and restarts (CTC mode, TOP =
 * OCR1A): one compare-A interrupt a millisecond, counted here. A µs time is ms × 1000 + TCNT1 / 2,
 * modulo 2^32. (A free-running counter extended by its overflow interrupt would do as well on
 * the chip; simavr 1.6 lets TCNT1 read 0 one instruction before it counts the overflow, so a
 * timestamp there came out 32.768 ms early. In CTC mode it reads 2000 then, the right time.) */
#define TICKS_PER_MS 2000u
static volatile uint32_t ms;

ISR(TIMER1_COMPA_vect)
{
    ++ms;
}

void clock_init(void)
{
    /* §15.11.1-2 TCCR1A/B: WGM13:0 = 0100 (CTC, TOP = OCR1A), CS12:0 = 010 (clk/8). */
    TCCR1A = 0;
    TCCR1B = (uint8_t)((1u << WGM12) | (1u << CS11));
    OCR1A = TICKS_PER_MS - 1u;
    TCNT1 = 0;
    /* §15.11.8 TIMSK1: OCIE1A, the millisecond interrupt. */
    TIMSK1 = (uint8_t)(1u << OCIE1A);
    sei();
}

uint32_t clock_us(void)
{
    uint32_t m;
    uint16_t t;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        m = ms;
        t = TCNT1;
        /* A restart since interrupts were disabled is pending in OCF1A and not yet counted:
         * count it if the counter already restarted. */
        if ((TIFR1 & (1u << OCF1A)) && t < TICKS_PER_MS / 2u)
            ++m;
    }
    return m * 1000u + (uint32_t)(t >> 1);
}

void clock_sleep_until(uint32_t target_us)
{
    for (;;) {
        const int32_t left = (int32_t)(target_us - clock_us());
        if (left <= 0)
            return;
        if (left <= 1000)
            continue; /* the last millisecond busy: no tick would wake the core in time */
        /* Idle mode (§10.1 Table 10-1) stops the CPU only; the millisecond tick wakes it. (A
         * compare-B wake-up inside the millisecond would be finer, but simavr 1.6 restarts the
         * CTC period when OCR1B is written, which lost the clock a millisecond now and then.) */
        set_sleep_mode(SLEEP_MODE_IDLE);
        cli();
        sleep_enable();
        sei(); /* sleep right after sei runs before a pending interrupt is taken (§7.7) */
        sleep_cpu();
        sleep_disable();
    }
}

void clock_wait_ms(uint16_t n)
{
    clock_sleep_until(clock_us() + (uint32_t)n * 1000u);
}
