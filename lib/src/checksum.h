/* Private: CRC-32C (Castagnoli), the checksum of the grid file.
 *
 * Reflected polynomial 0x82F63B78, initial value and final XOR 0xFFFFFFFF
 * (the CRC of iSCSI, ext4 and SSE4.2's crc32 instruction); the CRC of the
 * ASCII bytes "123456789" is 0xE3069283. On x86-64 processors with SSE4.2
 * the instruction computes it; elsewhere slicing-by-8 does, from tables in
 * the caller's context, so the library keeps no global state. */
#ifndef SK_CHECKSUM_H
#define SK_CHECKSUM_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
  uint32_t state;          /* the running register, not yet inverted */
  int hardware;            /* 1: the crc32 instruction; 0: the tables */
  uint32_t table[8][256];  /* built only when hardware is 0 */
} sk_crc32c;

/* Starts an empty message, on the fastest path this processor has. */
void sk_crc32c_begin(sk_crc32c *c);
/* The same on the table path whatever the processor (for tests). */
void sk_crc32c_begin_portable(sk_crc32c *c);
/* Adds n bytes of the message. */
void sk_crc32c_add(sk_crc32c *c, const void *data, size_t n);
/* Adds n zero bytes in O(log n) steps, as if each were added (a hole in a
 * sparse file is read as zeros: its checksum needs no reading). */
void sk_crc32c_add_zeros(sk_crc32c *c, uint64_t n);
/* The CRC of every byte added so far (the context stays usable). */
uint32_t sk_crc32c_value(const sk_crc32c *c);

#endif
