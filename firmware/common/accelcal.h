/* The AccelCal line protocol (docs/firmware.md) and the acquisition loop every part shares:
 *   #accelcal-id part=... range_g=... lsb_per_g=... odr_hz=... filter=... fw=... columns=...
 *   t_us,ex,ey,ez[,temp_c]          one sample: µs (Timer1, wraps at 2^32), raw signed counts
 *   #accelcal-dropped total=N       samples lost so far, when N grew (at most once a second)
 *   #accelcal-error <sentence>      the part is missing or wrong; retried every 2 s
 * Lines end with CR LF. */
#ifndef ACCELCAL_FW_ACCELCAL_H
#define ACCELCAL_FW_ACCELCAL_H

#include <stdint.h>

#define ACCELCAL_FW_VERSION "1.0.0"
#define ACCELCAL_STR_(x) #x
#define ACCELCAL_STR(x) ACCELCAL_STR_(x)

/* One sample as the part gave it. */
struct accelcal_sample
{
    int16_t e[3];       /* raw counts, x y z, right-justified and sign-extended */
    int16_t temp_centi; /* °C × 100 (MPU-6050 only) */
    uint8_t overrun;    /* the part says an unread sample was overwritten */
};

/* The room for an error sentence, NUL included. */
#define ACCELCAL_ERR_SIZE 160

struct accelcal_part
{
    const char *id_line; /* "#accelcal-id ..." without the line end, in RAM */
    uint32_t period_us;  /* the nominal sample period, µs */
    uint8_t has_temp;    /* prints the temp_c column */
    /* Checks the identity and configures the part. 1 on success; 0 with a sentence in err. */
    uint8_t (*setup)(char *err);
    /* 1: a new sample is in s; 0: none ready yet; -1: the bus failed (a sentence in err). */
    int8_t (*poll)(struct accelcal_sample *s, char *err);
};

/* Runs the part for ever: UART, clock and TWI set up, then setup (with its error line and a
 * retry every 2 s), the id line, and samples until the bus fails (then setup again).
 * baud: the UART's bits per second. */
void accelcal_run(const struct accelcal_part *p, uint32_t baud) __attribute__((noreturn));

/* Writes reg = value on the part at I2C address addr. 1 on success; 0 with the bus sentence
 * ("<part> ... stopped answering during configuration") in err. */
uint8_t accelcal_write_checked(uint8_t addr, const char *part, uint8_t reg, uint8_t value,
                               char *err);
/* Reads the part's identity register reg (named reg_name) at addr. 1 if it reads want; 0 with
 * the sentence in err: the bus does not answer, it stopped answering, or another identity (with
 * `hint`: what to check). */
uint8_t accelcal_check_id(uint8_t addr, const char *part, const char *reg_name, uint8_t reg,
                          uint8_t want, const char *hint, char *err);

/* Error sentences shared by the parts; each writes a NUL-terminated sentence into err. */
/* "the I2C bus does not answer (no ACK at 0x68): check VCC, GND, SDA=A4, SCL=A5" */
void accelcal_err_no_ack(char *err, uint8_t addr);
/* "no <part> at I2C address 0x68: <reg_name> (0x75) read 0x72, expected 0x68; <hint>" */
void accelcal_err_wrong_id(char *err, const char *part, uint8_t addr, const char *reg_name,
                           uint8_t reg, uint8_t got, uint8_t want, const char *hint);
/* "<part> at I2C address 0x68 stopped answering during <what>: check the wiring" */
void accelcal_err_bus(char *err, const char *part, uint8_t addr, const char *what);

#endif
