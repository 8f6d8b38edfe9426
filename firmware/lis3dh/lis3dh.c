/* AccelCal firmware for the ST LIS3DH on I²C address 0x18 (SDO/SA0 low).
 * Reference: LIS3DH data sheet DocID17530 rev. 2 (DS), §7 "Register mapping" Table 17 and §8
 * "Register description". 100 Hz, high-resolution (12-bit), ±2 g, 115200 baud. */
#include "../common/accelcal.h"
#include "../common/twi.h"

#define ADDR 0x18u
#define REG_WHO_AM_I 0x0Fu
#define REG_CTRL_REG1 0x20u
#define REG_CTRL_REG2 0x21u
#define REG_CTRL_REG3 0x22u
#define REG_CTRL_REG4 0x23u
#define REG_CTRL_REG5 0x24u
#define REG_STATUS_REG 0x27u
#define REG_OUT_X_L 0x28u /* X_L X_H Y_L Y_H Z_L Z_H, little-endian, left-justified */
/* DS §6.1.1: in a multiple-byte I²C read, the MSB of the sub-address asks the part to
 * increment the register address after each byte. */
#define AUTO_INCREMENT 0x80u

static const char kPart[] = "LIS3DH";

static uint8_t write_checked(uint8_t reg, uint8_t value, char *err)
{
    return accelcal_write_checked(ADDR, kPart, reg, value, err);
}

static uint8_t setup(char *err)
{
    /* DS §8.6 WHO_AM_I: 0x33. (The LIS2DH12 answers 0x33 too and is register-compatible.) */
    if (!accelcal_check_id(ADDR, kPart, "WHO_AM_I", REG_WHO_AM_I, 0x33u,
                           "check the part and the SDO/SA0 pin (low for 0x18)", err))
        return 0;
    /* DS §8.8 CTRL_REG1 = 0x57: ODR3:0 = 0101 (100 Hz, DS Table 25), LPen = 0 (with HR = 1
     * below: high-resolution mode, DS Table 10), Zen = Yen = Xen = 1. */
    if (!write_checked(REG_CTRL_REG1, 0x57u, err))
        return 0;
    /* DS §8.9 CTRL_REG2 = 0x00: the high-pass filter bypassed: the calibration needs the
     * static (gravity) component. It is the reset value, written for a warm restart. */
    if (!write_checked(REG_CTRL_REG2, 0x00u, err))
        return 0;
    /* DS §8.10 CTRL_REG3 = 0x10: I1_ZYXDA, data-ready on INT1 for who wires it. */
    if (!write_checked(REG_CTRL_REG3, 0x10u, err))
        return 0;
    /* DS §8.11 CTRL_REG4 = 0x88: BDU = 1 (the output registers are not updated until both
     * bytes of an axis are read, so an axis never mixes two samples), BLE = 0 (low byte at the
     * lower address), FS1:0 = 00 (±2 g: 1 mg/digit in high-resolution mode, DS Table 4),
     * HR = 1 (12 bits), ST = 00 (no self-test), SIM = 0. */
    if (!write_checked(REG_CTRL_REG4, 0x88u, err))
        return 0;
    /* DS §8.12 CTRL_REG5 = 0x00: FIFO off (bypass), no latched interrupts. */
    if (!write_checked(REG_CTRL_REG5, 0x00u, err))
        return 0;
    uint8_t back[4];
    if (twi_read_regs(ADDR, (uint8_t)(REG_CTRL_REG1 | AUTO_INCREMENT), back, 4) != TWI_OK) {
        accelcal_err_bus(err, kPart, ADDR, "configuration");
        return 0;
    }
    if (back[0] != 0x57u || back[3] != 0x88u) {
        accelcal_err_wrong_id(err, kPart, ADDR, "CTRL_REG4", REG_CTRL_REG4, back[3], 0x88u,
                              "the part does not keep its configuration");
        return 0;
    }
    return 1;
}

static int8_t poll(struct accelcal_sample *s, char *err)
{
    uint8_t status;
    /* DS §8.16 STATUS_REG: ZYXDA (bit 3) a new sample of all three axes; ZYXOR (bit 7) one was
     * overwritten before it was read. Both clear when the output registers are read. */
    if (twi_read_regs(ADDR, REG_STATUS_REG, &status, 1) != TWI_OK) {
        accelcal_err_bus(err, kPart, ADDR, "sampling");
        return -1;
    }
    if (!(status & 0x08u))
        return 0;
    uint8_t b[6];
    if (twi_read_regs(ADDR, (uint8_t)(REG_OUT_X_L | AUTO_INCREMENT), b, 6) != TWI_OK) {
        accelcal_err_bus(err, kPart, ADDR, "sampling");
        return -1;
    }
    for (uint8_t i = 0; i < 3u; ++i) {
        /* DS §3.2.1: the 12-bit value is left-justified in 16 bits: an arithmetic shift by 4
         * gives the signed count, 1 mg each at ±2 g (1000 per g). */
        const int16_t left = (int16_t)(((uint16_t)b[2u * i + 1u] << 8) | b[2u * i]);
        s->e[i] = (int16_t)(left >> 4);
    }
    s->temp_centi = 0;
    s->overrun = (uint8_t)((status & 0x80u) ? 1u : 0u);
    return 1;
}

int main(void)
{
    static const struct accelcal_part part = {
        "#accelcal-id part=lis3dh range_g=2 lsb_per_g=1000 odr_hz=100 filter=hr_odr2_50hz "
        "fw=" ACCELCAL_FW_VERSION " columns=t_us,ex,ey,ez",
        10000UL,
        0,
        setup,
        poll,
    };
    accelcal_run(&part, 115200UL);
}
