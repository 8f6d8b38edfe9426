/* AccelCal firmware for the InvenSense MPU-6050 on I²C address 0x68 (AD0 low).
 * References: "MPU-6000 and MPU-6050 Register Map and Descriptions" rev. 4.2 (RM) and
 * "MPU-6000 and MPU-6050 Product Specification" rev. 3.4 (PS).
 * Build: make (100 Hz, 115200 baud) or make RATE=1000 (1 kHz, 1 Mbaud). */
#include "../common/accelcal.h"
#include "../common/clock.h"
#include "../common/twi.h"

#include <avr/io.h>

#ifndef RATE
#define RATE 100
#endif
#if RATE == 100
/* RM §4.2 SMPLRT_DIV: sample rate = gyroscope output rate / (1 + SMPLRT_DIV); the gyroscope
 * output rate is 1 kHz with the DLPF on (DLPF_CFG 1..6), so 9 gives 100 Hz. */
#define SMPLRT_DIV_VALUE 9u
#define BAUD 115200UL
#elif RATE == 1000
#define SMPLRT_DIV_VALUE 0u /* 1 kHz / (1 + 0) */
#define BAUD 1000000UL      /* 41 bytes × 1000 /s × 10 bits = 410 kbit/s: 115200 is too slow */
#else
#error "RATE must be 100 or 1000 (Hz)"
#endif

#define ADDR 0x68u
#define REG_SMPLRT_DIV 0x19u
#define REG_CONFIG 0x1Au
#define REG_GYRO_CONFIG 0x1Bu
#define REG_ACCEL_CONFIG 0x1Cu
#define REG_INT_PIN_CFG 0x37u
#define REG_INT_ENABLE 0x38u
#define REG_INT_STATUS 0x3Au
#define REG_ACCEL_XOUT_H 0x3Bu /* then Y, Z and TEMP_OUT, big-endian, 8 bytes */
#define REG_PWR_MGMT_1 0x6Bu
#define REG_WHO_AM_I 0x75u

static const char kPart[] = "MPU-6050";

static uint8_t write_checked(uint8_t reg, uint8_t value, char *err)
{
    return accelcal_write_checked(ADDR, kPart, reg, value, err);
}

static uint8_t setup(char *err)
{
    /* RM §4.32 WHO_AM_I: bits 6:1 of the address, 0x68, whatever AD0 is. Clones that answer
     * 0x70, 0x72 or 0x98 are other parts (MPU-6500, MPU-9250...) with other register maps. */
    if (!accelcal_check_id(ADDR, kPart, "WHO_AM_I", REG_WHO_AM_I, 0x68u,
                           "check the part and the AD0 pin", err))
        return 0;
    /* RM §4.28 PWR_MGMT_1 = 0x80: DEVICE_RESET, every register to its reset value (a warm
     * restart of the Arduino leaves the part as the last run configured it). */
    if (!write_checked(REG_PWR_MGMT_1, 0x80u, err))
        return 0;
    clock_wait_ms(100); /* RM §4.28 and PS §6.3: the reset takes up to 100 ms */
    /* RM §4.28 PWR_MGMT_1 = 0x01: SLEEP = 0 (it resets to 1, 0x40: asleep, outputs 0),
     * CYCLE = 0, TEMP_DIS = 0 (the temperature is read), CLKSEL = 1, the X gyroscope's PLL,
     * which the RM recommends over the 8 MHz internal oscillator for stability. */
    if (!write_checked(REG_PWR_MGMT_1, 0x01u, err))
        return 0;
    /* RM §4.3 CONFIG = 0x02: EXT_SYNC_SET = 0 (no FSYNC), DLPF_CFG = 2: accelerometer
     * bandwidth 94 Hz, delay 3.0 ms (RM §4.3 table), the filter AccelCal's mpu6050 preset
     * assumes; any DLPF_CFG 1..6 makes the gyroscope output rate 1 kHz, which SMPLRT_DIV
     * divides. (At 100 Hz the band reaches past Nyquist; the rail's motion is under 10 Hz and
     * static windows are averaged, so the aliased noise only adds to the measured noise.) */
    if (!write_checked(REG_CONFIG, 0x02u, err))
        return 0;
    /* RM §4.2 SMPLRT_DIV (value above, with its reason). */
    if (!write_checked(REG_SMPLRT_DIV, SMPLRT_DIV_VALUE, err))
        return 0;
    /* RM §4.4 GYRO_CONFIG = 0x00: FS_SEL = 0 (±250 °/s), no self-test; the gyroscope is not
     * read, but its reset value is written so the state is known. */
    if (!write_checked(REG_GYRO_CONFIG, 0x00u, err))
        return 0;
    /* RM §4.5 ACCEL_CONFIG = 0x00: AFS_SEL = 0, ±2 g, 16384 LSB/g (PS Table 6.2), no
     * self-test. */
    if (!write_checked(REG_ACCEL_CONFIG, 0x00u, err))
        return 0;
    /* RM §4.15 INT_PIN_CFG = 0x00: INT active high, push-pull, 50 µs pulse, INT_RD_CLEAR = 0:
     * the status bits clear only when INT_STATUS is read, which is what the poll below does. */
    if (!write_checked(REG_INT_PIN_CFG, 0x00u, err))
        return 0;
    /* RM §4.16 INT_ENABLE = 0x01: DATA_RDY_EN, a data-ready event at each sample (and on the
     * INT pin for who wires it). */
    if (!write_checked(REG_INT_ENABLE, 0x01u, err))
        return 0;
    /* Read back what was written: a part that acknowledges but does not keep its registers
     * (a clone, a brown-out) is reported instead of streaming the wrong scale. */
    uint8_t back[4];
    if (twi_read_regs(ADDR, REG_SMPLRT_DIV, back, 4) != TWI_OK) {
        accelcal_err_bus(err, kPart, ADDR, "configuration");
        return 0;
    }
    if (back[0] != SMPLRT_DIV_VALUE || back[1] != 0x02u || back[3] != 0x00u) {
        accelcal_err_wrong_id(err, kPart, ADDR, "SMPLRT_DIV", REG_SMPLRT_DIV, back[0],
                              SMPLRT_DIV_VALUE, "the part does not keep its configuration");
        return 0;
    }
    uint8_t status;
    (void)twi_read_regs(ADDR, REG_INT_STATUS, &status, 1); /* clears a stale DATA_RDY */
    return 1;
}

