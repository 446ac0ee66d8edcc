/* CRC-32C: the SSE4.2 crc32 instruction where the processor has it, else
 * slicing-by-8 (eight bytes per step through eight 256-entry tables, about
 * eight times the byte-wise loop), which depends on neither the host's byte
 * order nor alignment. Both keep the same register, so they agree bit for
 * bit and may even be mixed within one message. */
#include "checksum.h"

#include <string.h>

#define CRC32C_POLY 0x82F63B78u /* 0x1EDC6F41 bit-reversed */

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SK_CRC32C_X86 1
/* Eight bytes per instruction, little-endian as x86 loads them: the byte
 * order the reflected CRC consumes. */
__attribute__((target("sse4.2"))) static uint32_t add_x86(uint32_t r, const unsigned char *p,
                                                          size_t n) {
  uint64_t c = r;
  for (; n >= 8; p += 8, n -= 8) {
    uint64_t v;
    memcpy(&v, p, sizeof v);
    c = __builtin_ia32_crc32di(c, v);
  }
  uint32_t c32 = (uint32_t)c;
  while (n--) c32 = __builtin_ia32_crc32qi(c32, *p++);
  return c32;
}
#endif

void sk_crc32c_begin_portable(sk_crc32c *c) {
  for (uint32_t i = 0; i < 256; i++) {
    uint32_t r = i;
    for (int k = 0; k < 8; k++) r = (r >> 1) ^ (CRC32C_POLY & (0u - (r & 1u)));
    c->table[0][i] = r;
  }
  /* table[s][i]: the CRC of byte i followed by s zero bytes. */
  for (int s = 1; s < 8; s++)
    for (uint32_t i = 0; i < 256; i++)
      c->table[s][i] = (c->table[s - 1][i] >> 8) ^ c->table[0][c->table[s - 1][i] & 0xFFu];
  c->state = 0xFFFFFFFFu;
  c->hardware = 0;
}

void sk_crc32c_begin(sk_crc32c *c) {
#ifdef SK_CRC32C_X86
  if (__builtin_cpu_supports("sse4.2")) {
    c->state = 0xFFFFFFFFu;
    c->hardware = 1;
    return;
  }
#endif
  sk_crc32c_begin_portable(c);
}

static uint32_t add_tables(const uint32_t t[8][256], uint32_t r, const unsigned char *p,
                           size_t n) {
  for (; n >= 8; p += 8, n -= 8) {
    uint32_t lo = r ^ ((uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
                       (uint32_t)p[3] << 24);
    r = t[7][lo & 0xFFu] ^ t[6][(lo >> 8) & 0xFFu] ^ t[5][(lo >> 16) & 0xFFu] ^ t[4][lo >> 24] ^
        t[3][p[4]] ^ t[2][p[5]] ^ t[1][p[6]] ^ t[0][p[7]];
  }
  while (n--) r = (r >> 8) ^ t[0][(r ^ *p++) & 0xFFu];
  return r;
}

void sk_crc32c_add(sk_crc32c *c, const void *data, size_t n) {
  if (n == 0) return;
#ifdef SK_CRC32C_X86
  if (c->hardware) {
    c->state = add_x86(c->state, data, n);
    return;
  }
#endif
  c->state = add_tables((const uint32_t(*)[256])c->table, c->state, data, n);
}

/* Polynomials modulo P in the reflected form (bit 31 is x^0), as zlib's
 * crc32_combine does: feeding the register n zero bits multiplies it by
 * x^n mod P. */
static uint32_t mult_mod_p(uint32_t a, uint32_t b) {
  uint32_t m = 1u << 31, p = 0;
  for (;;) {
    if (a & m) {
      p ^= b;
      if ((a & (m - 1)) == 0) break;
    }
    m >>= 1;
    b = b & 1 ? (b >> 1) ^ CRC32C_POLY : b >> 1;
  }
  return p;
}

void sk_crc32c_add_zeros(sk_crc32c *c, uint64_t n) {
  uint32_t x2k = 1u << 30;    /* x^1 */
  uint32_t op = 1u << 31;     /* x^0 */
  for (int k = 0; k < 3; k++) x2k = mult_mod_p(x2k, x2k); /* x^8: one byte */
  for (; n; n >>= 1) {
    if (n & 1) op = mult_mod_p(x2k, op);
    x2k = mult_mod_p(x2k, x2k);
  }
  c->state = mult_mod_p(op, c->state);
}

uint32_t sk_crc32c_value(const sk_crc32c *c) { return c->state ^ 0xFFFFFFFFu; }
