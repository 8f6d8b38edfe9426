/* Number formatting into a caller's buffer, without printf (which costs ~1.5 kB of flash and
 * is slow on an 8-bit core). Each returns the number of characters written (no NUL). */
#ifndef ACCELCAL_FW_FMT_H
#define ACCELCAL_FW_FMT_H

#include <stdint.h>

/* Decimal, 1..10 characters. */
uint8_t fmt_u32(char *out, uint32_t v);
/* Decimal with a '-' when negative, 1..11 characters. */
uint8_t fmt_i32(char *out, int32_t v);
/* v / 100 with two decimals ("-12.05", "0.07"), for centi-units. */
uint8_t fmt_centi(char *out, int32_t v);
/* Two hexadecimal digits, upper case ("0x" not included). */
uint8_t fmt_hex8(char *out, uint8_t v);

#endif
