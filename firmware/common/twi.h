/* TWI (I²C) master, one step at a time, the TWI interrupt reporting each step (ATmega328P datasheet
 * §22 "2-wire Serial Interface"). */
#ifndef ACCELCAL_FW_TWI_H
#define ACCELCAL_FW_TWI_H

#include <stdint.h>

enum twi_result {
    TWI_OK = 0,
    TWI_NO_ACK = 1,  /* the address was not acknowledged: nobody at that address */
    TWI_BUS_ERR = 2, /* a data byte was not acknowledged, or the bus did not move in time */
};

/* SCL = 400 kHz (fast mode, which all three parts support). */
void twi_init(void);
/* Writes one register: START, SLA+W, reg, value, STOP. addr: the 7-bit address. */
uint8_t twi_write_reg(uint8_t addr, uint8_t reg, uint8_t value);
/* Reads n >= 1 consecutive bytes from reg on: START, SLA+W, reg, repeated START, SLA+R, n bytes
 * (ACK but the last), STOP. The part must auto-increment its register pointer (the caller sets
 * whatever sub-address bit the part needs for that). */
uint8_t twi_read_regs(uint8_t addr, uint8_t reg, uint8_t *buf, uint8_t n);

#endif
