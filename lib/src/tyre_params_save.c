/* The tyre property file written: sk_tyre_params_write, every key of the
 * table at full precision, and skog_tyre_params_save: a parameter set as a
 * tyre property file, written
 * whole (a temporary beside the target, renamed when complete, as
 * skog_terrain_save does). The text is sk_tyre_params_write's, which the
 * loader reads back bit-exactly; the caller's comment goes first, as "$"
 * lines. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error_report.h"
#include "file_replace.h"
#include "text/tir_text.h"
#include "tyre_keys.h"

int sk_tyre_params_write(const skog_tyre_params *params, FILE *f, const char *title) {
  if (!params || !f) return SKOG_EINVAL;
  char clean[SK_TIR_MAX_LINE / 2];
  if (title) sk_tir_printable(clean, sizeof clean, title, strlen(title));
  fprintf(f, "$ Skog five-disc tyre property file (docs/formats/tyre.md)%s%s\n",
          title ? ": " : "", title ? clean : "");
  fprintf(f, "[MDI_HEADER]\nFILE_TYPE = 'tir'\nFILE_VERSION = 1.0\nFILE_FORMAT = 'ASCII'\n");
  fprintf(f, "[UNITS]\nLENGTH = 'meter'\nFORCE = 'newton'\nANGLE = 'radians'\nMASS = 'kg'\n"
             "TIME = 'second'\n");
  for (int sec = SEC_MODEL; sec < SEC_COUNT; sec++) {
    fprintf(f, "[%s]\n", sk_tyre_section_names[sec]);
    if (sec == SEC_MODEL) fprintf(f, "PROPERTY_FILE_FORMAT = '" SK_TYRE_PROPERTY_FILE_FORMAT "'\n");
    for (size_t i = 0; i < SK_TYRE_NKEYS; i++) {
      const sk_tyre_key *k = &sk_tyre_keys[i];
      if (k->section != sec) continue;
      char num[40];
      sk_tir_format_number(num, sizeof num, sk_tyre_field_get(params, k));
      fprintf(f, "%-20s = %-24s $ %s%s%s\n", k->name, num, k->unit, k->unit[0] ? ", " : "",
              k->meaning);
    }
  }
  return (fflush(f) == 0 && !ferror(f)) ? SKOG_OK : SKOG_EIO;
}

/* The comment, one "$ " line for each of its lines, unprintable bytes
 * replaced as the loader's messages show them. */
static void write_comment(FILE *f, const char *comment) {
  while (comment && *comment) {
    size_t n = strcspn(comment, "\n");
    char clean[SK_TIR_MAX_LINE / 2];
    sk_tir_printable(clean, sizeof clean, comment, n < SK_TIR_MAX_LINE / 4 ? n : SK_TIR_MAX_LINE / 4);
    fprintf(f, "$ %s\n", clean);
    comment += n + (comment[n] == '\n');
  }
}

int skog_tyre_params_save(const skog_tyre_params *params, const char *path, const char *comment,
                          skog_error *err) {
  sk_clear_error(err);
  if (!params || !path) return sk_fail(err, SKOG_EINVAL, "parameters or path is NULL");
  char why[128];
  char *tmp = NULL;
  int fd = sk_file_create_temp(path, &tmp);
  if (fd < 0) {
    sk_file_describe_errno(-fd, why, sizeof why);
    return sk_fail(err, SKOG_EIO, "%s: cannot create a temporary file beside it: %s", path, why);
  }
  int copy = dup(fd);
  FILE *f = copy >= 0 ? fdopen(copy, "w") : NULL;
  int werr = 0;
  if (!f) {
    werr = EIO; /* no stream to write with */
    if (copy >= 0) close(copy);
  } else {
    write_comment(f, comment);
    if (sk_tyre_params_write(params, f, NULL) != SKOG_OK) werr = EIO;
    if (fclose(f) != 0 && !werr) werr = EIO;
  }
  const char *step;
  int e = sk_file_commit(fd, tmp, path, werr, &step);
  free(tmp);
  if (e) {
    sk_file_describe_errno(e, why, sizeof why);
    return sk_fail(err, SKOG_EIO, "%s: %s failed: %s", path, step, why);
  }
  return SKOG_OK;
}
