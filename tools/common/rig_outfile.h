/* Outputs that appear whole or not at all: skog-sim's outfile.c (temp file
 * beside the target, rename when complete, temporaries removed at exit),
 * reused as it is rather than written twice. */
#ifndef RIG_OUTFILE_H
#define RIG_OUTFILE_H

#ifdef __cplusplus
extern "C" {
#endif
#include "../skog-sim/outfile.h"
#ifdef __cplusplus
}
#endif

#endif
