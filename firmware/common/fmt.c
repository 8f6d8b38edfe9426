#include "fmt.h"

/* Digits by repeated subtraction of powers of ten: at most 9 subtractions a digit, ~0.1 ms for
 * a whole line at 16 MHz, where dividing by 10 (a 32-bit division, ~600 cycles in libgcc) 25
 * times a line took ~1 ms and the MPU-6050 at 1 kHz could not keep up. */
static const uint32_t kPow10[] = {1000000000UL, 100000000UL, 10000000UL, 1000000UL, 100000UL,
                                  10000UL,      1000UL,      100UL,      10UL,      1UL};

uint8_t fmt_u32(char *out, uint32_t v)
{
    uint8_t n = 0;
    for (uint8_t i = 0; i < 10u; ++i) {
        const uint32_t p = kPow10[i];
        char d = '0';
        while (v >= p) {
            v -= p;
            ++d;
        }
        if (d != '0' || n != 0 || i == 9u)
            out[n++] = d;
    }
    return n;
}

uint8_t fmt_i32(char *out, int32_t v)
{
    if (v < 0) {
        out[0] = '-';
        /* The magnitude in unsigned arithmetic: exact for INT32_MIN too. */
        return (uint8_t)(1u + fmt_u32(out + 1, 0u - (uint32_t)v));
    }
    return fmt_u32(out, (uint32_t)v);
}

uint8_t fmt_centi(char *out, int32_t v)
{
    uint8_t n = 0;
    uint32_t m = (uint32_t)v;
    if (v < 0) {
        out[n++] = '-';
        m = 0u - (uint32_t)v;
    }
    char digits[10];
    uint8_t k = fmt_u32(digits, m);
    /* At least three digits, so that 7 prints as 0.07. */
    while (k < 3u) {
        for (uint8_t i = k; i > 0u; --i)
            digits[i] = digits[i - 1u];
        digits[0] = '0';
        ++k;
    }
    for (uint8_t i = 0; i < k; ++i) {
        if (i == k - 2u)
            out[n++] = '.';
        out[n++] = digits[i];
    }
    return n;
}

uint8_t fmt_hex8(char *out, uint8_t v)
{
    static const char digits[] = "0123456789ABCDEF";
    out[0] = digits[v >> 4];
    out[1] = digits[v & 0x0Fu];
    return 2;
}
