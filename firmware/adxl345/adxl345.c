/* AccelCal firmware for the Analog Devices ADXL345 on I²C address 0x53 (ALT ADDRESS low).
 * Reference: ADXL345 data sheet rev. E (DS): "Register Map" Table 19 and "Register
 * Definitions". Build: make (100 Hz, 115200 baud) or make RATE=400 (400 Hz, 1 Mbaud). */
#include "../common/accelcal.h"
#include "../common/twi.h"

#ifndef RATE
#define RATE 100
#endif
#if RATE == 100
/* DS Table 7 (typical current vs data rate): rate code 1010 = 100 Hz output data rate,
 * 50 Hz bandwidth. */
#define BW_RATE_VALUE 0x0Au
#define BAUD 115200UL
#define FILTER "odr2_50hz"
#elif RATE == 400
/* DS Table 7: rate code 1100 = 400 Hz, 200 Hz bandwidth. 34 bytes × 400 /s × 10 bits is
 * 136 kbit/s, more than 115200 carries: 1 Mbaud. */
#define BW_RATE_VALUE 0x0Cu
#define BAUD 1000000UL
#define FILTER "odr2_200hz"
#else
#error "RATE must be 100 or 400 (Hz)"
#endif

#define ADDR 0x53u
#define REG_DEVID 0x00u
#define REG_BW_RATE 0x2Cu
#define REG_POWER_CTL 0x2Du
#define REG_INT_ENABLE 0x2Eu
#define REG_INT_MAP 0x2Fu
#define REG_INT_SOURCE 0x30u
#define REG_DATA_FORMAT 0x31u
#define REG_DATAX0 0x32u /* X0 X1 Y0 Y1 Z0 Z1, little-endian, 6 bytes */
#define REG_FIFO_CTL 0x38u

static const char kPart[] = "ADXL345";

static uint8_t write_checked(uint8_t reg, uint8_t value, char *err)
{
    return accelcal_write_checked(ADDR, kPart, reg, value, err);
}

static uint8_t setup(char *err)
{
    /* DS "Register 0x00—DEVID": a fixed device ID of 0xE5 (octal 345). */
    if (!accelcal_check_id(ADDR, kPart, "DEVID", REG_DEVID, 0xE5u,
                           "check the part and the SDO/ALT ADDRESS pin (low for 0x53)", err))
        return 0;
    /* DS "Register 0x2D—POWER_CTL" = 0x00: standby while the part is configured (the DS
     * recommends configuring in standby; a warm restart may find it measuring). */
    if (!write_checked(REG_POWER_CTL, 0x00u, err))
        return 0;
    /* DS "Register 0x2E—INT_ENABLE" = 0x00: interrupts off while they are mapped (DS
     * "Interrupts": configure functions and mapping before enabling). */
    if (!write_checked(REG_INT_ENABLE, 0x00u, err))
        return 0;
    /* DS "Register 0x31—DATA_FORMAT" = 0x0B: SELF_TEST 0, SPI 0, INT_INVERT 0 (active high),
     * FULL_RES 1 (the resolution stays 4 mg/LSB, 256 LSB/g, at every range: DS Table 1), Justify
     * 0 (right-justified, sign-extended), Range 11 = ±16 g, the widest, so full resolution
     * gives 13 bits and a hard knock on the rail does not clip. */
    if (!write_checked(REG_DATA_FORMAT, 0x0Bu, err))
        return 0;
    /* DS "Register 0x2C—BW_RATE": LOW_POWER 0 (normal power: less noise), the rate code above. */
    if (!write_checked(REG_BW_RATE, BW_RATE_VALUE, err))
        return 0;
    /* DS "Register 0x38—FIFO_CTL" = 0x00: bypass mode; each sample is read as it comes, and
     * INT_SOURCE's Overrun bit says when one was replaced unread. */
    if (!write_checked(REG_FIFO_CTL, 0x00u, err))
        return 0;
    /* DS "Register 0x2F—INT_MAP" = 0x00: every function to INT1 (not needed for polling). */
    if (!write_checked(REG_INT_MAP, 0x00u, err))
        return 0;
    /* DS "Register 0x2E—INT_ENABLE" = 0x80: DATA_READY on INT1 for who wires it; INT_SOURCE
     * shows DATA_READY and Overrun whether or not they are enabled. */
    if (!write_checked(REG_INT_ENABLE, 0x80u, err))
        return 0;
    /* DS "Register 0x2D—POWER_CTL" = 0x08: Measure 1, no link, no auto-sleep, no sleep. */
    if (!write_checked(REG_POWER_CTL, 0x08u, err))
        return 0;
    uint8_t back[2];
    if (twi_read_regs(ADDR, REG_BW_RATE, back, 2) != TWI_OK) {
        accelcal_err_bus(err, kPart, ADDR, "configuration");
        return 0;
    }
    if (back[0] != BW_RATE_VALUE || back[1] != 0x08u) {
        accelcal_err_wrong_id(err, kPart, ADDR, "BW_RATE", REG_BW_RATE, back[0], BW_RATE_VALUE,
                              "the part does not keep its configuration");
        return 0;
    }
    return 1;
}

static int8_t poll(struct accelcal_sample *s, char *err)
{
    uint8_t src;
    /* DS "Register 0x30—INT_SOURCE": DATA_READY (bit 7) while a new sample is unread; Overrun
     * (bit 0) when a sample replaced one that was not read (bypass mode). Both clear when the
     * data registers are read. */
    if (twi_read_regs(ADDR, REG_INT_SOURCE, &src, 1) != TWI_OK) {
        accelcal_err_bus(err, kPart, ADDR, "sampling");
        return -1;
    }
    if (!(src & 0x80u))
        return 0;
    uint8_t b[6];
    /* DS "Registers 0x32 to 0x37": read all six in one burst (multiple-byte read) so no axis
     * comes from the next sample. */
    if (twi_read_regs(ADDR, REG_DATAX0, b, 6) != TWI_OK) {
        accelcal_err_bus(err, kPart, ADDR, "sampling");
        return -1;
    }
    for (uint8_t i = 0; i < 3u; ++i)
        s->e[i] = (int16_t)(((uint16_t)b[2u * i + 1u] << 8) | b[2u * i]);
    s->temp_centi = 0;
    s->overrun = (uint8_t)(src & 0x01u);
    return 1;
}

int main(void)
{
    static const struct accelcal_part part = {
        "#accelcal-id part=adxl345 range_g=16 lsb_per_g=256 odr_hz=" ACCELCAL_STR(
            RATE) " filter=" FILTER " fw=" ACCELCAL_FW_VERSION " columns=t_us,ex,ey,ez",
        1000000UL / RATE,
        0,
        setup,
        poll,
    };
    accelcal_run(&part, BAUD);
}
