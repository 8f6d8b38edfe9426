#include "accelcal.h"

#include "clock.h"
#include "fmt.h"
#include "twi.h"
#include "uart.h"

#include <string.h>

static char *put(char *p, const char *s)
{
    const size_t n = strlen(s);
    memcpy(p, s, n);
    return p + n;
}

static char *put_hex(char *p, uint8_t v)
{
    p = put(p, "0x");
    return p + fmt_hex8(p, v);
}

void accelcal_err_no_ack(char *err, uint8_t addr)
{
    char *p = put(err, "the I2C bus does not answer (no ACK at ");
    p = put_hex(p, addr);
    p = put(p, "): check VCC, GND, SDA=A4, SCL=A5");
    *p = '\0';
}

void accelcal_err_wrong_id(char *err, const char *part, uint8_t addr, const char *reg_name,
                           uint8_t reg, uint8_t got, uint8_t want, const char *hint)
{
    char *p = put(err, "no ");
    p = put(p, part);
    p = put(p, " at I2C address ");
    p = put_hex(p, addr);
    p = put(p, ": ");
    p = put(p, reg_name);
    p = put(p, " (");
    p = put_hex(p, reg);
    p = put(p, ") read ");
    p = put_hex(p, got);
    p = put(p, ", expected ");
    p = put_hex(p, want);
    p = put(p, "; ");
    p = put(p, hint);
    *p = '\0';
}

uint8_t accelcal_write_checked(uint8_t addr, const char *part, uint8_t reg, uint8_t value,
                               char *err)
{
    if (twi_write_reg(addr, reg, value) == TWI_OK)
        return 1;
    accelcal_err_bus(err, part, addr, "configuration");
    return 0;
}

uint8_t accelcal_check_id(uint8_t addr, const char *part, const char *reg_name, uint8_t reg,
                          uint8_t want, const char *hint, char *err)
{
    uint8_t id = 0;
    const uint8_t r = twi_read_regs(addr, reg, &id, 1);
    if (r == TWI_NO_ACK) {
        accelcal_err_no_ack(err, addr);
        return 0;
    }
    if (r != TWI_OK) {
        accelcal_err_bus(err, part, addr, "identification");
        return 0;
    }
    if (id != want) {
        accelcal_err_wrong_id(err, part, addr, reg_name, reg, id, want, hint);
        return 0;
    }
    return 1;
}

void accelcal_err_bus(char *err, const char *part, uint8_t addr, const char *what)
{
    char *p = put(err, part);
    p = put(p, " at I2C address ");
    p = put_hex(p, addr);
    p = put(p, " stopped answering during ");
    p = put(p, what);
    p = put(p, ": check the wiring");
    *p = '\0';
}

static void print_error(const char *sentence)
{
    uart_write_wait("#accelcal-error ");
    uart_write_wait(sentence);
    uart_write_wait("\r\n");
}

/* Samples lost in a gap of dt µs between two data-ready detections: a gap longer than 1.5
 * periods held round(dt / period) - 1 samples that were never read. */
static uint32_t missed_in_gap(uint32_t dt, uint32_t period)
{
    if (dt < period + period / 2u)
        return 0;
    return (dt + period / 2u) / period - 1u;
}

/* Line budget: "4294967295,-32768,-32768,-32768,-327.68\r\n" is at most 41 bytes, a part
 * without temperature at most 34. One byte is 10 bits on the wire (8N1), so a line is at most
 * 410 bits: 100 Hz needs 41 kbit/s of 115200 (36 %), 1 kHz needs 410 kbit/s of 1 Mbaud (41 %),
 * 400 Hz without temperature 136 kbit/s of 1 Mbaud (14 %). */
#define LINE_MAX 48

void accelcal_run(const struct accelcal_part *p, uint32_t baud)
{
    uart_init(baud);
    clock_init();
    twi_init();
    static char err[ACCELCAL_ERR_SIZE];
    /* The parts need up to 100 ms after power-up before they answer (MPU-6050 product
     * specification §6.3 start-up time; ADXL345 1.1 ms + 1/ODR; LIS3DH 5 ms boot). */
    clock_wait_ms(100);
    uint32_t dropped = 0;          /* samples lost since reset */
    uint32_t dropped_reported = 0; /* the total last printed */
    uint32_t last_report_us = 0;
    for (;;) {
        while (!p->setup(err)) {
            print_error(err);
            clock_wait_ms(2000);
        }
        uart_write_wait(p->id_line);
        uart_write_wait("\r\n");
        uint8_t have_last = 0;
        uint32_t last_us = 0;
        for (;;) {
            /* Asleep until 3/4 of a period after the last sample was found, then polling: the
             * bus is quiet most of the time, and a part whose clock runs up to 25 % fast is
             * still caught before its next sample (a real part's ODR is within ±10 % or
             * better). A sample costs a status read, the burst read and its line, ~0.6 ms at
             * 400 kHz: under the 0.75 ms left at 1 kHz. */
            if (have_last)
                clock_sleep_until(last_us + p->period_us - p->period_us / 4u);
            struct accelcal_sample s;
            /* A sample's time is when the status read that found it ready began: at most one
             * status read (~0.2 ms at 400 kHz) after the part made it. */
            const uint32_t now = clock_us();
            const int8_t r = p->poll(&s, err);
            if (r < 0) {
                print_error(err);
                break;
            }
            if (r > 0) {
                uint32_t missed = have_last ? missed_in_gap(now - last_us, p->period_us) : 0u;
                if (s.overrun && missed == 0u)
                    missed = 1u;
                dropped += missed;
                have_last = 1;
                last_us = now;
                char line[LINE_MAX];
                uint8_t n = fmt_u32(line, now);
                for (uint8_t i = 0; i < 3u; ++i) {
                    line[n++] = ',';
                    n = (uint8_t)(n + fmt_i32(line + n, s.e[i]));
                }
                if (p->has_temp) {
                    line[n++] = ',';
                    n = (uint8_t)(n + fmt_centi(line + n, s.temp_centi));
                }
                line[n++] = '\r';
                line[n++] = '\n';
                if (!uart_try_write(line, n))
                    ++dropped; /* the link is behind: this sample is lost, not torn */
            }
            if (dropped != dropped_reported && (uint32_t)(now - last_report_us) >= 1000000u) {
                char line[LINE_MAX];
                char *q = put(line, "#accelcal-dropped total=");
                q += fmt_u32(q, dropped);
                q = put(q, "\r\n");
                if (uart_try_write(line, (uint8_t)(q - line))) {
                    dropped_reported = dropped;
                    last_report_us = now;
                }
            }
        }
        clock_wait_ms(2000);
    }
}
