/* Replacing a file whole: the writers of the library (skog_terrain_save,
 * skog_tyre_params_save) write a temporary beside the target and rename
 * it over the target only when every byte is out, so that a reader never
 * sees half a file and a failure leaves the old one as it was. */
#ifndef SKOG_FILE_REPLACE_H
#define SKOG_FILE_REPLACE_H

#include <stddef.h>

/* Creates PATH.tmp.PID.N (O_EXCL: never an existing file; the mode a plain
 * creat() would give, the umask applies): the open file
 * descriptor and, in *tmp_out, its name (malloc'ed; the caller frees it);
 * or -errno. */
int sk_file_create_temp(const char *path, char **tmp_out);
/* fsync, close, rename over path, then flush the folder's entry (best
 * effort). On failure the temporary is removed; the failing step ("write",
 * "fsync", "close", "rename") in *step and 0 or an errno returned. werr is
 * an errno from the caller's own writing (0: none). */
int sk_file_commit(int fd, const char *tmp, const char *path, int werr, const char **step);
/* strerror_r into buf. */
void sk_file_describe_errno(int e, char *buf, size_t n);

#endif
