#include "fmt.h"

uint8_t fmt_u32(char *out, uint32_t v)
{
    char tmp[10];
    uint8_t n = 0;
    do {
        tmp[n++] = (char)('0' + (uint8_t)(v % 10u));
        v /= 10u;
    } while (v != 0u);
    for (uint8_t i = 0; i < n; ++i)
        out[i] = tmp[n - 1u - i];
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
    n = (uint8_t)(n + fmt_u32(out + n, m / 100u));
    out[n++] = '.';
    out[n++] = (char)('0' + (uint8_t)(m / 10u % 10u));
    out[n++] = (char)('0' + (uint8_t)(m % 10u));
    return n;
}

uint8_t fmt_hex8(char *out, uint8_t v)
{
    static const char digits[] = "0123456789ABCDEF";
    out[0] = digits[v >> 4];
    out[1] = digits[v & 0x0Fu];
    return 2;
}