static int8_t poll(struct accelcal_sample *s, char *err)
{
    uint8_t status;
    /* RM §4.17 INT_STATUS: DATA_RDY_INT (bit 0) is set at each new sample and cleared by this
     * read. The MPU-6050 has no overrun flag outside its FIFO: a missed sample shows as a gap
     * in the timestamps, which accelcal_run counts. */
    if (twi_read_regs(ADDR, REG_INT_STATUS, &status, 1) != TWI_OK) {
        accelcal_err_bus(err, kPart, ADDR, "sampling");
        return -1;
    }
    if (!(status & 0x01u))
        return 0;
    uint8_t b[8];
    /* RM §4.17-4.18: ACCEL_XOUT_H..ACCEL_ZOUT_L and TEMP_OUT_H/L, big-endian, read in one burst
     * so the axes come from one sample (the part latches them per burst read). */
    if (twi_read_regs(ADDR, REG_ACCEL_XOUT_H, b, 8) != TWI_OK) {
        accelcal_err_bus(err, kPart, ADDR, "sampling");
        return -1;
    }
    for (uint8_t i = 0; i < 3u; ++i)
        s->e[i] = (int16_t)(((uint16_t)b[2u * i] << 8) | b[2u * i + 1u]);
    const int16_t raw_t = (int16_t)(((uint16_t)b[6] << 8) | b[7]);
    /* RM §4.18: °C = TEMP_OUT / 340 + 36.53; in centi-degrees round(TEMP_OUT × 5 / 17) + 3653. */
    const int32_t scaled = (int32_t)raw_t * 5;
    s->temp_centi = (int16_t)((scaled >= 0 ? scaled + 8 : scaled - 8) / 17 + 3653);
    s->overrun = 0;
    return 1;
}

int main(void)
{
    static const struct accelcal_part part = {
        "#accelcal-id part=mpu6050 range_g=2 lsb_per_g=16384 odr_hz=" ACCELCAL_STR(
            RATE) " filter=dlpf2_94hz fw=" ACCELCAL_FW_VERSION " columns=t_us,ex,ey,ez,temp_c",
        1000000UL / RATE,
        1,
        setup,
        poll,
    };
    accelcal_run(&part, BAUD);
}
