#include "twi.h"

#include "clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <util/twi.h>

/* Status codes of §22.7 Tables 22-2 (master transmitter) and 22-3 (master receiver), as named
 * by avr-libc's <util/twi.h>. */

void twi_init(void)
{
    /* §22.5.2: SCL = F_CPU / (16 + 2 * TWBR * prescaler). Prescaler 1 (TWPS = 0) and
     * TWBR = 12 give 16 MHz / 40 = 400 kHz. */
    TWSR = 0;
    TWBR = (uint8_t)((F_CPU / 400000UL - 16u) / 2u);
    /* Arduino boards have 10 kΩ pull-ups on most breakout boards; the weak internal ones
     * (PORTC4/5) help a bare part. §14.2.1: PORTxn = 1 on an input enables the pull-up. */
    PORTC |= (uint8_t)((1u << PORTC4) | (1u << PORTC5));
    TWCR = (uint8_t)(1u << TWEN);
}

/* Set by the TWI interrupt when the hardware finished a step (TWINT rose). The interrupt
 * only reports: it turns itself off without clearing TWINT (writing 0 to TWINT does nothing,
 * §22.9.2), and the next step clears TWINT as usual. Waiting on this flag rather than polling
 * TWINT also works in simavr 1.6, which leaves TWINT set after software writes 1 to it. */
static volatile uint8_t twi_done;

ISR(TWI_vect)
{
    TWCR = (uint8_t)(TWCR & ~((1u << TWIE) | (1u << TWINT)));
    twi_done = 1;
}

/* Starts a step: TWCR gets TWINT (clears it: the hardware goes on), TWEN, TWIE and `bits`. */
static void twi_go(uint8_t bits)
{
    twi_done = 0;
    TWCR = (uint8_t)((1u << TWINT) | (1u << TWEN) | (1u << TWIE) | bits);
}

/* Waits, asleep, for the step to finish; 0 if the bus did not move in 10 ms (~400 byte times
 * at 400 kHz: a stuck bus or a part holding SCL low). */
static uint8_t twi_wait(void)
{
    const uint32_t start = clock_us();
    while (!twi_done) {
        if ((uint32_t)(clock_us() - start) > 10000u) {
            TWCR = (uint8_t)(TWCR & ~((1u << TWIE) | (1u << TWINT)));
            return 0;
        }
        /* Asleep until the TWI interrupt (or the millisecond tick): the flag is tested with
         * interrupts off, so an interrupt that came after the test above cannot be slept
         * through (sleep right after sei runs before it is taken, §7.7). */
        set_sleep_mode(SLEEP_MODE_IDLE);
        cli();
        if (!twi_done) {
            sleep_enable();
            sei();
            sleep_cpu();
            sleep_disable();
        }
        sei();
    }
    return 1;
}

static uint8_t twi_start(uint8_t sla, uint8_t want)
{
    twi_go((uint8_t)(1u << TWSTA));
    if (!twi_wait())
        return TWI_BUS_ERR;
    const uint8_t st = TW_STATUS;
    if (st != TW_START && st != TW_REP_START)
        return TWI_BUS_ERR;
    TWDR = sla;
    twi_go(0);
    if (!twi_wait())
        return TWI_BUS_ERR;
    const uint8_t got = TW_STATUS;
    if (got == want)
        return TWI_OK;
    /* simavr 1.6 (Debian's) reports an acknowledged SLA+W as 0x28 (data ACK) instead of 0x18;
     * both mean the address was acknowledged, and real hardware never reports 0x28 here. */
    if (want == TW_MT_SLA_ACK && got == TW_MT_DATA_ACK)
        return TWI_OK;
    if (want == TW_MT_SLA_ACK && got == TW_MT_DATA_NACK)
        return TWI_NO_ACK; /* the same quirk for a NACKed SLA+W */
    return (got == TW_MT_SLA_NACK || got == TW_MR_SLA_NACK) ? TWI_NO_ACK : TWI_BUS_ERR;
}

static void twi_stop(void)
{
    TWCR = (uint8_t)((1u << TWINT) | (1u << TWSTO) | (1u << TWEN));
    /* TWSTO clears itself once the STOP is on the bus (§22.9.2); the next START waits. */
    for (uint16_t i = 0; i < 25000u && (TWCR & (1u << TWSTO)); ++i) {
    }
}

static uint8_t twi_send(uint8_t byte)
{
    TWDR = byte;
    twi_go(0);
    if (!twi_wait())
        return TWI_BUS_ERR;
    return TW_STATUS == TW_MT_DATA_ACK ? TWI_OK : TWI_BUS_ERR;
}

uint8_t twi_write_reg(uint8_t addr, uint8_t reg, uint8_t value)
{
    uint8_t r = twi_start((uint8_t)(addr << 1), TW_MT_SLA_ACK);
    if (r == TWI_OK)
        r = twi_send(reg);
    if (r == TWI_OK)
        r = twi_send(value);
    twi_stop();
    return r;
}

uint8_t twi_read_regs(uint8_t addr, uint8_t reg, uint8_t *buf, uint8_t n)
{
    uint8_t r = twi_start((uint8_t)(addr << 1), TW_MT_SLA_ACK);
    if (r == TWI_OK)
        r = twi_send(reg);
    if (r == TWI_OK)
        r = twi_start((uint8_t)((addr << 1) | 1u), TW_MR_SLA_ACK);
    for (uint8_t i = 0; r == TWI_OK && i < n; ++i) {
        const uint8_t last = (uint8_t)(i + 1u == n);
        /* TWEA: ACK every byte but the last, which is NACKed to end the read (§22.7.2). */
        twi_go(last ? 0u : (uint8_t)(1u << TWEA));
        if (!twi_wait()) {
            r = TWI_BUS_ERR;
            break;
        }
        if (TW_STATUS != (last ? TW_MR_DATA_NACK : TW_MR_DATA_ACK)) {
            r = TWI_BUS_ERR;
            break;
        }
        buf[i] = TWDR;
    }
    twi_stop();
    return r;
}
